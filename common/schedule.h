#pragma once
/// @file
/// Schedule: a piecewise-constant signal of time given as [time_s, value] breakpoints
/// (zero-order hold). Before the first breakpoint the first value holds. Breakpoint times are
/// strictly increasing; the scenario loader refuses anything else.

#include <array>
#include <cstddef>
#include <vector>

namespace awdsim {

struct Schedule {
  std::vector<std::array<double, 2>> points;  ///< [time_s, value], time strictly increasing

  bool empty() const { return points.empty(); }

  /// Value held at time_s: the value of the last breakpoint with time <= time_s.
  double ValueAt(double time_s) const {
    if (points.empty()) return 0.0;
    std::size_t i = 0;
    while (i + 1 < points.size() && points[i + 1][0] <= time_s) ++i;
    return points[i][1];
  }
};

}  // namespace awdsim
