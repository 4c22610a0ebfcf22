#include "controllers/pi_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace awdsim {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

ControllerParams MakeParams() {
  ControllerParams p;
  p.type = "pi";
  p.sample_time_s = 0.01;
  p.gain_s_m3 = 1.0e6;
  p.integral_time_s = 0.2;
  p.tracking_time_s = 0.03;
  p.stiffness_min_Pa_s_m3 = 1.0e11;
  p.stiffness_max_Pa_s_m3 = 1.0e13;
  p.initial_stiffness_Pa_s_m3 = 2.0e12;
  p.pressure_setpoint_schedule.points = {{0.0, 5.0e6}};
  return p;
}

// Unsaturated, constant error e: v(k) = K·e + I0 + (k + 1)·K·h/Ti·e (the thesis's Euler sum).
TEST(PiController, ConstantErrorIntegratesLinearly) {
  const ControllerParams p = MakeParams();
  PiController pi(p);
  const double e = 1.0e5;
  EcuInputs in;
  in.pressure_measured_Pa = 5.0e6 - e;
  for (int k = 0; k < 20; ++k) {
    in.time_s = k * p.sample_time_s;
    const ValveCommand out = pi.Step(in);
    const double expected = p.gain_s_m3 * e + p.initial_stiffness_Pa_s_m3 +
                            (k + 1) * p.gain_s_m3 * p.sample_time_s / p.integral_time_s * e;
    // a sum of k + 2 terms of size ~1e12: rounding bound (k + 2)·eps relative
    EXPECT_NEAR(out.stiffness_cmd_Pa_s_m3, expected, (k + 2) * kEps * expected);
    EXPECT_EQ(out.pressure_setpoint_Pa, 5.0e6);
  }
}

// Zero error holds the command at the integrator value: the PI has no proportional kick.
TEST(PiController, ZeroErrorHoldsInitialStiffness) {
  PiController pi(MakeParams());
  EcuInputs in;
  in.pressure_measured_Pa = 5.0e6;
  for (int k = 0; k < 5; ++k) EXPECT_EQ(pi.Step(in).stiffness_cmd_Pa_s_m3, 2.0e12);
}

// Saturated with constant error e, tracking settles where the two integrator inputs cancel:
// K·h/Ti·e + h/Tt·(u − v) = 0  =>  v − u = K·Tt·e/Ti (closed form of the anti-windup loop).
// Without tracking (Tt huge) v runs away linearly instead.
TEST(PiController, TrackingBoundsTheWindup) {
  ControllerParams p = MakeParams();
  const double e = 2.0e6;  // far above: drives v past stiffness_max
  EcuInputs in;
  in.pressure_measured_Pa = 5.0e6 - e;
  PiController pi(p);
  ValveCommand out;
  for (int k = 0; k < 400; ++k) out = pi.Step(in);
  EXPECT_EQ(out.stiffness_cmd_Pa_s_m3, p.stiffness_max_Pa_s_m3);
  const double v = p.gain_s_m3 * e + pi.integral_Pa_s_m3();
  const double expected_gap = p.gain_s_m3 * p.tracking_time_s * e / p.integral_time_s;
  // the gap converges geometrically with factor (1 − h/Tt) = 2/3 per step; after 400 steps it
  // is exact to rounding of the ~1e13 terms
  EXPECT_NEAR(v - p.stiffness_max_Pa_s_m3, expected_gap, 1e-9 * expected_gap);

  // without tracking the integrator winds up linearly: I = I0 + n·K·h/Ti·e after n samples
  p.tracking_time_s = 1e30;
  PiController no_tracking(p);
  const int n = 400;
  for (int k = 0; k < n; ++k) no_tracking.Step(in);
  const double windup =
      p.initial_stiffness_Pa_s_m3 + n * p.gain_s_m3 * p.sample_time_s / p.integral_time_s * e;
  EXPECT_NEAR(no_tracking.integral_Pa_s_m3(), windup, 1e-9 * windup);
  const double excess = p.gain_s_m3 * e + no_tracking.integral_Pa_s_m3() - p.stiffness_max_Pa_s_m3;
  EXPECT_GT(excess, 100.0 * expected_gap);
}

TEST(PiController, ResetRestoresInitialState) {
  PiController pi(MakeParams());
  EcuInputs in;
  in.pressure_measured_Pa = 1.0e6;
  const double first = pi.Step(in).stiffness_cmd_Pa_s_m3;
  for (int k = 0; k < 10; ++k) pi.Step(in);
  pi.Reset();
  EXPECT_EQ(pi.Step(in).stiffness_cmd_Pa_s_m3, first);
}

}  // namespace
}  // namespace awdsim
