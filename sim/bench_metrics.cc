#include "sim/bench_metrics.h"

#include <cmath>

#include "output/json_writer.h"

namespace awdsim {

BenchMetrics ComputeBenchMetrics(const BenchSimulation& sim) {
  const Scenario& s = sim.scenario();
  const SignalTable& table = sim.signals();
  const std::vector<double> t = table.Column(table.Index("time_s"));
  const std::vector<double> p = table.Column(table.Index("pressure_Pa"));
  const std::size_t setpoint_col = table.Index("pressure_setpoint_Pa");
  const std::size_t saturated_col = table.Index("valve_saturated");
  const Schedule& schedule = s.controller.type == "open_loop"
                                 ? s.controller.stiffness_schedule
                                 : s.controller.pressure_setpoint_schedule;
  StepResponseOptions options;
  options.settle_band = s.output.settle_band;

  BenchMetrics m;
  const std::size_t last = table.rows() - 1;
  auto row_at = [&](double time_s) {
    return std::min(last, static_cast<std::size_t>(std::lround(time_s / s.step_s)));
  };
  for (std::size_t i = 0; i < schedule.points.size(); ++i) {
    const double t_begin = schedule.points[i][0];
    const double t_end = i + 1 < schedule.points.size() ? schedule.points[i + 1][0] : s.duration_s;
    const std::size_t r_begin = row_at(t_begin);
    const std::size_t r_end = row_at(t_end);
    // the samples of this step's window only, so later steps do not leak into it
    const std::span<const double> tw(t.data() + r_begin, r_end - r_begin + 1);
    const std::span<const double> pw(p.data() + r_begin, r_end - r_begin + 1);
    BenchStepMetrics step;
    step.index = static_cast<int>(i);
    const double y_init = p[r_begin];
    const double y_final = FinalValue(tw, pw, t_begin, t_end, s.output.final_window_fraction);
    const double target = table.At(r_begin, setpoint_col);
    step.response = AnalyseStep(tw, pw, t_begin, y_init, y_final, target, options);
    // the command in force over the end of the window is the one logged one row before it
    const std::size_t r_probe = r_end > r_begin ? r_end - 1 : r_end;
    step.stiffness_saturated = table.At(r_probe, saturated_col) != 0.0;
    m.steps.push_back(step);
  }
  m.pressure_final_Pa = p.back();
  m.pressure_max_final_Pa = table.At(last, table.Index("pressure_max_Pa"));
  m.clutch_torque_final_Nm = table.At(last, table.Index("clutch_torque_Nm"));
  m.needle_travel_steps = static_cast<double>(sim.health().needle_travel_steps);
  return m;
}

std::string BenchMetricsJson(const BenchSimulation& sim, const BenchMetrics& m) {
  const Scenario& s = sim.scenario();
  const RunHealth& h = sim.health();
  JsonWriter w;
  w.BeginObject();
  w.Key("scenario");
  w.String(s.name);
  w.Key("kind");
  w.String(s.kind);
  w.Key("controller");
  w.String(s.controller.type);
  w.Key("definitions");
  w.String(
      "README.md#metrics: stepinfo-style step metrics on pressure_Pa, interpolated at crossings");
  w.Key("steps");
  w.BeginArray();
  for (const BenchStepMetrics& st : m.steps) {
    const StepResponse& r = st.response;
    w.BeginObject();
    w.Key("index");
    w.Number(st.index);
    w.Key("time_s");
    w.Number(r.t_step_s);
    w.Key("pressure_initial_Pa");
    w.Number(r.y_init);
    w.Key("pressure_target_Pa");
    w.Number(r.target);
    w.Key("pressure_final_Pa");
    w.Number(r.y_final);
    w.Key("rise_time_s");
    w.Number(r.rise_time_s);
    w.Key("settling_time_s");
    w.Number(r.settling_time_s);
    w.Key("overshoot_pct");
    w.Number(r.overshoot_pct);
    w.Key("undershoot_pct");
    w.Number(r.undershoot_pct);
    w.Key("peak_Pa");
    w.Number(r.peak);
    w.Key("peak_time_s");
    w.Number(r.peak_time_s);
    w.Key("steady_state_error_Pa");
    w.Number(r.steady_state_error);
    w.Key("stiffness_saturated");
    w.Bool(st.stiffness_saturated);
    w.EndObject();
  }
  w.EndArray();
  w.Key("summary");
  w.BeginObject();
  w.Key("pressure_final_Pa");
  w.Number(m.pressure_final_Pa);
  w.Key("pressure_max_final_Pa");
  w.Number(m.pressure_max_final_Pa);
  w.Key("clutch_torque_final_Nm");
  w.Number(m.clutch_torque_final_Nm);
  w.Key("needle_travel_steps");
  w.Number(m.needle_travel_steps);
  w.Key("valve_saturated_samples");
  w.Number(static_cast<double>(h.valve_saturated_samples));
  w.EndObject();
  w.Key("solver");
  w.BeginObject();
  w.Key("macro_steps");
  w.Number(static_cast<double>(h.macro_steps));
  w.Key("cvode_steps");
  w.Number(static_cast<double>(h.cvode.steps));
  w.Key("rhs_evaluations");
  w.Number(static_cast<double>(h.cvode.rhs_evaluations));
  w.Key("jacobian_evaluations");
  w.Number(static_cast<double>(h.cvode.jacobian_evaluations));
  w.Key("error_test_failures");
  w.Number(static_cast<double>(h.cvode.error_test_failures));
  w.Key("convergence_failures");
  w.Number(static_cast<double>(h.cvode.nonlinear_convergence_failures));
  w.Key("reinits");
  w.Number(static_cast<double>(h.cvode.reinits));
  w.EndObject();
  w.EndObject();
  return w.str();
}

}  // namespace awdsim
