#include "coupling/stepper_motor.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

namespace awdsim {
namespace {

// all positions below are whole steps or short binary fractions, so comparisons are exact

TEST(StepperMotor, StartsFullyOpen) {
  const StepperMotor motor{CouplingParams{}};
  EXPECT_EQ(motor.PositionSteps(), 0.0);
  EXPECT_EQ(motor.Closure(), 0.0);
  EXPECT_EQ(motor.StepsTravelled(), 0);
}

TEST(StepperMotor, MovesOneStepPerTickAndNeverOvershoots) {
  const CouplingParams p;
  StepperMotor motor(p);
  motor.SetTarget(100.0 / p.stepper_steps, true);
  EXPECT_EQ(motor.TargetSteps(), 100.0);
  for (int tick = 1; tick <= 150; ++tick) {
    motor.Tick();
    ASSERT_EQ(motor.PositionSteps(), std::min(tick, 100)) << "tick " << tick;
  }
  EXPECT_EQ(motor.Closure(), 100.0 / p.stepper_steps);
  EXPECT_EQ(motor.StepsTravelled(), 100);
}

TEST(StepperMotor, ReversesOneStepPerTickAndCountsTravel) {
  const CouplingParams p;
  StepperMotor motor(p);
  motor.SetTarget(100.0 / p.stepper_steps, true);
  for (int tick = 0; tick < 50; ++tick) motor.Tick();
  ASSERT_EQ(motor.PositionSteps(), 50.0);
  motor.SetTarget(20.0 / p.stepper_steps, true);
  for (int tick = 1; tick <= 40; ++tick) {
    motor.Tick();
    ASSERT_EQ(motor.PositionSteps(), std::max(50 - tick, 20)) << "tick " << tick;
  }
  EXPECT_EQ(motor.StepsTravelled(), 50 + 30);
}

TEST(StepperMotor, QuantisesTheTargetToWholeSteps) {
  const CouplingParams p;
  StepperMotor motor(p);
  motor.SetTarget(0.5012, true);  // 128.3 steps
  EXPECT_EQ(motor.TargetSteps(), 128.0);
  motor.SetTarget(0.5030, true);  // 128.77 steps
  EXPECT_EQ(motor.TargetSteps(), 129.0);
  motor.SetTarget(1.7, true);  // clamped to the full travel
  EXPECT_EQ(motor.TargetSteps(), p.stepper_steps);
  motor.SetTarget(-0.2, true);
  EXPECT_EQ(motor.TargetSteps(), 0.0);
}

TEST(StepperMotor, UnpoweredReturnsToFullyOpenAtTheStepRate) {
  const CouplingParams p;
  StepperMotor motor(p);
  motor.SetTarget(0.25, true);  // 64 steps
  for (int tick = 0; tick < 64; ++tick) motor.Tick();
  ASSERT_EQ(motor.PositionSteps(), 64.0);
  motor.SetTarget(0.8, false);  // windings demagnetised: the spring opens the needle
  for (int tick = 1; tick <= 70; ++tick) {
    motor.Tick();
    ASSERT_EQ(motor.PositionSteps(), std::max(64 - tick, 0)) << "tick " << tick;
  }
  EXPECT_EQ(motor.Closure(), 0.0);
  EXPECT_EQ(motor.StepsTravelled(), 128);
}

TEST(StepperMotor, WithoutRateLimitOneTickReachesTheTarget) {
  CouplingParams p;
  p.stepper_rate_limit = false;
  StepperMotor motor(p);
  motor.SetTarget(0.75, true);
  EXPECT_EQ(motor.PositionSteps(), 0.0);  // moves on the Tick, not on SetTarget
  motor.Tick();
  EXPECT_EQ(motor.PositionSteps(), 192.0);
  EXPECT_EQ(motor.StepsTravelled(), 192);
}

TEST(StepperMotor, WithoutQuantisationTheLastStepIsFractional) {
  CouplingParams p;
  p.stepper_quantisation = false;
  StepperMotor motor(p);
  motor.SetTarget(0.3, true);  // 76.8 steps (0.3·256 is exact: a power-of-two scaling)
  for (int tick = 0; tick < 76; ++tick) motor.Tick();
  EXPECT_EQ(motor.PositionSteps(), 76.0);
  motor.Tick();
  EXPECT_EQ(motor.PositionSteps(), 0.3 * 256);
  EXPECT_EQ(motor.Closure(), 0.3);
  EXPECT_EQ(motor.StepsTravelled(), 77);  // 76.8 rounded
}

TEST(StepperMotor, ResetReturnsToRest) {
  const CouplingParams p;
  StepperMotor motor(p);
  motor.SetTarget(0.5, true);
  for (int tick = 0; tick < 10; ++tick) motor.Tick();
  motor.Reset();
  EXPECT_EQ(motor.PositionSteps(), 0.0);
  EXPECT_EQ(motor.TargetSteps(), 0.0);
  EXPECT_EQ(motor.StepsTravelled(), 0);
}

}  // namespace
}  // namespace awdsim
