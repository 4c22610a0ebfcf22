#include "controllers/p_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace awdsim {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// v = δ0 + K·e, clamped; no memory.
TEST(PController, IsBiasPlusGainTimesErrorClamped) {
  ControllerParams p;
  p.type = "p";
  p.gain_s_m3 = 1.0e6;
  p.p_bias_Pa_s_m3 = 3.0e12;
  p.pressure_setpoint_schedule.points = {{0.0, 5.0e6}};
  PController c(p);
  EcuInputs in;
  for (double e : {0.0, 1.0e5, -2.0e5, 1.0e5}) {
    in.pressure_measured_Pa = 5.0e6 - e;
    const double expected = 3.0e12 + 1.0e6 * e;
    EXPECT_NEAR(c.Step(in).stiffness_cmd_Pa_s_m3, expected, 2 * kEps * expected);
  }
  in.pressure_measured_Pa = -1.0e6;  // e = 6e6: v = 3e12 + 6e12 = 9e12 beyond max 8e12
  const ValveCommand out = c.Step(in);
  EXPECT_EQ(out.stiffness_cmd_Pa_s_m3, p.stiffness_max_Pa_s_m3);
  EXPECT_TRUE(out.output_limited);
}

}  // namespace
}  // namespace awdsim
