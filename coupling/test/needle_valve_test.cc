#include "coupling/needle_valve.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace awdsim {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

TEST(NeedleValve, EndpointsAndGeometricMidpointAtReferenceTemperature) {
  const CouplingParams p;
  const NeedleValve valve(p);
  const double t_ref = p.oil_reference_temperature_degC;
  const double open = p.valve_stiffness_open_Pa_s_m3;
  const double closed = p.valve_stiffness_closed_Pa_s_m3;
  // exp(0) = 1 and exp(−b·0) = 1 exactly
  EXPECT_EQ(valve.Stiffness_Pa_s_m3(0.0, t_ref), open);
  // exp(ln r) and the product: a few roundings, 4 eps
  EXPECT_NEAR(valve.Stiffness_Pa_s_m3(1.0, t_ref), closed, 4 * kEps * closed);
  const double mid = std::sqrt(open * closed);
  EXPECT_NEAR(valve.Stiffness_Pa_s_m3(0.5, t_ref), mid, 4 * kEps * mid);
}

TEST(NeedleValve, HotterOilIsThinnerAndGivesLowerStiffness) {
  const CouplingParams p;
  const NeedleValve valve(p);
  const double t_ref = p.oil_reference_temperature_degC;
  for (double t_degC : {-20.0, 20.0, 90.0}) {
    const double ratio = valve.Stiffness_Pa_s_m3(0.4, t_degC) / valve.Stiffness_Pa_s_m3(0.4, t_ref);
    const double expected = std::exp(-p.oil_viscosity_coeff_1_K * (t_degC - t_ref));
    EXPECT_NEAR(ratio, expected, 8 * kEps * expected);  // two exps and a ratio: 8 eps
    EXPECT_EQ(valve.ViscosityRatio(t_degC), expected);
  }
  EXPECT_LT(valve.Stiffness_Pa_s_m3(0.4, 90.0), valve.Stiffness_Pa_s_m3(0.4, 20.0));
}

TEST(NeedleValve, ClosureInvertsTheValveLaw) {
  const CouplingParams p;
  const NeedleValve valve(p);
  for (double t_degC : {0.0, 40.0, 100.0}) {
    for (double x : {0.0, 0.1, 0.37, 0.5, 0.9, 1.0}) {
      // x → δ → x: ≈ 3 eps relative in δ becomes 3 eps absolute in ln δ, plus the log's own
      // rounding ≤ eps·|ln|; divided by ln(δc/δo) = 5.7: below 8 eps absolute
      EXPECT_NEAR(valve.Closure(valve.Stiffness_Pa_s_m3(x, t_degC), t_degC), x, 8 * kEps);
    }
    for (double delta : {3.0e11, 1.0e12, 7.0e12}) {
      const double x = valve.Closure(delta, t_degC);
      if (x <= 0.0 || x >= 1.0) continue;  // outside the valve's reach at this temperature
      // δ → x → δ: x carries ~4 eps absolute, times ln(δc/δo) = 5.7 in the exponent: 32 eps
      EXPECT_NEAR(valve.Stiffness_Pa_s_m3(x, t_degC), delta, 32 * kEps * delta);
    }
  }
}

TEST(NeedleValve, ClosureIsClampedToTheNeedleTravel) {
  const CouplingParams p;
  const NeedleValve valve(p);
  const double t = p.oil_reference_temperature_degC;
  EXPECT_EQ(valve.Closure(0.5 * p.valve_stiffness_open_Pa_s_m3, t), 0.0);
  EXPECT_EQ(valve.Closure(2.0 * p.valve_stiffness_closed_Pa_s_m3, t), 1.0);
  EXPECT_EQ(valve.Closure(0.0, t), 0.0);
  EXPECT_EQ(valve.Closure(-1.0e12, t), 0.0);
  EXPECT_EQ(valve.Closure(std::numeric_limits<double>::infinity(), t), 1.0);
}

}  // namespace
}  // namespace awdsim
