#pragma once
/// @file
/// The names a run of a scenario lists in its MetricList (sim/metric_list.h), known before the
/// run: a car run's list is fixed; a bench run has one step record per breakpoint of its
/// controller's schedule (the stiffness schedule open loop, else the pressure set-point
/// schedule), then the run totals. A sweep's results.csv takes these as its metric columns.

#include <string>
#include <vector>

#include "scenarios/scenario.h"

namespace awdsim {

/// The metric names of a run of `s`, in MetricList order.
std::vector<std::string> MetricNames(const Scenario& s);

}  // namespace awdsim
