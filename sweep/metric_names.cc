#include "sweep/metric_names.h"

#include "sim/metric_list.h"

namespace awdsim {

std::vector<std::string> MetricNames(const Scenario& s) {
  MetricList list;
  if (s.kind == "bench") {
    // one step record per breakpoint, as ComputeBenchMetrics makes them
    const Schedule& schedule = s.controller.type == "open_loop"
                                   ? s.controller.stiffness_schedule
                                   : s.controller.pressure_setpoint_schedule;
    BenchMetrics m;
    for (std::size_t i = 0; i < schedule.points.size(); ++i) {
      BenchStepMetrics step;
      step.index = static_cast<int>(i);
      m.steps.push_back(step);
    }
    list = BenchMetricList(m);
  } else {
    list = CarMetricList(CarMetrics{});
  }
  std::vector<std::string> names;
  names.reserve(list.size());
  for (const NamedMetric& m : list) names.push_back(m.name);
  return names;
}

}  // namespace awdsim
