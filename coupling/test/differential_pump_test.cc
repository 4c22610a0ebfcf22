#include "coupling/differential_pump.h"

#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

namespace awdsim {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

TEST(DifferentialPump, RippleOffIsProportionalToSlipSpeed) {
  CouplingParams p;
  p.pump_ripple = false;
  const DifferentialPump pump(p);
  for (double theta : {0.0, 0.4, 2.0, 100.0}) {
    // φ1 = k·|ω|: one multiplication, so exact
    EXPECT_EQ(pump.Flow_m3_s(10.0, theta), p.pump_capacity_m3_rad * 10.0);
    EXPECT_EQ(pump.Flow_m3_s(0.0, theta), 0.0);
  }
}

TEST(DifferentialPump, IdealSwitchesRippleOff) {
  CouplingParams p;
  p.ideal = true;
  const DifferentialPump pump(p);
  EXPECT_EQ(pump.Flow_m3_s(3.0, 0.0), p.pump_capacity_m3_rad * 3.0);
}

TEST(DifferentialPump, RippleMeanOverOnePeriodIsKOmega) {
  const CouplingParams p;  // ripple on by default
  const DifferentialPump pump(p);
  const double omega_rad_s = 2.5;
  const double period_rad = 2.0 * std::numbers::pi / p.pump_ripple_per_rev;
  // trapezoidal rule over a full period of a periodic function: exact for the cos term
  // (a trigonometric polynomial of degree 1 < kPoints); only round-off remains
  constexpr int kPoints = 64;
  const double theta0_rad = 0.3;
  double sum_m3_s = 0.0;
  for (int i = 0; i < kPoints; ++i) {
    sum_m3_s += pump.Flow_m3_s(omega_rad_s, theta0_rad + period_rad * i / kPoints);
  }
  const double mean_m3_s = sum_m3_s / kPoints;
  const double expected_m3_s = p.pump_capacity_m3_rad * omega_rad_s;
  // each sample carries a few eps of relative rounding (cos, products, sum): 16 eps
  EXPECT_NEAR(mean_m3_s, expected_m3_s, 16 * kEps * expected_m3_s);
}

TEST(DifferentialPump, RipplePeakAndTroughAreOnePlusMinusA) {
  const CouplingParams p;
  const DifferentialPump pump(p);
  const double omega_rad_s = 4.0;
  const double mean_m3_s = p.pump_capacity_m3_rad * omega_rad_s;
  const double a = p.pump_ripple_amplitude;
  // cos(0) = 1 exactly; cos near π is flat, so the rounding of n·(π/n) costs < eps: 4 eps
  EXPECT_NEAR(pump.Flow_m3_s(omega_rad_s, 0.0), mean_m3_s * (1 + a), 4 * kEps * mean_m3_s);
  EXPECT_NEAR(pump.Flow_m3_s(omega_rad_s, std::numbers::pi / p.pump_ripple_per_rev),
              mean_m3_s * (1 - a), 4 * kEps * mean_m3_s);
}

TEST(DifferentialPump, FlowIsEvenInSlipSpeed) {
  const CouplingParams p;
  const DifferentialPump pump(p);
  for (double omega_rad_s : {0.1, 1.0, 7.3, 50.0}) {
    for (double theta_rad : {0.0, 0.2, 1.7}) {
      // |ω| is exact, so both signs give the same bits
      EXPECT_EQ(pump.Flow_m3_s(-omega_rad_s, theta_rad), pump.Flow_m3_s(omega_rad_s, theta_rad));
      EXPECT_GE(pump.Flow_m3_s(-omega_rad_s, theta_rad), 0.0);
    }
  }
}

}  // namespace
}  // namespace awdsim
