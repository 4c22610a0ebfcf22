#include "sim/car_metrics.h"

#include "sim/bench_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "metrics/step_response.h"
#include "output/json_writer.h"

namespace awdsim {
namespace {

// y at time tq by linear interpolation; NaN outside the samples
double At(const std::vector<double>& t, const std::vector<double>& y, double tq) {
  if (t.empty() || tq < t.front() || tq > t.back()) return NAN;
  const auto it = std::lower_bound(t.begin(), t.end(), tq);
  const std::size_t i = static_cast<std::size_t>(it - t.begin());
  if (i == 0) return y[0];
  const double w = (tq - t[i - 1]) / (t[i] - t[i - 1]);
  return y[i - 1] + w * (y[i] - y[i - 1]);
}

const char* DrivelineCouplingName(CouplingType type) {
  switch (type) {
    case CouplingType::kHaldex:
      return "haldex";
    case CouplingType::kLocked:
      return "locked";
    case CouplingType::kOpen:
      return "open";
    case CouplingType::kViscous:
      return "viscous";
  }
  return "?";
}

// ∫ y dt over [t_begin, t_end] by the trapezoid rule on the samples inside (signed)
double Integral(const std::vector<double>& t, const std::vector<double>& y, double t_begin,
                double t_end) {
  double sum = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (t[i - 1] < t_begin || t[i] > t_end) continue;
    sum += 0.5 * (y[i] + y[i - 1]) * (t[i] - t[i - 1]);
  }
  return sum;
}

}  // namespace

CarMetrics ComputeCarMetrics(const CarSimulation& sim) {
  const Scenario& s = sim.scenario();
  const SignalTable& tab = sim.signals();
  const std::vector<double> t = tab.Column(tab.Index("time_s"));
  const std::vector<double> v = tab.Column(tab.Index("vehicle_speed_m_s"));
  const std::vector<double> tf = tab.Column(tab.Index("front_axle_torque_Nm"));
  const std::vector<double> tr = tab.Column(tab.Index("rear_axle_torque_Nm"));
  const std::vector<double> p = tab.Column(tab.Index("pressure_Pa"));
  const std::size_t kfl = tab.Index("slip_ratio_fl"), kfr = tab.Index("slip_ratio_fr");

  CarMetrics m;
  const Schedule& throttle = s.driver.throttle_schedule;
  m.launch_time_s = throttle.empty() ? 0.0 : throttle.points.front()[0];
  const double t0 = m.launch_time_s;
  const double t_end = t.back();

  std::vector<double> total(tf.size());
  for (std::size_t i = 0; i < tf.size(); ++i) total[i] = tf[i] + tr[i];
  const double rear_impulse = Integral(t, tr, t0, t_end);
  const double total_impulse = Integral(t, total, t0, t_end);
  if (total_impulse != 0.0) m.rear_torque_share = rear_impulse / total_impulse;
  m.rear_torque_final_Nm = FinalValue(t, tr, t0, t_end, s.output.final_window_fraction);
  const double level = 0.9 * m.rear_torque_final_Nm;
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (t[i] < t0) continue;
    if (tr[i] >= level && m.rear_torque_final_Nm > 0.0) {
      const double w = tr[i] == tr[i - 1] ? 1.0 : (level - tr[i - 1]) / (tr[i] - tr[i - 1]);
      m.rear_torque_build_up_time_s = std::max(0.0, t[i - 1] + w * (t[i] - t[i - 1]) - t0);
      break;
    }
  }
  double peak = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t0) continue;
    peak = std::max({peak, std::abs(tab.At(i, kfl)), std::abs(tab.At(i, kfr))});
  }
  m.peak_front_slip_ratio = peak;
  m.speed_gain_1s_m_s = At(t, v, t0 + 1.0) - At(t, v, t0);
  m.speed_gain_3s_m_s = At(t, v, t0 + 3.0) - At(t, v, t0);
  m.pressure_final_Pa = p.back();
  m.pressure_peak_Pa = *std::max_element(p.begin(), p.end());
  const std::size_t last = tab.rows() - 1;
  const double front = 0.5 * (tab.At(last, tab.Index("wheel_speed_fl_rad_s")) +
                              tab.At(last, tab.Index("wheel_speed_fr_rad_s")));
  const double rear = 0.5 * (tab.At(last, tab.Index("wheel_speed_rl_rad_s")) +
                             tab.At(last, tab.Index("wheel_speed_rr_rad_s")));
  m.front_rear_speed_ratio_final = front / rear;
  m.needle_travel_steps = sim.health().needle_travel_steps;
  return m;
}

