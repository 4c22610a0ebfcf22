#include "coupling/valve_actuator.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "coupling/needle_valve.h"

namespace awdsim {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// Relative stiffness error of a needle on the nearest whole step: half a step in x is a factor
// (δ_closed/δ_open)^(1/(2N)) in δ (about 1.1 % with the defaults).
double HalfStepRelativeError(const CouplingParams& p) {
  return std::pow(p.valve_stiffness_closed_Pa_s_m3 / p.valve_stiffness_open_Pa_s_m3,
                  0.5 / p.stepper_steps) -
         1.0;
}

void TickFullTravel(ValveActuator& actuator, const CouplingParams& p) {
  for (int tick = 0; tick < p.stepper_steps; ++tick) actuator.Tick();
}

TEST(ValveActuator, StartsFullyOpen) {
  const CouplingParams p;
  const ValveActuator actuator(p);
  const NeedleValve valve(p);
  EXPECT_EQ(actuator.Stiffness_Pa_s_m3(70.0), valve.Stiffness_Pa_s_m3(0.0, 70.0));
  EXPECT_EQ(actuator.LimitedCommand_Pa_s_m3(), p.valve_stiffness_open_Pa_s_m3);
  EXPECT_EQ(actuator.stepper().PositionSteps(), 0.0);
}

TEST(ValveActuator, TableCompensatesTemperatureWithinStepperQuantisation) {
  const CouplingParams p;
  for (double t_degC : {10.0, 40.0, 85.0}) {
    for (double cmd : {5.0e11, 1.0e12, 4.0e12}) {
      ValveActuator actuator(p);
      actuator.Command(cmd, t_degC, true);
      TickFullTravel(actuator, p);
      // the nearest whole step, plus the table's round trip (32 eps, needle_valve_test)
      const double tol = (HalfStepRelativeError(p) + 32 * kEps) * cmd;
      EXPECT_NEAR(actuator.Stiffness_Pa_s_m3(t_degC), cmd, tol)
          << "T = " << t_degC << ", cmd = " << cmd;
    }
  }
}

TEST(ValveActuator, NeedleReachesTheTargetAtOneStepPerTick) {
  const CouplingParams p;
  ValveActuator actuator(p);
  actuator.Command(2.0e12, 40.0, true);
  const double target = actuator.stepper().TargetSteps();
  ASSERT_GT(target, 10.0);
  for (int tick = 1; tick <= static_cast<int>(target); ++tick) {
    actuator.Tick();
    ASSERT_EQ(actuator.stepper().PositionSteps(), tick);
  }
  EXPECT_EQ(actuator.stepper().PositionSteps(), target);
}

TEST(ValveActuator, MeasuredTemperatureErrorShowsInTheStiffness) {
  CouplingParams p;
  p.stepper_quantisation = false;  // isolate the temperature effect
  ValveActuator actuator(p);
  const double cmd = 1.0e12;
  actuator.Command(cmd, 40.0, true);  // the ECU believes 40 °C
  TickFullTravel(actuator, p);
  const double expected = cmd * std::exp(-p.oil_viscosity_coeff_1_K * 20.0);  // oil at 60 °C
  EXPECT_NEAR(actuator.Stiffness_Pa_s_m3(60.0), expected, 32 * kEps * expected);
}

TEST(ValveActuator, SaturatedCommandIsLoggedAndDelivered) {
  const CouplingParams p;
  ValveActuator actuator(p);
  actuator.Command(1.0e10, 40.0, true);
  EXPECT_EQ(actuator.LimitedCommand_Pa_s_m3(), p.table_stiffness_min_Pa_s_m3);
  TickFullTravel(actuator, p);
  const double lo = p.table_stiffness_min_Pa_s_m3;
  EXPECT_NEAR(actuator.Stiffness_Pa_s_m3(40.0), lo, (HalfStepRelativeError(p) + 32 * kEps) * lo);
}

TEST(ValveActuator, UnpoweredOpensTheNeedle) {
  const CouplingParams p;
  ValveActuator actuator(p);
  actuator.Command(4.0e12, 40.0, true);
  TickFullTravel(actuator, p);
  actuator.Command(4.0e12, 40.0, false);
  TickFullTravel(actuator, p);
  EXPECT_EQ(actuator.stepper().PositionSteps(), 0.0);
  EXPECT_EQ(actuator.Stiffness_Pa_s_m3(40.0), p.valve_stiffness_open_Pa_s_m3);
}

TEST(ValveActuator, IdealDeliversTheCommandExactlyAndAtOnce) {
  CouplingParams p;
  p.ideal = true;
  ValveActuator actuator(p);
  const NeedleValve valve(p);
  EXPECT_EQ(actuator.Stiffness_Pa_s_m3(60.0), valve.Stiffness_Pa_s_m3(0.0, 60.0));
  for (double cmd : {3.3e12, 1.0e10, 1.0e14}) {  // inside and far outside the table limits
    actuator.Command(cmd, 20.0, true);
    EXPECT_EQ(actuator.Stiffness_Pa_s_m3(90.0), cmd);  // no Tick, any oil temperature
    EXPECT_EQ(actuator.LimitedCommand_Pa_s_m3(), cmd);
  }
  actuator.Command(3.3e12, 20.0, false);
  EXPECT_EQ(actuator.Stiffness_Pa_s_m3(40.0), p.valve_stiffness_open_Pa_s_m3);
  actuator.Command(3.3e12, 20.0, true);
  actuator.Reset();
  EXPECT_EQ(actuator.Stiffness_Pa_s_m3(40.0), p.valve_stiffness_open_Pa_s_m3);
}

}  // namespace
}  // namespace awdsim
