#pragma once
/// \file shared_slot.hpp
/// A shared pointer that one thread replaces while other threads take copies of it.

#include <memory>
#include <mutex>
#include <utility>

namespace lastmile::core {

/// What std::atomic<std::shared_ptr<T>> offers, with a mutex held only while the pointer is
/// copied or swapped (a few nanoseconds, never across a wait, so the writer, the simulation
/// thread, is held up at most by one reader's copy). libstdc++ 12's atomic<shared_ptr> is a
/// spin lock too, but it releases that lock with relaxed order after a load, so that a reader's
/// read of the pointer and the next store are not ordered: ThreadSanitizer reports it as the
/// data race it formally is. The old value is released after the lock, so that destroying the
/// last copy of a large object never happens while the lock is held.
template <class T>
class SharedSlot {
 public:
  /// An empty slot, or one holding `value`.
  explicit SharedSlot(std::shared_ptr<T> value = nullptr) : value_(std::move(value)) {}
  SharedSlot(const SharedSlot&) = delete;
  SharedSlot& operator=(const SharedSlot&) = delete;

  /// A copy of the current value (safe from any thread).
  [[nodiscard]] std::shared_ptr<T> load() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return value_;
  }

  /// Replaces the value; the previous one is released after the lock (safe from any thread).
  void store(std::shared_ptr<T> value) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      value_.swap(value);
    }
  }

 private:
  mutable std::mutex mutex_;
  std::shared_ptr<T> value_;
};

}  // namespace lastmile::core