std::string CarMetricsJson(const CarSimulation& sim, const CarMetrics& m) {
  const Scenario& s = sim.scenario();
  const RunHealth& h = sim.health();
  JsonWriter w;
  w.BeginObject();
  w.KeyString("scenario", s.name);
  w.KeyString("kind", s.kind);
  w.KeyString("controller", s.controller.type);
  w.KeyString("definitions", "README.md#metrics");
  w.Key("launch");
  w.BeginObject();
  w.KeyNumber("launch_time_s", m.launch_time_s);
  w.KeyNumber("cruise_throttle", sim.cruise_throttle());
  w.KeyNumber("rear_torque_share", m.rear_torque_share);
  w.KeyNumber("rear_torque_final_Nm", m.rear_torque_final_Nm);
  w.KeyNumber("rear_torque_build_up_time_s", m.rear_torque_build_up_time_s);
  w.KeyNumber("peak_front_slip_ratio", m.peak_front_slip_ratio);
  w.KeyNumber("speed_gain_1s_m_s", m.speed_gain_1s_m_s);
  w.KeyNumber("speed_gain_3s_m_s", m.speed_gain_3s_m_s);
  w.KeyNumber("front_rear_speed_ratio_final", m.front_rear_speed_ratio_final);
  w.EndObject();
  w.Key("coupling");
  w.BeginObject();
  w.KeyNumber("pressure_final_Pa", m.pressure_final_Pa);
  w.KeyNumber("pressure_peak_Pa", m.pressure_peak_Pa);
  w.KeyInteger("needle_travel_steps", m.needle_travel_steps);
  w.KeyInteger("valve_saturated_samples", h.valve_saturated_samples);
  w.KeyInteger("controller_faults", h.controller_faults);
  w.EndObject();
  WriteSolverJson(w, h);
  w.EndObject();
  return w.str();
}

std::string CarSummary(const CarSimulation& sim, const CarMetrics& m, double wall_s) {
  const Scenario& s = sim.scenario();
  const RunHealth& h = sim.health();
  char buf[1024];
  std::snprintf(
      buf, sizeof buf,
      "%s: vehicle, coupling %s, controller %s, %.3g s simulated in %.3g ms wall (real-time "
      "factor %.2g)\n"
      "  launch at %.2f s from %.1f km/h: speed %+.2f m/s after 1 s, %+.2f m/s after 3 s\n"
      "  rear torque share %.3f, rear torque %.0f Nm reached 90 %% after %.3f s, peak front "
      "slip %.3f\n"
      "  coupling pressure final %.2f bar (peak %.2f bar), front/rear wheel speed ratio %.4f\n"
      "  solver: %ld macro steps, %ld CVODE steps, %ld restarts, %ld error-test and %ld "
      "convergence failures\n",
      s.name.c_str(), DrivelineCouplingName(s.driveline.coupling_type), s.controller.type.c_str(),
      s.duration_s, wall_s * 1e3, wall_s / s.duration_s, m.launch_time_s,
      s.driver.initial_speed_m_s * 3.6, m.speed_gain_1s_m_s, m.speed_gain_3s_m_s,
      m.rear_torque_share, m.rear_torque_final_Nm, m.rear_torque_build_up_time_s,
      m.peak_front_slip_ratio, m.pressure_final_Pa / 1e5, m.pressure_peak_Pa / 1e5,
      m.front_rear_speed_ratio_final, h.macro_steps, h.cvode.steps, h.cvode.reinits,
      h.cvode.error_test_failures, h.cvode.nonlinear_convergence_failures);
  return buf;
}

}  // namespace awdsim
