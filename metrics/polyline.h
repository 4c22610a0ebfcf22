#pragma once
/// @file
/// Internal helpers of the metrics library (not a public API): precondition checks and the
/// walk over the pieces of a sampled polyline inside a time window.

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <span>

namespace awdsim::metrics_detail {

/// Programming errors abort in every build type (CONVENTIONS: "programming errors abort").
inline void Require(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "awdsim metrics: precondition violated: %s\n", what);
  std::abort();
}

/// t and y have the same length and t is non-decreasing.
inline void RequireSamples(std::span<const double> t, std::span<const double> y) {
  Require(t.size() == y.size(), "t and y have the same length");
  Require(std::is_sorted(t.begin(), t.end()), "t is non-decreasing");
}

/// Calls fn(t0, y0, t1, y1) for every piece of the polyline (t, y) inside [a, b], in order,
/// the pieces cut at a and b by linear interpolation; zero-length pieces are skipped.
template <typename Fn>
void ForEachSegmentIn(std::span<const double> t, std::span<const double> y, double a, double b,
                      Fn&& fn) {
  if (t.size() < 2 || !(a < b)) return;
  // first segment that can reach past a: the one starting at the last sample <= a
  auto first = std::upper_bound(t.begin(), t.end(), a);
  std::size_t i = first == t.begin() ? 0 : static_cast<std::size_t>(first - t.begin()) - 1;
  for (; i + 1 < t.size() && t[i] < b; ++i) {
    const double ta = t[i];
    const double tb = t[i + 1];
    if (!(tb > ta)) continue;
    const double t0 = std::max(ta, a);
    const double t1 = std::min(tb, b);
    if (!(t1 > t0)) continue;
    const double slope = (y[i + 1] - y[i]) / (tb - ta);
    const double y0 = t0 == ta ? y[i] : y[i] + slope * (t0 - ta);
    const double y1 = t1 == tb ? y[i + 1] : y[i] + slope * (t1 - ta);
    fn(t0, y0, t1, y1);
  }
}

}  // namespace awdsim::metrics_detail
