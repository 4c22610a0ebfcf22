#include "controllers/pi_scheduled_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace awdsim {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

ControllerParams MakeParams() {
  ControllerParams p;
  // these tests step the scheduling variables across boundaries on purpose: no hysteresis
  // (GainScheduleHysteresis tests it)
  p.schedule_hysteresis = 0.0;
  p.type = "pi_scheduled";
  p.design_d = 1.75;
  p.initial_stiffness_Pa_s_m3 = 3.0e12;  // δ interval (2e12, 4e12]
  p.pressure_setpoint_schedule.points = {{0.0, 5.0e6}};
  return p;
}

// With K and Ti fixed (constant ω, command inside one δ interval, unsaturated) the scheduled PI
// is the PI: v(k) = K·e + I0 + (k + 1)·K·h/Ti·e, K and Ti from the schedule.
TEST(PiScheduledController, FixedScheduleIsThePi) {
  const ControllerParams p = MakeParams();
  PiScheduledController pi(p);
  const double e = 1.0e4;
  EcuInputs in;
  in.slip_speed_rad_s = 1.047;
  in.pressure_measured_Pa = 5.0e6 - e;
  const double k = pi.schedule().gain_s_m3[1];
  const double ti = pi.schedule().integral_time_s[2];
  for (int n = 0; n < 20; ++n) {
    const double u = pi.Step(in).stiffness_cmd_Pa_s_m3;
    EXPECT_EQ(pi.gain_s_m3(), k);
    EXPECT_EQ(pi.integral_time_s(), ti);
    const double expected = k * e + 3.0e12 + (n + 1) * k * p.sample_time_s / ti * e;
    EXPECT_NEAR(u, expected, (n + 3) * kEps * expected);  // a sum of n + 3 terms ~1e12
  }
}

// Bumpless transfer (thesis 5.2.1): at constant error, K changing between two samples moves
// the command only by the integral increment K_new·h/Ti·e; without the I correction it jumps
// by (K_new − K_old)·e on top.
TEST(PiScheduledController, GainChangeIsBumpless) {
  const ControllerParams p = MakeParams();
  const double e = 2.0e4;
  for (bool bumpless : {true, false}) {
    SCOPED_TRACE(bumpless);
    PiScheduledController pi(p, bumpless);
    EcuInputs in;
    in.pressure_measured_Pa = 5.0e6 - e;
    in.slip_speed_rad_s = 1.0;  // interval 1
    double u_old = 0.0;
    for (int n = 0; n < 5; ++n) u_old = pi.Step(in).stiffness_cmd_Pa_s_m3;
    const double k_old = pi.gain_s_m3();
    in.slip_speed_rad_s = 2.0;  // interval 3: K drops by ~half
    const double u_new = pi.Step(in).stiffness_cmd_Pa_s_m3;
    const double k_new = pi.gain_s_m3();
    ASSERT_LT(k_new, 0.6 * k_old);
    const double increment = k_new * p.sample_time_s / pi.integral_time_s() * e;
    const double jump = bumpless ? 0.0 : (k_new - k_old) * e;
    // rounding of ~3e12 values: 8 eps of the command
    EXPECT_NEAR(u_new - u_old, increment + jump, 8 * kEps * u_new);
  }
}

// Ti follows the controller's own last command: a command that crosses a δ boundary selects
// the next interval's Ti at the following sample, and the command stays continuous.
TEST(PiScheduledController, IntegralTimeFollowsTheLastCommand) {
  ControllerParams p = MakeParams();
  p.initial_stiffness_Pa_s_m3 = 1.9e12;  // δ interval (1e12, 2e12]
  PiScheduledController pi(p);
  EcuInputs in;
  in.slip_speed_rad_s = 1.0;
  in.pressure_measured_Pa = 5.0e6 - 1.0e5;
  pi.Step(in);
  EXPECT_EQ(pi.integral_time_s(), pi.schedule().integral_time_s[1]);
  double u = 0.0;
  for (int n = 0; n < 200 && u <= 2.0e12; ++n) u = pi.Step(in).stiffness_cmd_Pa_s_m3;
  ASSERT_GT(u, 2.0e12);
  pi.Step(in);
  EXPECT_EQ(pi.integral_time_s(), pi.schedule().integral_time_s[2]);
}

// Tracking as in PiController: saturated at constant e, v − u settles at K·Tt·e/Ti.
TEST(PiScheduledController, TrackingBoundsTheWindup) {
  const ControllerParams p = MakeParams();
  PiScheduledController pi(p);
  const double e = 2.0e6;
  EcuInputs in;
  in.slip_speed_rad_s = 1.0;
  in.pressure_measured_Pa = 5.0e6 - e;
  for (int n = 0; n < 400; ++n) pi.Step(in);
  const double v = pi.gain_s_m3() * e + pi.integral_Pa_s_m3();
  const double gap = pi.gain_s_m3() * p.tracking_time_s * e / pi.integral_time_s();
  // geometric convergence with factor 2/3 per step: exact to rounding after 400 steps
  EXPECT_NEAR(v - p.stiffness_max_Pa_s_m3, gap, 1e-9 * gap);
}

TEST(PiScheduledController, ResetRestoresInitialState) {
  PiScheduledController pi(MakeParams());
  EcuInputs in;
  in.slip_speed_rad_s = 1.0;
  in.pressure_measured_Pa = 4.0e6;
  const double first = pi.Step(in).stiffness_cmd_Pa_s_m3;
  in.slip_speed_rad_s = 2.0;
  for (int n = 0; n < 10; ++n) pi.Step(in);
  pi.Reset();
  in.slip_speed_rad_s = 1.0;
  EXPECT_EQ(pi.Step(in).stiffness_cmd_Pa_s_m3, first);
}

}  // namespace
}  // namespace awdsim
