#include "metrics/step_response.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <functional>
#include <numbers>
#include <vector>

namespace awdsim {
namespace {

using std::numbers::pi;

struct Signal {
  std::vector<double> t;
  std::vector<double> y;
};

// samples f on the grid t_anchor + k·dt covering [t0, t1]; anchoring the grid at the step
// time puts a sample exactly on it
Signal Sample(const std::function<double(double)>& f, double t0, double t1, double dt,
              double t_anchor = 0.0) {
  Signal s;
  const auto k0 = static_cast<long>(std::ceil((t0 - t_anchor) / dt - 1e-9));
  const auto k1 = static_cast<long>(std::floor((t1 - t_anchor) / dt + 1e-9));
  for (long k = k0; k <= k1; ++k) {
    const double t = t_anchor + static_cast<double>(k) * dt;
    s.t.push_back(t);
    s.y.push_back(f(t));
  }
  return s;
}

// first-order lag y = 1 − exp(−t/τ)
constexpr double kTau_s = 0.1;
double FirstOrder(double t) { return 1.0 - std::exp(-t / kTau_s); }

// second-order underdamped unit step response, ζ = 0.5, ω_n = 10 rad/s
constexpr double kZeta = 0.5;
constexpr double kOmegaN_rad_s = 10.0;
const double kSqrt1mZ2 = std::sqrt(1.0 - kZeta * kZeta);
const double kOmegaD_rad_s = kOmegaN_rad_s * kSqrt1mZ2;
double SecondOrder(double t) {
  return 1.0 - std::exp(-kZeta * kOmegaN_rad_s * t) *
                   (std::cos(kOmegaD_rad_s * t) + kZeta / kSqrt1mZ2 * std::sin(kOmegaD_rad_s * t));
}
double SecondOrderRate(double t) {
  return kOmegaN_rad_s / kSqrt1mZ2 * std::exp(-kZeta * kOmegaN_rad_s * t) *
         std::sin(kOmegaD_rad_s * t);
}

// Linear interpolation misplaces a crossing by at most (max|y''|·dt²/8)/|y'| (chord error over
// slope). For the first-order lag |y''|/|y'| = 1/τ at any level, and |y''| grows by at most
// e^(dt/τ) across a segment, so each crossing is off by <= 1.01·dt²/(8τ); the rise time, a
// difference of two crossings both late (the chord lies under the concave curve), by no more.
// Tolerance: twice that, dt²/(4τ).
TEST(AnalyseStep, FirstOrderMatchesClosedForm) {
  for (double dt : {1e-3, 4e-3}) {
    SCOPED_TRACE(dt);
    const Signal s = Sample(FirstOrder, 0.0, 10.0 * kTau_s, dt);
    const StepResponse r = AnalyseStep(s.t, s.y, 0.0, 0.0, 1.0, 1.0);
    const double tol_s = dt * dt / (4.0 * kTau_s);
    EXPECT_NEAR(r.rise_time_s, kTau_s * std::log(9.0), tol_s);
    EXPECT_NEAR(r.settling_time_s, kTau_s * std::log(50.0), tol_s);
    // y = 1 − (positive) <= 1 and y >= y(0) = 0 in floating point too: exactly zero
    EXPECT_EQ(r.overshoot_pct, 0.0);
    EXPECT_EQ(r.undershoot_pct, 0.0);
    EXPECT_EQ(r.peak, s.y.back());  // monotone: the last sample is the largest
    EXPECT_EQ(r.steady_state_error, 0.0);
  }
}

// Near the peak y ≈ y(t_p) − |y''(t_p)|·(t − t_p)²/2, so the largest sample is the one
// nearest t_p: |peak time error| <= dt/2, and its value is low by <= |y''(t_p)|·dt²/8 where
// y''(t_p) = ω_n²·(1 − y(t_p)) = −ω_n²·M_p (y' = 0 there). Tolerance on the value: twice that.
TEST(AnalyseStep, SecondOrderOvershootAndPeakTime) {
  const double dt = 1e-3;
  const Signal s = Sample(SecondOrder, 0.0, 3.0, dt);
  const StepResponse r = AnalyseStep(s.t, s.y, 0.0, 0.0, 1.0, 1.0);
  const double mp = std::exp(-pi * kZeta / kSqrt1mZ2);
  const double tp_s = pi / kOmegaD_rad_s;
  const double peak_tol = kOmegaN_rad_s * kOmegaN_rad_s * mp * dt * dt / 4.0;
  EXPECT_NEAR(r.overshoot_pct, 100.0 * mp, 100.0 * peak_tol);
  EXPECT_NEAR(r.peak, 1.0 + mp, peak_tol);
  EXPECT_NEAR(r.peak_time_s, tp_s, dt / 2.0);
  // y(0) = 0 and y rises from there (y'(0) = 0, y''(0) = ω_n² > 0); rounding of the closed
  // form at t = 0 leaves at most a few eps
  EXPECT_NEAR(r.undershoot_pct, 0.0, 100.0 * 4e-16);
}

// Settling of the oscillating response against the same closed form solved for its last
// band crossing (two formulations): the last t with |y − 1| = 0.02, by a scan on a 100× finer
// grid and bisection. Tolerance from the chord error over the slope at that crossing, with
// |y''| = |ω_n²·(1 − y) − 2ζω_n·y'| <= ω_n²·0.02 + 2ζω_n·|y'| there; times two for the growth
// of y'' across a segment.
TEST(AnalyseStep, SecondOrderSettlingMatchesExactLastBandCrossing) {
  const double dt = 1e-3;
  const double t_end = 3.0;
  const double band = 0.02;
  auto outside = [&](double t) { return std::abs(SecondOrder(t) - 1.0) - band; };
  double t_out = 0.0;
  for (double t = 0.0; t <= t_end; t += dt / 100.0) {
    if (outside(t) > 0.0) t_out = t;
  }
  double lo = t_out, hi = t_out + dt / 100.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (outside(mid) > 0.0 ? lo : hi) = mid;
  }
  const double ts_s = 0.5 * (lo + hi);
  const double slope = std::abs(SecondOrderRate(ts_s));
  const double curvature =
      kOmegaN_rad_s * kOmegaN_rad_s * band + 2.0 * kZeta * kOmegaN_rad_s * slope;
  const double tol_s = 2.0 * curvature * dt * dt / 8.0 / slope;

