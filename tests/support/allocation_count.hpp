#pragma once
/// \file allocation_count.hpp
/// Counts the heap allocations of a test binary: link allocation_count.cpp into it, which
/// replaces the global operator new and delete (every form, so that every allocation goes
/// through malloc and every release through free; ASan reports a mismatch otherwise, e.g. for
/// std::stable_sort's nothrow buffer).

namespace lastmile::testing {

/// Allocations through any operator new since the program started (any thread).
long allocations_so_far();

}  // namespace lastmile::testing
