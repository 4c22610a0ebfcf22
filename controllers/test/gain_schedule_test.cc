#include "controllers/gain_schedule.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <limits>

#include "common/input_error.h"
#include "controllers/controller.h"

namespace awdsim {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// The schedule is the design formulas at each interval's worst-case point (thesis 5.2.2):
// K = (2ζd − 1)/(k·ω*) with ω* the interval's largest ω, Ti = (2ζd − 1)·δ*/(d²·c) with δ* the
// interval's largest δ. Each value is a couple of roundings from the formula: 4 eps relative.
TEST(GainSchedule, EqualsTheDesignFormulasAtTheWorstCasePoints) {
  for (double d : {1.5, 1.75, 2.0, 2.5}) {
    ControllerParams p;
    p.design_d = d;
    const GainSchedule g = DesignSchedule(p);
    ASSERT_EQ(g.gain_s_m3.size(), 5u);
    ASSERT_EQ(g.integral_time_s.size(), 4u);
    const double lead = 2.0 * p.design_zeta * d - 1.0;
    for (std::size_t i = 0; i < 5; ++i) {
      const double omega = p.schedule_slip_speeds_rad_s[i + 1];
      EXPECT_EQ(g.design_slip_speed_rad_s[i], omega);
      const double k = lead / (p.design_pump_capacity_m3_rad * omega);
      EXPECT_NEAR(g.gain_s_m3[i], k, 4 * kEps * k);
    }
    for (std::size_t j = 0; j < 4; ++j) {
      const double delta = p.schedule_stiffnesses_Pa_s_m3[j + 1];
      EXPECT_EQ(g.design_stiffness_Pa_s_m3[j], delta);
      const double ti = lead * delta / (d * d * p.design_elasticity_Pa_m3);
      EXPECT_NEAR(g.integral_time_s[j], ti, 4 * kEps * ti);
    }
    // worst case: K falls with ω (highest process gain at the largest ω), Ti grows with δ
    for (std::size_t i = 1; i < 5; ++i) EXPECT_LT(g.gain_s_m3[i], g.gain_s_m3[i - 1]);
    for (std::size_t j = 1; j < 4; ++j) EXPECT_GT(g.integral_time_s[j], g.integral_time_s[j - 1]);
  }
}

// Every (ω interval, δ interval) pair, at its own worst-case (ω*, δ*): the roots of
// s² + (α + Kβ)s + Kβ/Ti (Eigen's companion-matrix eigenvalues) have |s| = ω_cl = d·α and
// −Re(s)/|s| = ζ. Eigenvalues of a 2×2 with entries ~α²: relative error ~1e-15; 1e-12 is a
// wide margin that still catches any wrong factor.
TEST(GainSchedule, ClosedLoopPolesSitAtTheDesign) {
  for (double d : {1.5, 1.75, 2.0, 2.5}) {
    ControllerParams p;
    p.design_d = d;
    const GainSchedule g = DesignSchedule(p);
    for (std::size_t i = 0; i < g.gain_s_m3.size(); ++i) {
      for (std::size_t j = 0; j < g.integral_time_s.size(); ++j) {
        const DesignPlant plant =
            LinearisedDesignPlant(p, g.design_slip_speed_rad_s[i], g.design_stiffness_Pa_s_m3[j]);
        const double a1 = plant.alpha_1_s + g.gain_s_m3[i] * plant.beta;
        const double a0 = g.gain_s_m3[i] * plant.beta / g.integral_time_s[j];
        Eigen::Matrix2d companion;
        companion << -a1, -a0, 1.0, 0.0;
        const Eigen::Vector2cd poles = companion.eigenvalues();
        const double wcl = d * plant.alpha_1_s;
        for (int n = 0; n < 2; ++n) {
          const std::complex<double> s = poles[n];
          EXPECT_NEAR(std::abs(s), wcl, 1e-12 * wcl) << "d " << d << " i " << i << " j " << j;
          EXPECT_NEAR(-s.real() / std::abs(s), p.design_zeta, 1e-12);
        }
      }
    }
  }
}

// Interval look-up: (b_i, b_{i+1}] belongs to interval i, the worst-case point included;
// outside the boundaries the nearest interval; the slip speed's sign does not matter.
TEST(GainSchedule, IntervalLookUp) {
  const GainSchedule g = DesignSchedule(ControllerParams{});
  const auto& b = g.slip_speed_bounds_rad_s;  // 0.3, 0.55, 1.1, 1.6, 2.2, 3.0
  EXPECT_EQ(g.SlipInterval(0.0), 0u);
  EXPECT_EQ(g.SlipInterval(b[1]), 0u);
  EXPECT_EQ(g.SlipInterval(std::nextafter(b[1], 10.0)), 1u);
  EXPECT_EQ(g.SlipInterval(-1.0), 1u);
  EXPECT_EQ(g.SlipInterval(1.047), 1u);  // 10 rpm
  EXPECT_EQ(g.SlipInterval(2.094), 3u);  // 20 rpm
  EXPECT_EQ(g.SlipInterval(100.0), 4u);
  EXPECT_EQ(g.StiffnessInterval(1.0e11), 0u);
  EXPECT_EQ(g.StiffnessInterval(3.2e12), 2u);
  EXPECT_EQ(g.StiffnessInterval(8.0e12), 3u);
}

void ExpectRefused(const ControllerParams& p, const std::string& key, const std::string& text) {
  try {
    CheckControllerParams(p);
    ADD_FAILURE() << "accepted, expected an error at " << key;
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, key);
    EXPECT_NE(e.problem().find(text), std::string::npos) << e.what();
  }
}

