#include "controllers/three_point_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace awdsim {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

ControllerParams MakeParams() {
  ControllerParams p;
  p.type = "three_point";
  p.initial_stiffness_Pa_s_m3 = 3.0e12;
  p.pressure_setpoint_schedule.points = {{0.0, 5.0e6}};
  return p;
}

// Outside the band the command moves by rate·h per sample, inside it holds.
TEST(ThreePointController, MovesAtItsRateAndHoldsInTheBand) {
  const ControllerParams p = MakeParams();
  const double step = p.three_point_rate_Pa_s_m3_s * p.sample_time_s;
  ThreePointController c(p);
  EcuInputs in;
  in.pressure_measured_Pa = 5.0e6 - 2.0 * p.three_point_dead_band_Pa;  // too low: stiffer
  for (int n = 1; n <= 10; ++n) {
    const double expected = 3.0e12 + n * step;
    EXPECT_NEAR(c.Step(in).stiffness_cmd_Pa_s_m3, expected, n * kEps * expected);
  }
  const double held = 3.0e12 + 10 * step;
  in.pressure_measured_Pa = 5.0e6 - p.three_point_dead_band_Pa;  // on the band edge: hold
  EXPECT_NEAR(c.Step(in).stiffness_cmd_Pa_s_m3, held, 10 * kEps * held);
  in.pressure_measured_Pa = 5.0e6 + p.three_point_dead_band_Pa;
  EXPECT_NEAR(c.Step(in).stiffness_cmd_Pa_s_m3, held, 10 * kEps * held);
  in.pressure_measured_Pa = 5.0e6 + 2.0 * p.three_point_dead_band_Pa;  // too high: softer
  EXPECT_NEAR(c.Step(in).stiffness_cmd_Pa_s_m3, held - step, 12 * kEps * held);
}

TEST(ThreePointController, ClampsToTheLimits) {
  ControllerParams p = MakeParams();
  p.initial_stiffness_Pa_s_m3 = p.stiffness_max_Pa_s_m3;
  ThreePointController c(p);
  EcuInputs in;
  in.pressure_measured_Pa = 0.0;
  const ValveCommand out = c.Step(in);
  EXPECT_EQ(out.stiffness_cmd_Pa_s_m3, p.stiffness_max_Pa_s_m3);
  EXPECT_TRUE(out.output_limited);
  c.Reset();
  in.pressure_measured_Pa = 5.0e6;
  EXPECT_EQ(c.Step(in).stiffness_cmd_Pa_s_m3, p.stiffness_max_Pa_s_m3);
}

}  // namespace
}  // namespace awdsim
