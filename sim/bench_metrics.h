#pragma once
/// @file
/// Metrics of a bench run: one step-response record per set-point (closed loop) or stiffness
/// (open loop) breakpoint, defined as MATLAB's stepinfo does (metrics/step_response.h), on the
/// true pressure p(t); plus run totals. Definitions are in README.md, "Metrics".

#include <string>
#include <vector>

#include "metrics/step_response.h"
#include "output/json_writer.h"
#include "sim/bench_simulation.h"

namespace awdsim {

struct BenchStepMetrics {
  int index{0};
  StepResponse response;  ///< t_step_s, y_init, y_final, target, rise/settle/overshoot/...
  bool stiffness_saturated{false};  ///< a controller or table limit clipped the command at the end
};

struct BenchMetrics {
  std::vector<BenchStepMetrics> steps;
  double pressure_final_Pa{0.0};
  double pressure_max_final_Pa{0.0};
  double clutch_torque_final_Nm{0.0};
  long needle_travel_steps{0};
};

BenchMetrics ComputeBenchMetrics(const BenchSimulation& sim);

/// The "solver" object of metrics.json: the run's CVODE and macro-step counters.
void WriteSolverJson(JsonWriter& w, const RunHealth& health);

/// metrics.json text (deterministic: no wall-clock values).
std::string BenchMetricsJson(const BenchSimulation& sim, const BenchMetrics& metrics);

}  // namespace awdsim
