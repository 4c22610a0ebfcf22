#include "metrics/step_response.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "metrics/polyline.h"

namespace awdsim {
namespace {

using metrics_detail::ForEachSegmentIn;
using metrics_detail::Require;
using metrics_detail::RequireSamples;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// time of the first crossing of progress >= level in the window [i0, n); v is the progress
// s·(y − y_init) of sample i; NaN if never reached
template <typename Progress>
double FirstCrossing(std::span<const double> t, std::size_t i0, double level, Progress&& v) {
  for (std::size_t i = i0; i < t.size(); ++i) {
    const double vi = v(i);
    if (!(vi >= level)) continue;
    if (i == i0) return t[i];
    const double vp = v(i - 1);
    return t[i - 1] + (level - vp) / (vi - vp) * (t[i] - t[i - 1]);
  }
  return kNaN;
}

}  // namespace

StepResponse AnalyseStep(std::span<const double> t, std::span<const double> y, double t_step_s,
                         double y_init, double y_final, double target,
                         const StepResponseOptions& options) {
  RequireSamples(t, y);
  Require(
      options.rise_low >= 0.0 && options.rise_low < options.rise_high && options.rise_high <= 1.0,
      "0 <= rise_low < rise_high <= 1");
  Require(options.settle_band > 0.0, "settle_band > 0");

  StepResponse r{};
  r.t_step_s = t_step_s;
  r.y_init = y_init;
  r.y_final = y_final;
  r.target = target;
  r.steady_state_error = target - y_final;
  r.rise_time_s = r.settling_time_s = r.overshoot_pct = r.undershoot_pct = kNaN;
  r.peak = r.peak_time_s = kNaN;

  const auto i0 =
      static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), t_step_s) - t.begin());
  const std::size_t n = t.size();
  const double delta = y_final - y_init;  // Δ
  if (i0 == n || !(delta != 0.0)) return r;

  // work in the step direction: s = sign(Δ), progress v = s·(y − y_init) rises from 0 to |Δ|
  const double s = delta > 0.0 ? 1.0 : -1.0;
  const double abs_delta = std::abs(delta);
  auto progress = [&](std::size_t i) { return s * (y[i] - y_init); };

  // rise time: first crossings of rise_low·|Δ| and rise_high·|Δ|
  const double t_low = FirstCrossing(t, i0, options.rise_low * abs_delta, progress);
  const double t_high = FirstCrossing(t, i0, options.rise_high * abs_delta, progress);
  r.rise_time_s = t_high - t_low;  // NaN if either is NaN

  // peak and the extreme against the step direction (first occurrence of each)
  std::size_t i_peak = i0;
  std::size_t i_dip = i0;
  for (std::size_t i = i0 + 1; i < n; ++i) {
    if (progress(i) > progress(i_peak)) i_peak = i;
    if (progress(i) < progress(i_dip)) i_dip = i;
  }
  r.peak = y[i_peak];
  r.peak_time_s = t[i_peak] - t_step_s;
  r.overshoot_pct = 100.0 * std::max(0.0, (y[i_peak] - y_final) / delta);
  r.undershoot_pct = 100.0 * std::max(0.0, (y_init - y[i_dip]) / delta);

  // settling: the last sample outside the band, then where its segment re-enters the band
  const double band = options.settle_band * abs_delta;
  auto deviation = [&](std::size_t i) { return s * (y[i] - y_final); };  // signed, step dir.
  std::size_t last_out = n;
  for (std::size_t i = n; i-- > i0;) {
    if (!(std::abs(deviation(i)) <= band)) {
      last_out = i;
      break;
    }
  }
  if (last_out == n) {
    r.settling_time_s = 0.0;
  } else if (last_out + 1 < n) {
    const double d0 = deviation(last_out);
    const double d1 = deviation(last_out + 1);
    const double edge = d0 > band ? band : -band;
    const double frac = (d0 - edge) / (d0 - d1);
    r.settling_time_s = t[last_out] + frac * (t[last_out + 1] - t[last_out]) - t_step_s;
  }  // else still outside the band at the last sample: NaN
  return r;
}

double FinalValue(std::span<const double> t, std::span<const double> y, double t_begin,
                  double t_end, double window_fraction) {
  RequireSamples(t, y);
  Require(window_fraction > 0.0 && window_fraction <= 1.0, "0 < window_fraction <= 1");
  Require(t_begin < t_end, "t_begin < t_end");
  const double a = t_end - window_fraction * (t_end - t_begin);
  double integral = 0.0;
  double covered_s = 0.0;
  ForEachSegmentIn(t, y, a, t_end, [&](double t0, double y0, double t1, double y1) {
    integral += 0.5 * (t1 - t0) * (y0 + y1);
    covered_s += t1 - t0;
  });
  return covered_s > 0.0 ? integral / covered_s : kNaN;
}

IntegralErrors ComputeIntegralErrors(std::span<const double> t, std::span<const double> e,
                                     double t_begin, double t_end) {
  RequireSamples(t, e);
  Require(t_begin <= t_end, "t_begin <= t_end");
  IntegralErrors r{0.0, 0.0, 0.0};
  // trapezoid on a piece where e keeps its sign
  auto add = [&](double t0, double e0, double t1, double e1) {
    const double h = t1 - t0;
    const double a0 = std::abs(e0);
    const double a1 = std::abs(e1);
    r.iae += 0.5 * h * (a0 + a1);
    r.ise += 0.5 * h * (e0 * e0 + e1 * e1);
    r.itae += 0.5 * h * ((t0 - t_begin) * a0 + (t1 - t_begin) * a1);
  };
  ForEachSegmentIn(t, e, t_begin, t_end, [&](double t0, double e0, double t1, double e1) {
    if ((e0 < 0.0 && e1 > 0.0) || (e0 > 0.0 && e1 < 0.0)) {
      // split where the polyline crosses zero
      const double tz = t0 + e0 / (e0 - e1) * (t1 - t0);
      add(t0, e0, tz, 0.0);
      add(tz, 0.0, t1, e1);
    } else {
      add(t0, e0, t1, e1);
    }
  });
  return r;
}

}  // namespace awdsim
