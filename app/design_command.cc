#include "app/design_command.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "common/input_error.h"
#include "controllers/controller.h"
#include "output/csv_writer.h"
#include "output/run_output.h"
#include "scenarios/scenario_loader.h"

namespace awdsim {
namespace {

constexpr int kGridPoints = 17;            // log-spaced δ between the first and last Ti boundary
constexpr int kScanPointsPerDecade = 200;  // Ms scan, 1e-3..1e3 times ω_n
constexpr double kScanDecades = 3.0;
constexpr double kGolden = 0.6180339887498949;  // (√5 − 1)/2
constexpr int kGoldenIterations = 80;           // bracket shrinks by 0.618^80 ≈ 2e-17

// |S(jw)| for S(s) = s(s + α)/(s² + (α + Kβ)s + Kβ/Ti)
double SensitivityMagnitude(double w, double a, double b, double k, double ti) {
  const std::complex<double> s(0.0, w);
  return std::abs(s * (s + a) / (s * s + (a + k * b) * s + k * b / ti));
}

std::string Number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

[[noreturn]] void Refuse(const std::string& key, const std::string& problem) {
  InputLocation where;
  where.key = key;
  throw InputError(where, problem);
}

}  // namespace

double SensitivityPeak(double alpha_1_s, double beta, double gain_s_m3, double integral_time_s) {
  const double wn = std::sqrt(gain_s_m3 * beta / integral_time_s);
  auto mag = [&](double log_w) {
    return SensitivityMagnitude(std::exp(log_w), alpha_1_s, beta, gain_s_m3, integral_time_s);
  };
  // scan ln w over ±kScanDecades around ω_n
  const double lo = std::log(wn) - kScanDecades * std::log(10.0);
  const int n = static_cast<int>(2.0 * kScanDecades * kScanPointsPerDecade);
  const double dx = 2.0 * kScanDecades * std::log(10.0) / n;
  int best = 0;
  double best_value = mag(lo);
  for (int i = 1; i <= n; ++i) {
    const double v = mag(lo + i * dx);
    if (v > best_value) {
      best_value = v;
      best = i;
    }
  }
  // the maximum at the scan's end: |S| still rises toward its limit 1 at w → ∞
  if (best == n) return std::max(best_value, 1.0);
  // golden section on the bracket around the largest sample
  double a = lo + std::max(best - 1, 0) * dx;
  double b = lo + (best + 1) * dx;
  double x1 = b - kGolden * (b - a);
  double x2 = a + kGolden * (b - a);
  double f1 = mag(x1);
  double f2 = mag(x2);
  for (int i = 0; i < kGoldenIterations; ++i) {
    if (f1 < f2) {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + kGolden * (b - a);
      f2 = mag(x2);
    } else {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - kGolden * (b - a);
      f1 = mag(x1);
    }
  }
  return std::max({f1, f2, best_value, 1.0});
}

ClosedLoopPoint AnalyseClosedLoop(const ControllerParams& params, double slip_speed_rad_s,
                                  double stiffness_Pa_s_m3, double gain_s_m3,
                                  double integral_time_s, bool scheduled) {
  const DesignPlant plant = LinearisedDesignPlant(params, slip_speed_rad_s, stiffness_Pa_s_m3);
  ClosedLoopPoint p{};
  p.slip_speed_rad_s = slip_speed_rad_s;
  p.stiffness_Pa_s_m3 = stiffness_Pa_s_m3;
  p.scheduled = scheduled;
  p.gain_s_m3 = gain_s_m3;
  p.integral_time_s = integral_time_s;
  p.alpha_1_s = plant.alpha_1_s;
  p.beta = plant.beta;
  // s² + a1·s + a0: the companion matrix's eigenvalues
  const double a1 = plant.alpha_1_s + gain_s_m3 * plant.beta;
  const double a0 = gain_s_m3 * plant.beta / integral_time_s;
  Eigen::Matrix2d companion;
  companion << -a1, -a0, 1.0, 0.0;
  const Eigen::EigenSolver<Eigen::Matrix2d> solver(companion, false);
  p.pole1 = solver.eigenvalues()(0);
  p.pole2 = solver.eigenvalues()(1);
  if (p.pole1.real() < p.pole2.real()) std::swap(p.pole1, p.pole2);  // pole1: the slower one
  p.natural_frequency_rad_s = std::sqrt(a0);
  // ζ = a1/(2ω_n): for complex poles −Re(p)/|p|; > 1 for two real poles
  p.damping = a1 / (2.0 * p.natural_frequency_rad_s);
  p.sensitivity_peak = SensitivityPeak(plant.alpha_1_s, plant.beta, gain_s_m3, integral_time_s);
  return p;
}

DesignReport ComputeDesign(const ControllerParams& params) {
  DesignReport r;
  r.params = params;
  r.schedule = DesignSchedule(params);
  const std::vector<double>& wb = params.schedule_slip_speeds_rad_s;
  const std::vector<double>& db = params.schedule_stiffnesses_Pa_s_m3;
  if (params.gain_s_m3 > 0.0 && params.integral_time_s > 0.0) {
    r.constant_gain_s_m3 = params.gain_s_m3;
    r.constant_integral_time_s = params.integral_time_s;
    r.constant_source = "scenario";
  } else {
    ControllerParams one = params;
    one.schedule_slip_speeds_rad_s = {wb.front(), wb.back()};
    one.schedule_stiffnesses_Pa_s_m3 = {db.front(), db.back()};
    const GainSchedule g = DesignSchedule(one);
    r.constant_gain_s_m3 = g.gain_s_m3[0];
    r.constant_integral_time_s = g.integral_time_s[0];
    r.constant_source = "worst case";
  }
  // δ grid: the boundaries and a log grid between the ends
  std::vector<double> deltas = db;
  const double ratio = std::log(db.back() / db.front());
  for (int i = 1; i + 1 < kGridPoints; ++i) {
    deltas.push_back(db.front() * std::exp(ratio * i / (kGridPoints - 1)));
  }
  std::sort(deltas.begin(), deltas.end());
  deltas.erase(std::unique(deltas.begin(), deltas.end()), deltas.end());
  for (double omega : r.schedule.design_slip_speed_rad_s) {
    const double k = r.schedule.gain_s_m3[r.schedule.SlipInterval(omega)];
    for (double delta : deltas) {
      const double ti = r.schedule.integral_time_s[r.schedule.StiffnessInterval(delta)];
      r.points.push_back(AnalyseClosedLoop(params, omega, delta, k, ti, true));
      r.points.push_back(AnalyseClosedLoop(params, omega, delta, r.constant_gain_s_m3,
                                           r.constant_integral_time_s, false));
    }
  }
  return r;
}

std::string ScheduleCsv(const DesignReport& report) {
  // one row per interval; variable 0 = ω (K), 1 = δ (Ti)
  CsvWriter csv({"variable", "interval", "lower_bound", "upper_bound", "design_point", "gain_s_m3",
                 "integral_time_s"});
  const GainSchedule& g = report.schedule;
  for (std::size_t i = 0; i < g.gain_s_m3.size(); ++i) {
    const double row[] = {0.0,
                          static_cast<double>(i + 1),
                          g.slip_speed_bounds_rad_s[i],
                          g.slip_speed_bounds_rad_s[i + 1],
                          g.design_slip_speed_rad_s[i],
                          g.gain_s_m3[i],
                          NAN};
    csv.AddRow(row);
  }
  for (std::size_t j = 0; j < g.integral_time_s.size(); ++j) {
    const double row[] = {1.0,
                          static_cast<double>(j + 1),
                          g.stiffness_bounds_Pa_s_m3[j],
                          g.stiffness_bounds_Pa_s_m3[j + 1],
                          g.design_stiffness_Pa_s_m3[j],
                          NAN,
                          g.integral_time_s[j]};
    csv.AddRow(row);
  }
  return csv.Take();
}

std::string PolesCsv(const DesignReport& report) {
  CsvWriter csv({"slip_speed_rad_s", "stiffness_Pa_s_m3", "scheduled", "gain_s_m3",
                 "integral_time_s", "alpha_1_s", "pole1_re_1_s", "pole1_im_1_s", "pole2_re_1_s",
                 "pole2_im_1_s", "damping", "natural_frequency_rad_s", "wn_over_alpha",
                 "sensitivity_peak"});
  for (const ClosedLoopPoint& p : report.points) {
    const double row[] = {p.slip_speed_rad_s,
                          p.stiffness_Pa_s_m3,
                          p.scheduled ? 1.0 : 0.0,
                          p.gain_s_m3,
                          p.integral_time_s,
                          p.alpha_1_s,
                          p.pole1.real(),
                          p.pole1.imag(),
                          p.pole2.real(),
                          p.pole2.imag(),
                          p.damping,
                          p.natural_frequency_rad_s,
                          p.natural_frequency_rad_s / p.alpha_1_s,
                          p.sensitivity_peak};
    csv.AddRow(row);
  }
  return csv.Take();
}

std::string DesignSummary(const DesignReport& report) {
  const ControllerParams& p = report.params;
  const GainSchedule& g = report.schedule;
  std::string s = "gain schedule (thesis ch. 5.2.2): zeta = " + Number(p.design_zeta) +
                  ", d = " + Number(p.design_d) + ", k = " + Number(p.design_pump_capacity_m3_rad) +
                  " m^3/rad, c = " + Number(p.design_elasticity_Pa_m3) + " Pa/m^3\n";
  s += "  K over omega [rad/s]        design omega   K [s/m^3]\n";
  for (std::size_t i = 0; i < g.gain_s_m3.size(); ++i) {
    char line[160];
    std::snprintf(line, sizeof line, "  %9.4g .. %-9.4g       %9.4g   %11.5g\n",
                  g.slip_speed_bounds_rad_s[i], g.slip_speed_bounds_rad_s[i + 1],
                  g.design_slip_speed_rad_s[i], g.gain_s_m3[i]);
    s += line;
  }
  s += "  Ti over delta [Pa*s/m^3]    design delta   Ti [s]\n";
  for (std::size_t j = 0; j < g.integral_time_s.size(); ++j) {
    char line[160];
    std::snprintf(line, sizeof line, "  %9.4g .. %-9.4g       %9.4g   %11.5g\n",
                  g.stiffness_bounds_Pa_s_m3[j], g.stiffness_bounds_Pa_s_m3[j + 1],
                  g.design_stiffness_Pa_s_m3[j], g.integral_time_s[j]);
    s += line;
  }
  s += "constant PI (" + report.constant_source + "): K = " + Number(report.constant_gain_s_m3) +
       " s/m^3, Ti = " + Number(report.constant_integral_time_s) + " s\n";
  s += "closed loop at the design points (pole of the slower mode; wn/alpha; Ms):\n";
  s += "  omega      delta        scheduled: pole              zeta   wn/a   Ms   |"
       "  constant: pole              zeta   wn/a   Ms\n";
  const std::vector<double>& dd = g.design_stiffness_Pa_s_m3;
  for (std::size_t i = 0; i + 1 < report.points.size(); i += 2) {
    const ClosedLoopPoint& a = report.points[i];
    const ClosedLoopPoint& b = report.points[i + 1];
    if (std::find(dd.begin(), dd.end(), a.stiffness_Pa_s_m3) == dd.end()) continue;
    char line[256];
    std::snprintf(line, sizeof line,
                  "  %-9.4g  %-9.4g  %9.4g%+9.4gi  %5.3f  %5.3f  %5.3f  |  %9.4g%+9.4gi  %5.3f  "
                  "%5.3f  %5.3f\n",
                  a.slip_speed_rad_s, a.stiffness_Pa_s_m3, a.pole1.real(), std::abs(a.pole1.imag()),
                  a.damping, a.natural_frequency_rad_s / a.alpha_1_s, a.sensitivity_peak,
                  b.pole1.real(), std::abs(b.pole1.imag()), b.damping,
                  b.natural_frequency_rad_s / b.alpha_1_s, b.sensitivity_peak);
    s += line;
  }
  return s;
}

void RunDesignCommand(const DesignOptions& options) {
  ControllerParams params;
  if (!options.scenario_path.empty()) {
    params = LoadScenarioFile(options.scenario_path, options.overrides).controller;
  }
  if (!std::isnan(options.zeta)) {
    if (!(options.zeta > 0.0) || !std::isfinite(options.zeta))
      Refuse("--zeta", "must be a finite number > 0");
    params.design_zeta = options.zeta;
  }
  if (!std::isnan(options.d)) {
    if (!(options.d > 0.0) || !std::isfinite(options.d))
      Refuse("--d", "must be a finite number > 0");
    params.design_d = options.d;
  }
  // the schedule's checks are those of pi_scheduled; the set-point plays no part here
  ControllerParams check = params;
  check.type = "pi_scheduled";
  check.setpoint_source = "schedule";
  if (check.pressure_setpoint_schedule.empty()) check.pressure_setpoint_schedule.points = {{0, 0}};
  CheckControllerParams(check);
  const DesignReport report = ComputeDesign(params);
  std::fputs(DesignSummary(report).c_str(), stdout);
  if (options.out_dir.empty()) return;
  RunOutputDir dir(options.out_dir);
  dir.Add("schedule.csv", ScheduleCsv(report));
  dir.Add("poles.csv", PolesCsv(report));
  dir.Commit();
  std::printf("wrote %s/schedule.csv and poles.csv\n", options.out_dir.c_str());
}

}  // namespace awdsim