TEST(GainSchedule, BadBoundariesAreRefusedAtTheKey) {
  ControllerParams p;
  p.type = "pi_scheduled";
  p.pressure_setpoint_schedule.points = {{0.0, 3.0e6}};
  EXPECT_NO_THROW(CheckControllerParams(p));
  ControllerParams q = p;
  q.schedule_slip_speeds_rad_s = {0.3, 1.0, 1.0, 2.0};
  ExpectRefused(q, "controller.schedule_slip_speeds_rad_s",
                "strictly increasing: entry 3 = 1 <= entry 2 = 1");
  q = p;
  q.schedule_stiffnesses_Pa_s_m3 = {2.0e11, 1.0e12, 9.0e12};
  ExpectRefused(q, "controller.schedule_stiffnesses_Pa_s_m3", "must lie within");
  q = p;
  q.schedule_slip_speeds_rad_s = {1.0};
  ExpectRefused(q, "controller.schedule_slip_speeds_rad_s", "at least 2");
  q = p;
  q.design_d = 0.7;  // 2·0.7·0.7 − 1 < 0
  ExpectRefused(q, "controller.design_d", "must be > 0.5");
  q = p;
  q.pressure_setpoint_schedule.points.clear();
  ExpectRefused(q, "controller.pressure_setpoint_schedule", "controller.type is 'pi_scheduled'");
}

}  // namespace
}  // namespace awdsim

namespace awdsim {
namespace {

// The schedule leaves an interval only past its boundary by the hysteresis band: a variable
// rippling ±20 % around a boundary stays put with a 25 % band, a real move switches.
TEST(GainScheduleHysteresis, SwitchesOnlyPastTheBand) {
  const std::vector<double> bounds{1.0, 2.0, 4.0, 8.0};
  const double band = 0.25;
  EXPECT_EQ(GainSchedule::Hysteretic(bounds, 0, 2.4, band), 0u);   // < 2·1.25
  EXPECT_EQ(GainSchedule::Hysteretic(bounds, 0, 2.6, band), 1u);   // > 2·1.25
  EXPECT_EQ(GainSchedule::Hysteretic(bounds, 1, 1.6, band), 1u);   // > 2·0.75
  EXPECT_EQ(GainSchedule::Hysteretic(bounds, 1, 1.4, band), 0u);   // <= 2·0.75
  EXPECT_EQ(GainSchedule::Hysteretic(bounds, 0, 20.0, band), 2u);  // across two, clamped last
  EXPECT_EQ(GainSchedule::Hysteretic(bounds, 2, 0.1, band), 0u);   // down to the first
  // no band: the plain interval rule
  EXPECT_EQ(GainSchedule::Hysteretic(bounds, 0, 2.01, 0.0), 1u);
  // a ±20 % ripple around the 2.0 boundary never switches
  std::size_t current = 1;
  for (int i = 0; i < 100; ++i) {
    current =
        GainSchedule::Hysteretic(bounds, current, 2.0 * (1.0 + 0.2 * std::sin(0.3 * i)), band);
    EXPECT_EQ(current, 1u) << i;
  }
}

}  // namespace
}  // namespace awdsim
