#pragma once
/// @file
/// MetricList: a run's metrics as one flat, ordered list of (name, value), the form that
/// sweeps (results.csv columns), regression suites (baseline keys) and `compare` consume.
/// Every name ends in its unit suffix as scenario keys do ("rise_time_s", "pressure_final_Pa",
/// "rear_torque_share" for a dimensionless ratio). Bench step records are prefixed by their
/// index: "step1_rise_time_s". The order is fixed by the scenario's kind and shape, so two runs
/// of the same scenario list the same names in the same order.

#include <string>
#include <vector>

#include "sim/bench_metrics.h"
#include "sim/car_metrics.h"

namespace awdsim {

struct NamedMetric {
  std::string name;  ///< with unit suffix
  double value;      ///< NaN where the metric is undefined (e.g. a level never reached)
};

using MetricList = std::vector<NamedMetric>;

/// The bench run's metrics: per step record (stepinfo + saturation), then the run totals.
MetricList BenchMetricList(const BenchMetrics& m);

/// The car run's metrics (launch, coupling).
MetricList CarMetricList(const CarMetrics& m);

}  // namespace awdsim
