// A bench run's metrics against identities of its own logged signals: the needle travel is the
// total variation of the logged stepper position (one step per 1 ms sample at most), the clutch
// energy at constant slip speed is ω·∫T dt; and output.metrics narrows what is reported.
#include <gtest/gtest.h>

#include <cmath>

#include "metrics/metric_catalog.h"
#include "metrics/signal_metrics.h"
#include "scenarios/scenario_loader.h"
#include "sim/bench_simulation.h"
#include "sim/metric_list.h"
#include "sim/run_scenario.h"

namespace awdsim {
namespace {

std::string Src(const std::string& rel) { return std::string(AWDSIM_SOURCE_DIR) + "/" + rel; }

Scenario ShortPi(std::vector<std::string> extra = {}) {
  std::vector<std::string> set = {"duration_s=2",
                                  "controller.pressure_setpoint_schedule=[[0,3e6],[1,5e6]]"};
  set.insert(set.end(), extra.begin(), extra.end());
  return LoadScenarioFile(Src("scenarios/bench/pi_10rpm.yaml"), set);
}

TEST(RunMetrics, NeedleTravelAndClutchEnergyMatchTheLoggedSignals) {
  const Scenario s = ShortPi();
  BenchSimulation sim(s);
  sim.Run();
  const BenchMetrics m = ComputeBenchMetrics(sim);
  const SignalTable& tab = sim.signals();
  const std::vector<double> needle = tab.Column(tab.Index("needle_position_steps"));
  // the stepper starts fully open (0) and moves at most one step per 1 ms tick; each row logs
  // the position after that step's tick, so the log misses only the move before row 0
  ASSERT_GT(m.needle_travel_steps, 0);
  EXPECT_EQ(std::abs(needle[0]) + TotalVariation(needle),
            static_cast<double>(m.needle_travel_steps));
  // constant slip speed ω on the bench: ∫|T·ω| dt = ω·∫T dt (T >= 0), up to rounding of the
  // two sums of 2000 terms
  const std::vector<double> t = tab.Column(tab.Index("time_s"));
  const std::vector<double> torque = tab.Column(tab.Index("clutch_torque_Nm"));
  const double expected = s.bench.slip_speed_rad_s * Integral(t, torque, 0.0, s.duration_s);
  EXPECT_GT(m.clutch_energy_J, 0.0);
  EXPECT_NEAR(m.clutch_energy_J, expected, 1e-12 * expected);
  // IAE of the first step >= |ISE / (max error)|: the error never exceeds the 3 MPa step
  const BenchStepMetrics& step = m.steps[0];
  EXPECT_GE(step.errors.iae * 3e6 * (1 + 1e-12), step.errors.ise);
  EXPECT_GE(step.errors.itae, 0.0);
}

TEST(RunMetrics, OutputMetricsSelectsWhatIsReported) {
  RunFiles files;
  const RunReport all = SimulateScenario(ShortPi(), &files);
  const RunReport some =
      SimulateScenario(ShortPi({"output.metrics=[needle_travel_steps,rise_time_s]"}), &files);
  // catalogue order, every step: step0/1 rise times, then the run total
  ASSERT_EQ(some.metric_list.size(), 3u);
  EXPECT_EQ(some.metric_list[0].name, "step0_rise_time_s");
  EXPECT_EQ(some.metric_list[1].name, "step1_rise_time_s");
  EXPECT_EQ(some.metric_list[2].name, "needle_travel_steps");
  EXPECT_GT(all.metric_list.size(), some.metric_list.size());
  for (const NamedMetric& x : some.metric_list) {
    bool found = false;
    for (const NamedMetric& y : all.metric_list) found |= y.name == x.name && y.value == x.value;
    EXPECT_TRUE(found) << x.name;  // the same values, only fewer
  }
  // metrics.json's flat object holds exactly the selection; the full records stay
  const std::string& json = files.metrics_json;
  const std::size_t flat = json.find("\"metrics\": {");
  ASSERT_NE(flat, std::string::npos);
  EXPECT_NE(json.find("\"step1_rise_time_s\"", flat), std::string::npos);
  EXPECT_EQ(json.find("\"step1_iae_Pa_s\"", flat), std::string::npos);
  EXPECT_NE(json.find("\"iae_Pa_s\""), std::string::npos);  // in the steps records
}

// the run's list and the catalogue (which output.metrics accepts) name the same metrics in the
// same order, so every listed metric can be selected and every selectable one is listed
TEST(RunMetrics, ListsAndCatalogueAgree) {
  auto catalogue = [](const char* kind, bool per_step) {
    std::vector<std::string> names;
    for (const MetricInfo& m : MetricCatalog())
      if (m.kind == kind && m.per_step == per_step) names.emplace_back(m.name);
    return names;
  };
  BenchMetrics bench;
  bench.steps.resize(1);
  std::vector<std::string> step_names, total_names;
  for (const NamedMetric& x : BenchMetricList(bench)) {
    const std::string base(CatalogName(x.name));
    (base == x.name ? total_names : step_names).push_back(base);
  }
  EXPECT_EQ(step_names, catalogue("bench", true));
  EXPECT_EQ(total_names, catalogue("bench", false));
  std::vector<std::string> car_names;
  for (const NamedMetric& x : CarMetricList(CarMetrics{})) car_names.push_back(x.name);
  EXPECT_EQ(car_names, catalogue("vehicle", false));
  EXPECT_TRUE(catalogue("vehicle", true).empty());
}

}  // namespace
}  // namespace awdsim
