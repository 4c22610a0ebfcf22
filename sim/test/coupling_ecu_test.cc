// CouplingEcu::NextNeedleStep, the announcement the car relies on to step over needle steps
// without restarting CVODE: the valve's stiffness may change at a macro step only where it was
// announced one step before, or at a controller sample (a new target, which nobody knows in
// advance). Checked on the PI controller, whose needle moves nearly all the time, against a
// pressure reading that swings around its set-point.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "scenarios/scenario_loader.h"
#include "sim/coupling_ecu.h"

namespace awdsim {
namespace {

std::string Src(const std::string& rel) { return std::string(AWDSIM_SOURCE_DIR) + "/" + rel; }

struct Changes {
  long announced{0};    // at the announced step
  long at_samples{0};   // at a controller sample that was not announced
  long unexplained{0};  // anywhere else: the announcement missed it
  long announced_but_not_a_stepper_period{0};
};

Changes Walk(const std::vector<std::string>& overrides) {
  const Scenario s = LoadScenarioFile(Src("scenarios/bench/pi_10rpm.yaml"), overrides);
  CouplingEcu ecu(s);
  ecu.Reset(3e6);
  const long sample_every = std::lround(s.controller.sample_time_s / s.step_s);
  const long stepper_every = std::lround(s.coupling.stepper_step_period_s / s.step_s);
  Changes c;
  std::optional<long> announced;
  for (long k = 0; k < 3000; ++k) {
    const double t = static_cast<double>(k) * s.step_s;
    const double before = ecu.ValveStiffness_Pa_s_m3();
    EcuInputs bus;
    bus.slip_speed_rad_s = 1.0;
    ecu.Step(k, 3e6 + 1.5e6 * std::sin(2.0 * std::numbers::pi * 1.3 * t), bus);
    if (k > 0 && ecu.ValveStiffness_Pa_s_m3() != before) {
      if (announced && *announced == k)
        ++c.announced;
      else if (k % sample_every == 0)
        ++c.at_samples;
      else
        ++c.unexplained;
    }
    announced = ecu.NextNeedleStep(k);
    if (announced && (*announced <= k || *announced % stepper_every != 0))
      ++c.announced_but_not_a_stepper_period;
  }
  return c;
}

TEST(CouplingEcu, EveryNeedleStepButAWalksFirstIsAnnouncedOneStepAhead) {
  for (const char* period : {"0.001", "0.002"}) {
    const Changes c = Walk({std::string("coupling.stepper_step_period_s=") + period});
    std::printf("stepper period %s s: %ld announced, %ld at samples\n", period, c.announced,
                c.at_samples);
    EXPECT_EQ(c.unexplained, 0) << period;
    EXPECT_EQ(c.announced_but_not_a_stepper_period, 0) << period;
    // the swinging reading keeps the PI walking: most steps come announced (measured 731
    // against 237 at 1 ms, 824 against 110 at 2 ms; deterministic, no randomness in the walk)
    EXPECT_GT(c.announced, 3 * c.at_samples) << period;
    EXPECT_GT(c.at_samples, 0) << period;
  }
}

// The ideal valve follows each command at the sample itself: nothing is ever announced.
TEST(CouplingEcu, TheIdealValveAnnouncesNothing) {
  const Changes c = Walk({"coupling.ideal=true"});
  EXPECT_EQ(c.announced, 0);
  EXPECT_EQ(c.unexplained, 0);
  EXPECT_GT(c.at_samples, 10);
}

}  // namespace
}  // namespace awdsim
