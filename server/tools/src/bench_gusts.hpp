#pragma once
// The gusting wind of the model benchmarks (lastmile-bench-sim and scripts/bench-sim-ab.sh's
// kernel): wind speeds a step loop takes in turn, from a table so that the timed loops call no
// libm function for them. Standard headers only: the A/B kernel includes it from the working
// tree beside the model of any revision.

#include <array>
#include <cmath>
#include <cstddef>

namespace lastmile::tools::bench {

/// Wind speeds [m/s] for a loop's steps in turn (step k takes entry k % size).
using GustTable = std::array<double, 64>;

/// `mean_mps`, or with gusts of up to 3 m/s about it when `gusts` (a session's weather gusts
/// at every tick).
inline GustTable gust_table(double mean_mps, bool gusts) {
  GustTable wind_mps{};
  for (std::size_t i = 0; i < wind_mps.size(); ++i) {
    const double gust_mps = gusts ? 3.0 * std::sin(0.37 * static_cast<double>(i)) : 0.0;
    wind_mps[i] = mean_mps + gust_mps;
  }
  return wind_mps;
}

/// The entry of `table` for step `k`.
inline double wind_at(const GustTable& table, long k) {
  return table[static_cast<std::size_t>(k) % table.size()];
}

}  // namespace lastmile::tools::bench
