// Real-time factor of the bench scenarios (wall time over simulated time), side by side with a
// baseline in the same process: the bare CVODE integration of the scalar pressure equation at
// the same macro step, i.e. the floor any coupling simulation on CVODE pays.
//
//   build/bench/awdsim_bench --benchmark_counters_tabular=true
//
// Counter "rtf" = wall seconds per simulated second (lower is better).

#include <benchmark/benchmark.h>

#include <string>

#include "numerics/cvode_solver.h"
#include "scenarios/scenario_loader.h"
#include "sim/run_scenario.h"

namespace {

std::string Src(const std::string& rel) { return std::string(AWDSIM_SOURCE_DIR) + "/" + rel; }

// dp/dt = c·(k·ω − (p − p_f)/δ) alone, constant inputs
class BarePressure final : public awdsim::OdeSystem {
 public:
  int Size() const override { return 1; }
  void Rhs(double, const Eigen::Ref<const Eigen::VectorXd>& y,
           Eigen::Ref<Eigen::VectorXd> ydot) override {
    ydot[0] = c_ * (k_ * omega_ - (y[0] - pf_) / delta_);
  }
  void Jacobian(double, const Eigen::Ref<const Eigen::VectorXd>&,
                Eigen::Ref<Eigen::MatrixXd> jac) override {
    jac(0, 0) = -c_ / delta_;
  }

 private:
  double c_{9.3e12}, k_{1.4e-6}, omega_{1.0471975512}, pf_{3e5}, delta_{3.2e12};
};

void BM_BareCvodeBaseline(benchmark::State& state) {
  constexpr double kDuration_s = 12.0;
  constexpr double kStep_s = 1e-3;
  for (auto _ : state) {
    BarePressure plant;
    awdsim::CvodeOptions options;
    options.absolute_tolerance = Eigen::VectorXd::Constant(1, 1e-2);
    awdsim::CvodeSolver solver(&plant, 0.0, Eigen::VectorXd::Constant(1, 3e5), options);
    const long n = std::lround(kDuration_s / kStep_s);
    for (long k = 1; k <= n; ++k) solver.AdvanceTo(static_cast<double>(k) * kStep_s);
    benchmark::DoNotOptimize(solver.state()[0]);
  }
  state.counters["rtf"] = benchmark::Counter(
      kDuration_s, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_BareCvodeBaseline)->Unit(benchmark::kMillisecond);

// One whole run as `awdsim run` does it, output files formatted in memory (no disk writes);
// with_output = false: simulation and metrics only, to split the cost.
void BM_BenchScenario(benchmark::State& state, const std::string& file, bool with_output) {
  const awdsim::Scenario scenario = awdsim::LoadScenarioFile(Src(file));
  for (auto _ : state) {
    awdsim::RunFiles files;
    const awdsim::RunReport report =
        awdsim::SimulateScenario(scenario, with_output ? &files : nullptr);
    benchmark::DoNotOptimize(files.timeseries_csv.data());
    benchmark::DoNotOptimize(report.metrics.pressure_final_Pa);
  }
  state.counters["rtf"] =
      benchmark::Counter(scenario.duration_s, benchmark::Counter::kIsIterationInvariantRate |
                                                  benchmark::Counter::kInvert);
}

const int kRegistered = [] {
  for (const char* name : {"open_loop_05rpm", "open_loop_10rpm", "open_loop_15rpm",
                           "open_loop_20rpm", "pi_05rpm", "pi_10rpm", "pi_15rpm", "pi_20rpm"}) {
    const std::string file = std::string("scenarios/bench/") + name + ".yaml";
    for (const bool with_output : {true, false}) {
      const std::string label = with_output ? "BM_BenchScenario/" : "BM_BenchScenarioNoOutput/";
      benchmark::RegisterBenchmark((label + name).c_str(), [file,
                                                            with_output](benchmark::State& st) {
        BM_BenchScenario(st, file, with_output);
      })->Unit(benchmark::kMillisecond);
    }
  }
  // the car's procedures (kind vehicle), whole runs
  for (const char* name : {"launch_gravel_2nd_30kmh", "launch_tarmac_2nd_30kmh",
                           "launch_tarmac_3rd_50kmh", "circle_tight"}) {
    const std::string file = std::string("scenarios/vehicle/") + name + ".yaml";
    benchmark::RegisterBenchmark((std::string("BM_CarScenario/") + name).c_str(),
                                 [file](benchmark::State& st) { BM_BenchScenario(st, file, true); })
        ->Unit(benchmark::kMillisecond);
  }
  return 0;
}();

}  // namespace

BENCHMARK_MAIN();
