// `awdsim design` (app/design_command.h) against the design equations of thesis ch. 5.2.2 on
// the linearised plant β/(s + α) of ch. 3.2.2, and a hand calculation of the sensitivity peak.

#include "app/design_command.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "common/input_error.h"

namespace awdsim {
namespace {

bool IsDesignPoint(const DesignReport& r, const ClosedLoopPoint& p) {
  const auto& dd = r.schedule.design_stiffness_Pa_s_m3;
  return std::find(dd.begin(), dd.end(), p.stiffness_Pa_s_m3) != dd.end();
}

// at each interval's design point (ω_i, δ_j) the scheduled loop has the designed damping ζ and
// ω_cl = d·α; the issue asks 1 %, the closed form is exact up to rounding (1e-9)
TEST(DesignCommand, ScheduledPolesAtTheDesignPointsAreTheDesign) {
  for (double d : {1.5, 1.75, 2.0, 2.5}) {
    ControllerParams p;
    p.design_zeta = 0.7;
    p.design_d = d;
    const DesignReport r = ComputeDesign(p);
    int checked = 0;
    for (const ClosedLoopPoint& c : r.points) {
      if (!c.scheduled || !IsDesignPoint(r, c)) continue;
      ++checked;
      const double w_cl = d * c.alpha_1_s;
      EXPECT_NEAR(c.damping, 0.7, 1e-9) << d;
      EXPECT_NEAR(c.natural_frequency_rad_s / w_cl, 1.0, 1e-9) << d;
      // the poles themselves: −ζω_cl ± jω_cl·sqrt(1 − ζ²)
      EXPECT_NEAR(c.pole1.real(), -0.7 * w_cl, 1e-9 * w_cl);
      EXPECT_NEAR(std::abs(c.pole1.imag()), w_cl * std::sqrt(1 - 0.49), 1e-9 * w_cl);
      EXPECT_NEAR(std::abs(c.pole1 * c.pole2), w_cl * w_cl, 1e-9 * w_cl * w_cl);
    }
    // 5 K intervals × 4 Ti intervals
    EXPECT_EQ(checked, 20);
  }
}

// inside an interval the loop is designed for its worst case: with K from ω* the closed loop is
// s² + 2ζd·α·s + d²·α·α*, so its damping is ζ·sqrt(α/α*) >= ζ wherever δ <= δ* (α >= α*)
TEST(DesignCommand, ScheduledLoopIsBetterDampedInsideAnInterval) {
  ControllerParams p;
  const DesignReport r = ComputeDesign(p);
  for (const ClosedLoopPoint& c : r.points) {
    if (!c.scheduled) continue;
    const std::size_t j = r.schedule.StiffnessInterval(c.stiffness_Pa_s_m3);
    const double alpha_star = p.design_elasticity_Pa_m3 / r.schedule.design_stiffness_Pa_s_m3[j];
    EXPECT_NEAR(c.damping, p.design_zeta * std::sqrt(c.alpha_1_s / alpha_star), 1e-9);
    EXPECT_GE(c.damping, p.design_zeta * (1 - 1e-12));
  }
}

// the sensitivity peak of the design by hand: with x = (w/ω_cl)², a = 1/d, b = 4ζ²,
// |S|² = x(x + a²)/((1 − x)² + b·x), whose derivative vanishes where
// (b − 2 − a²)·x² + 2x + a² = 0 (expand the quotient rule; the cubic terms cancel)
TEST(DesignCommand, SensitivityPeakMatchesTheHandCalculation) {
  const double zeta = 0.7, d = 1.5;
  const double a2 = 1.0 / (d * d), b = 4 * zeta * zeta;
  const double c2 = b - 2 - a2;  // −0.484: one positive root
  const double x = (-2.0 - std::sqrt(4.0 - 4.0 * c2 * a2)) / (2.0 * c2);
  const double ms = std::sqrt(x * (x + a2) / ((1 - x) * (1 - x) + b * x));  // 1.0277
  ControllerParams p;
  p.design_zeta = zeta;
  p.design_d = d;
  const DesignReport r = ComputeDesign(p);
  int checked = 0;
  for (const ClosedLoopPoint& c : r.points) {
    if (!c.scheduled || !IsDesignPoint(r, c)) continue;
    ++checked;
    // golden section to 1e-17 in ln w, at a smooth maximum: |S| is exact to ~1e-12
    EXPECT_NEAR(c.sensitivity_peak, ms, 1e-9);
  }
  EXPECT_GT(checked, 0);
  EXPECT_GT(ms, 1.0);  // slightly above one, far below the thesis's bound of two
  EXPECT_LT(ms, 2.0);
}

// the constant PI is the scenario's when given, and then the poles move with δ (fig. 5-2)
TEST(DesignCommand, ConstantPiIsTheScenariosAndItsPolesMoveWithDelta) {
  ControllerParams p;
  p.gain_s_m3 = 9.89e5;  // scenarios/bench/pi_10rpm.yaml
  p.integral_time_s = 0.1632;
  const DesignReport r = ComputeDesign(p);
  EXPECT_EQ(r.constant_source, "scenario");
  double lowest = INFINITY, highest = 0.0;
  for (const ClosedLoopPoint& c : r.points) {
    if (c.scheduled) continue;
    EXPECT_EQ(c.gain_s_m3, 9.89e5);
    lowest = std::min(lowest, c.damping);
    highest = std::max(highest, c.damping);
  }
  EXPECT_GT(highest / lowest, 2.0);  // unscheduled, the damping varies a lot over δ and ω
}

TEST(DesignCommand, WritesTheCsvFilesAndRefusesABadDesign) {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / "awdsim_design_test";
  std::filesystem::remove_all(dir);
  DesignOptions o;
  o.zeta = 0.7;
  o.d = 2.0;
  o.out_dir = dir.string();
  RunDesignCommand(o);
  std::ifstream in(dir / "schedule.csv");
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  EXPECT_EQ(std::count(s.begin(), s.end(), '\n'), 1 + 5 + 4);  // header, 5 K and 4 Ti rows
  EXPECT_TRUE(std::filesystem::exists(dir / "poles.csv"));
  o.d = 0.5;  // 2·0.7·0.5 − 1 < 0: K <= 0
  EXPECT_THROW(RunDesignCommand(o), InputError);
  o.d = -1.0;
  EXPECT_THROW(RunDesignCommand(o), InputError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace awdsim
