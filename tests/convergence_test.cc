// Convergence as the macro step halves: the bench's rates (A/D 2 ms, controller 10 ms, stepper
// 1 ms) are fixed periods, so halving step_s only changes where CVODE stops; the answer must
// not depend on it beyond the solver's tolerance.

#include <gtest/gtest.h>

#include <cmath>

#include "bench_test_util.h"
#include "sim/bench_metrics.h"

namespace awdsim {
namespace {

using test::BenchRun;
using test::RunBench;
using test::SourcePath;

double MaxDifferenceAtCommonTimes(const BenchRun& coarse, const BenchRun& fine) {
  // fine has twice the samples: fine[2j] is at coarse[j]'s time
  double worst = 0.0;
  for (std::size_t j = 0; j < coarse.t.size(); ++j) {
    EXPECT_DOUBLE_EQ(coarse.t[j], fine.t[2 * j]);
    worst = std::max(worst, std::abs(coarse.p[j] - fine.p[2 * j]));
  }
  return worst;
}

TEST(Convergence, PressureIndependentOfMacroStep) {
  for (const char* file :
       {"scenarios/bench/pi_10rpm.yaml", "scenarios/bench/open_loop_20rpm.yaml"}) {
    SCOPED_TRACE(file);
    const auto run = [&](const char* step) {
      return RunBench(LoadScenarioFile(SourcePath(file), {std::string("step_s=") + step}));
    };
    const BenchRun r1 = run("1e-3");
    const BenchRun r2 = run("5e-4");
    const BenchRun r4 = run("2.5e-4");
    const double d12 = MaxDifferenceAtCommonTimes(r1, r2);
    const double d24 = MaxDifferenceAtCommonTimes(r2, r4);
    // CVODE's local error is rtol·|p| = 1e−8·7e6 = 0.07 Pa per step; over a run the global
    // error stays well below 1e−6 of the 70 bar range (7 Pa). Every input change happens on a
    // 1 ms boundary, so neither difference may exceed it.
    EXPECT_LT(d12, 7.0);
    EXPECT_LT(d24, 7.0);
    // and the key metrics agree to 0.1 %
    const auto metrics = [&](const char* step) {
      BenchSimulation sim(LoadScenarioFile(SourcePath(file), {std::string("step_s=") + step}));
      sim.Run();
      return ComputeBenchMetrics(sim);
    };
    const BenchMetrics m1 = metrics("1e-3");
    const BenchMetrics m2 = metrics("5e-4");
    ASSERT_EQ(m1.steps.size(), m2.steps.size());
    for (std::size_t i = 0; i < m1.steps.size(); ++i) {
      EXPECT_NEAR(m1.steps[i].response.y_final, m2.steps[i].response.y_final,
                  1e-3 * std::abs(m1.steps[i].response.y_final));
      EXPECT_NEAR(m1.steps[i].response.rise_time_s, m2.steps[i].response.rise_time_s,
                  1e-3 * m1.steps[i].response.rise_time_s + 1e-3);
    }
  }
}

}  // namespace
}  // namespace awdsim
