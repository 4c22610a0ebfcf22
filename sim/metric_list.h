#pragma once
/// @file
/// MetricList: a run's metrics as one flat, ordered list of (name, value), the form that
/// sweeps (results.csv columns), regression suites (baseline keys) and `compare` consume.
/// Every name ends in its unit suffix as scenario keys do ("rise_time_s", "pressure_final_Pa",
/// "rear_torque_share" for a dimensionless ratio). Bench step records are prefixed by their
/// index: "step1_rise_time_s". The order is fixed by the scenario's kind and shape, so two runs
/// of the same scenario list the same names in the same order. The names (without the step
/// prefix) are those of the catalogue, metrics/metric_catalog.h, in its order.

#include <span>
#include <string>
#include <vector>

#include "metrics/metric_catalog.h"
#include "output/json_writer.h"
#include "sim/bench_metrics.h"
#include "sim/car_metrics.h"

namespace awdsim {

/// The bench run's metrics: per step record (stepinfo, integral errors, saturation), then the
/// run totals; only the catalogue names in `selection` if it is not empty (output.metrics).
MetricList BenchMetricList(const BenchMetrics& m, std::span<const std::string> selection = {});

/// The car run's metrics (launch, coupling); only those in `selection` if it is not empty.
MetricList CarMetricList(const CarMetrics& m, std::span<const std::string> selection = {});

/// The list as the "metrics" object of metrics.json: one member per entry, in list order.
void WriteMetricListJson(JsonWriter& w, const MetricList& list);

}  // namespace awdsim