  const Signal s = Sample(SecondOrder, 0.0, t_end, dt);
  const StepResponse r = AnalyseStep(s.t, s.y, 0.0, 0.0, 1.0, 1.0);
  EXPECT_NEAR(r.settling_time_s, ts_s, tol_s);
  // the envelope bound e^(−ζω_n·t)/√(1−ζ²) <= 0.02 caps the settling time from above
  EXPECT_LE(r.settling_time_s, std::log(1.0 / (band * kSqrt1mZ2)) / (kZeta * kOmegaN_rad_s));
}

// Negating y, y_init and y_final is exact in IEEE arithmetic, and every definition is written
// in the step direction, so a downward step must give bit-identical times and percentages.
void ExpectMirrored(const StepResponse& up, const StepResponse& down) {
  EXPECT_EQ(down.rise_time_s, up.rise_time_s);
  EXPECT_EQ(down.settling_time_s, up.settling_time_s);
  EXPECT_EQ(down.overshoot_pct, up.overshoot_pct);
  EXPECT_EQ(down.undershoot_pct, up.undershoot_pct);
  EXPECT_EQ(down.peak, -up.peak);
  EXPECT_EQ(down.peak_time_s, up.peak_time_s);
  EXPECT_EQ(down.steady_state_error, -up.steady_state_error);
}

TEST(AnalyseStep, DownwardStepIsTheMirrorImage) {
  const Signal up = Sample(SecondOrder, 0.0, 3.0, 1e-3);
  Signal down = up;
  for (double& v : down.y) v = -v;
  const StepResponse r_up = AnalyseStep(up.t, up.y, 0.0, 0.0, 1.0, 1.05);
  const StepResponse r_down = AnalyseStep(down.t, down.y, 0.0, -0.0, -1.0, -1.05);
  ExpectMirrored(r_up, r_down);
  EXPECT_GT(r_down.overshoot_pct, 16.0);  // the mirrored overshoot is really there
}

// A hand-computed polyline with a dip: undershoot 20 %, rise from the 10 % crossing at
// t = 1 + 0.3/0.7 to the 90 % crossing at t = 2 + 0.4/0.5, re-entering the 2 % band at
// t = 2 + 0.48/0.5. One or two roundings each: 4 ulp (EXPECT_DOUBLE_EQ).
TEST(AnalyseStep, HandComputedPolylineWithUndershoot) {
  const std::vector<double> t = {0.0, 1.0, 2.0, 3.0, 4.0};
  const std::vector<double> y = {0.0, -0.2, 0.5, 1.0, 1.0};
  const StepResponse r = AnalyseStep(t, y, 0.0, 0.0, 1.0, 1.0);
  EXPECT_DOUBLE_EQ(r.undershoot_pct, 20.0);
  EXPECT_DOUBLE_EQ(r.rise_time_s, (2.0 + 0.4 / 0.5) - (1.0 + 0.3 / 0.7));
  EXPECT_DOUBLE_EQ(r.settling_time_s, 2.0 + 0.48 / 0.5);
  EXPECT_EQ(r.overshoot_pct, 0.0);
  EXPECT_EQ(r.peak, 1.0);
  EXPECT_EQ(r.peak_time_s, 3.0);  // first of the equal maxima

  std::vector<double> y_down = y;
  for (double& v : y_down) v = -v;
  ExpectMirrored(r, AnalyseStep(t, y_down, 0.0, -0.0, -1.0, -1.0));
}

// A step from y_init = 2 to 5 at t = 1.5 s is the first-order lag scaled by Δ = 3 and delayed;
// the samples before the step hold y_init except for a spike that must be ignored. Same
// tolerance as the unit case (the times do not scale with Δ); the offset adds only rounding
// of y of order eps·5, far below dt²/(4τ)·|y'|.
TEST(AnalyseStep, OffsetInitialValueAndStepTime) {
  const double dt = 1e-3;
  const double t_step_s = 1.5;
  for (const auto& [y_init, y_final] : {std::pair{2.0, 5.0}, std::pair{5.0, 2.0}}) {
    SCOPED_TRACE(y_final);
    const double delta = y_final - y_init;
    auto f = [&](double t) {
      if (t < t_step_s) return std::abs(t - 1.0) < 1e-9 ? 100.0 : y_init;
      return y_init + delta * FirstOrder(t - t_step_s);
    };
    const Signal s = Sample(f, 0.0, t_step_s + 10.0 * kTau_s, dt, t_step_s);
    const StepResponse r = AnalyseStep(s.t, s.y, t_step_s, y_init, y_final, y_final + 0.25);
    const double tol_s = dt * dt / (4.0 * kTau_s);
    EXPECT_NEAR(r.rise_time_s, kTau_s * std::log(9.0), tol_s);
    EXPECT_NEAR(r.settling_time_s, kTau_s * std::log(50.0), tol_s);
    EXPECT_EQ(r.overshoot_pct, 0.0);
    EXPECT_EQ(r.undershoot_pct, 0.0);
    EXPECT_EQ(r.peak, s.y.back());
    EXPECT_NEAR(r.peak_time_s, 10.0 * kTau_s, 1e-12);  // last sample; grid rounding only
    EXPECT_DOUBLE_EQ(r.steady_state_error, 0.25);
    EXPECT_EQ(r.t_step_s, t_step_s);
  }
}

// The lag cut off at t = τ·ln 5 has reached 80 %: it never crosses 90 % and never settles.
TEST(AnalyseStep, NeverReachingTheUpperLevelGivesNaNRiseTime) {
  const Signal s = Sample(FirstOrder, 0.0, kTau_s * std::log(5.0), 1e-3);
  const StepResponse r = AnalyseStep(s.t, s.y, 0.0, 0.0, 1.0, 1.0);
  EXPECT_TRUE(std::isnan(r.rise_time_s));
  EXPECT_TRUE(std::isnan(r.settling_time_s));
  EXPECT_EQ(r.overshoot_pct, 0.0);
}

// The second-order response cut off at its first trough t = 2π/ω_d, where
// |y − 1| = M_p² ≈ 2.66 % > 2 %: it has risen but not settled.
TEST(AnalyseStep, NotSettledByTheEndOfTheWindowGivesNaN) {
  const Signal s = Sample(SecondOrder, 0.0, 2.0 * pi / kOmegaD_rad_s, 1e-3);
  const StepResponse r = AnalyseStep(s.t, s.y, 0.0, 0.0, 1.0, 1.0);
  EXPECT_TRUE(std::isnan(r.settling_time_s));
  EXPECT_FALSE(std::isnan(r.rise_time_s));
}

TEST(AnalyseStep, AlreadyInsideTheBandSettlesAtOnce) {
  const std::vector<double> t = {0.0, 1.0, 2.0};
  const std::vector<double> y = {1.0, 1.01, 0.99};
  const StepResponse r = AnalyseStep(t, y, 0.0, 0.0, 1.0, 1.0);
  EXPECT_EQ(r.settling_time_s, 0.0);
  EXPECT_EQ(r.rise_time_s, 0.0);  // both levels crossed at the first sample
}

TEST(AnalyseStep, ZeroStepOrEmptyWindowGivesNaNRatios) {
  const std::vector<double> t = {0.0, 1.0, 2.0};
  const std::vector<double> y = {1.0, 1.0, 1.0};
  const StepResponse zero = AnalyseStep(t, y, 0.0, 1.0, 1.0, 2.0);
  EXPECT_TRUE(std::isnan(zero.rise_time_s));
  EXPECT_TRUE(std::isnan(zero.settling_time_s));
  EXPECT_TRUE(std::isnan(zero.overshoot_pct));
  EXPECT_EQ(zero.steady_state_error, 1.0);
  const StepResponse empty = AnalyseStep(t, y, 5.0, 0.0, 1.0, 1.0);
  EXPECT_TRUE(std::isnan(empty.peak));
  EXPECT_TRUE(std::isnan(empty.undershoot_pct));
}

TEST(AnalyseStepDeathTest, MismatchedLengthsAbort) {
  const std::vector<double> t = {0.0, 1.0};
  const std::vector<double> y = {0.0};
  EXPECT_DEATH(AnalyseStep(t, y, 0.0, 0.0, 1.0, 1.0), "same length");
}

// The trapezoidal rule is exact for a trigonometric polynomial of degree < N over a whole
// period sampled N times, and the polyline of a signal sampled P/dt = 50 times per period is
// itself P-periodic, so its mean over any 5 whole periods is the offset whatever the phase of
// the window edges. What remains is rounding: ~250 terms of size <= 3.5, so 1e-12.
TEST(FinalValue, SineOverWholePeriodsIsTheOffset) {
  const double period_s = 0.05;
  const double offset = 3.0;
  const double amplitude = 0.5;
  const double dt = period_s / 50.0;
  auto f = [&](double t) { return offset + amplitude * std::sin(2.0 * pi * t / period_s); };
  const Signal s = Sample(f, 0.0, 1.1, dt);
  const double t_end = 1.013;  // not on the grid: both window edges are interpolated
  const double fraction = 5.0 * period_s / t_end;
  EXPECT_NEAR(FinalValue(s.t, s.y, 0.0, t_end, fraction), offset, 1e-12);
  // the last sample alone (stepinfo's default) is off by up to the amplitude
  EXPECT_GT(std::abs(f(t_end) - offset), 0.1);
}

// The trapezoidal rule is exact for a straight line: the mean over the window is its value at
// the window's middle. Rounding only: 1e-12.
TEST(FinalValue, RampMeanIsTheMidWindowValue) {
  auto f = [](double t) { return 2.0 * t + 1.0; };
  const Signal s = Sample(f, 0.0, 1.0, 0.01);
  EXPECT_NEAR(FinalValue(s.t, s.y, 0.0, 1.0, 0.3), f(0.85), 1e-12);
  EXPECT_NEAR(FinalValue(s.t, s.y, 0.2, 0.7, 1.0), f(0.45), 1e-12);
  // window reaching past the samples: averaged over the covered part [0.5, 1]
  EXPECT_NEAR(FinalValue(s.t, s.y, 0.0, 1.5, 2.0 / 3.0), f(0.75), 1e-12);
  // no coverage at all
  EXPECT_TRUE(std::isnan(FinalValue(s.t, s.y, 2.0, 3.0, 0.5)));
}

// e = e0·exp(−(t − t0)/τ) on [t0, t0 + T]:
//   IAE = e0·τ·(1 − e^(−T/τ)), ISE = e0²·τ/2·(1 − e^(−2T/τ)),
//   ITAE = e0·τ²·(1 − e^(−T/τ)·(1 + T/τ)).
// The trapezoidal rule's error is (dt²/12)·|f'(end) − f'(begin)| + O(dt⁴) (Euler-Maclaurin):
// dt²/12 · e0/τ, 2e0²/τ and e0 for the three integrands; tolerance twice that.
TEST(IntegralErrors, DecayingExponentialMatchesClosedForms) {
  const double dt = 1e-3;
  const double e0 = 2.0;
  const double t0 = 0.5;
  const double length_s = 20.0 * kTau_s;
  auto f = [&](double t) { return t < t0 ? 7.0 : e0 * std::exp(-(t - t0) / kTau_s); };
  const Signal s = Sample(f, 0.0, t0 + length_s + 0.5, dt, t0);  // extra samples outside
  const IntegralErrors r = ComputeIntegralErrors(s.t, s.y, t0, t0 + length_s);
  const double x = length_s / kTau_s;
  const double h2 = dt * dt / 12.0;
  EXPECT_NEAR(r.iae, e0 * kTau_s * (1.0 - std::exp(-x)), 2.0 * h2 * e0 / kTau_s);
  EXPECT_NEAR(r.ise, e0 * e0 * kTau_s / 2.0 * (1.0 - std::exp(-2.0 * x)),
              2.0 * h2 * 2.0 * e0 * e0 / kTau_s);
  EXPECT_NEAR(r.itae, e0 * kTau_s * kTau_s * (1.0 - std::exp(-x) * (1.0 + x)), 2.0 * h2 * e0);

  // the sign of e does not matter for IAE/ITAE; ISE is even
  Signal neg = s;
  for (double& v : neg.y) v = -v;
  const IntegralErrors rn = ComputeIntegralErrors(neg.t, neg.y, t0, t0 + length_s);
  EXPECT_EQ(rn.iae, r.iae);
  EXPECT_EQ(rn.ise, r.ise);
  EXPECT_EQ(rn.itae, r.itae);
}

// e = A·sin(ωt) over one period P = 2π/ω changes sign between samples (the grid does not
// hit the zeros): IAE = 4A/ω, ISE = A²·π/ω, ITAE = ∫ t·|e| dt = 4πA/ω². The zero-crossing
// split keeps |e| the polyline of the samples, so the trapezoidal error on each half period is
// (dt²/12)·∫|f''| + O(dt⁴): for |e| that is dt²/12·4Aω, for e² dt²/12·8A²ω, for t·|e|
// (f'' = 2|e|' + t·|e|'') at most dt²/12·4A·(2 + ωP). Tolerance twice each bound.
TEST(IntegralErrors, SignChangingErrorSplitsAtZeroCrossings) {
  const double amplitude = 1.5;
  const double omega_rad_s = 7.3;
  const double dt = 1e-3;
  const double period_s = 2.0 * pi / omega_rad_s;
  auto f = [&](double t) { return amplitude * std::sin(omega_rad_s * t); };
  const Signal s = Sample(f, 0.0, period_s + 0.1, dt);
  const IntegralErrors r = ComputeIntegralErrors(s.t, s.y, 0.0, period_s);
  const double h2 = dt * dt / 12.0;
  EXPECT_NEAR(r.iae, 4.0 * amplitude / omega_rad_s, 2.0 * h2 * 4.0 * amplitude * omega_rad_s);
  EXPECT_NEAR(r.ise, amplitude * amplitude * pi / omega_rad_s,
              2.0 * h2 * 8.0 * amplitude * amplitude * omega_rad_s);
  EXPECT_NEAR(r.itae, 4.0 * pi * amplitude / (omega_rad_s * omega_rad_s),
              2.0 * h2 * 4.0 * amplitude * (2.0 + omega_rad_s * period_s));
}

TEST(IntegralErrors, EmptyWindowIsZero) {
  const std::vector<double> t = {0.0, 1.0};
  const std::vector<double> e = {1.0, 1.0};
  const IntegralErrors r = ComputeIntegralErrors(t, e, 2.0, 3.0);
  EXPECT_EQ(r.iae, 0.0);
  EXPECT_EQ(r.ise, 0.0);
  EXPECT_EQ(r.itae, 0.0);
}

}  // namespace
}  // namespace awdsim
