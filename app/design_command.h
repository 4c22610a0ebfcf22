#pragma once
/// @file
/// `awdsim design`: the gain schedule of the scheduled PI (thesis ch. 5.2.2) and what it does
/// to the linearised plant G_p(s) = β/(s + α), α = c/δ, β = c·k·ω/δ (ch. 3.2.2), as the
/// thesis's figures 5-2 to 5-6 show it:
///
///   schedule.csv  K per ω interval, Ti per δ interval (fig. 5-3/5-4)
///   poles.csv     closed-loop poles of s² + (α + Kβ)s + Kβ/Ti at each (ω, δ) of a grid,
///                 scheduled (K, Ti of the intervals of ω and δ) and constant (fig. 5-2/5-5)
///                 with their damping, natural frequency over α, and the sensitivity peak
///                 Ms = max_w |S(jw)|, S = 1/(1 + G_c·G_p) = s(s + α)/(s² + (α + Kβ)s + Kβ/Ti)
///                 (fig. 5-6)
///
/// "Constant" is the scenario's own PI (controller.gain_s_m3 and integral_time_s, the
/// thesis's hand-trimmed controller) when both are given, else the same design rule over one
/// interval spanning the whole schedule (its largest ω and largest δ: the worst case).
/// The plant constants are the ECU designer's (controller.design_*), not the coupling's.

#include <complex>
#include <string>
#include <vector>

#include "controllers/controller_params.h"
#include "controllers/gain_schedule.h"

namespace awdsim {

/// One closed loop: the PI (K, Ti) on the plant linearised at (ω, δ).
struct ClosedLoopPoint {
  double slip_speed_rad_s;            ///< ω*
  double stiffness_Pa_s_m3;           ///< δ*
  bool scheduled;                     ///< K, Ti from the schedule (else the constant PI)
  double gain_s_m3;                   ///< K
  double integral_time_s;             ///< Ti
  double alpha_1_s;                   ///< α = c/δ*
  double beta;                        ///< β = c·k·ω*/δ*
  std::complex<double> pole1, pole2;  ///< roots of s² + (α + Kβ)s + Kβ/Ti (Eigen)
  double damping;                     ///< ζ = −Re(p)/|p| of the slower-decaying pole
  double natural_frequency_rad_s;     ///< ω_n = sqrt(Kβ/Ti) = sqrt(p1·p2)
  double sensitivity_peak;            ///< Ms = sup_w |S(jw)| (>= 1: |S| → 1 as w → ∞)
};

struct DesignReport {
  ControllerParams params;              ///< what the design used (ζ, d, boundaries, plant)
  GainSchedule schedule;                ///< DesignSchedule(params)
  double constant_gain_s_m3;            ///< K of the constant PI
  double constant_integral_time_s;      ///< Ti of the constant PI
  std::string constant_source;          ///< "scenario" or "worst case"
  std::vector<ClosedLoopPoint> points;  ///< each design ω × each δ of the grid, both PIs
};

/// Poles, damping and Ms of the PI (K, Ti) on the plant at (ω, δ).
ClosedLoopPoint AnalyseClosedLoop(const ControllerParams& params, double slip_speed_rad_s,
                                  double stiffness_Pa_s_m3, double gain_s_m3,
                                  double integral_time_s, bool scheduled);

/// sup over w > 0 of |S(jw)| for the PI (K, Ti) on β/(s + α): a log scan, refined by golden
/// section around its largest sample.
double SensitivityPeak(double alpha_1_s, double beta, double gain_s_m3, double integral_time_s);

/// The whole design from validated parameters: the δ grid is the Ti boundaries and 17
/// log-spaced points between the first and last; the ω are the K intervals' design points.
DesignReport ComputeDesign(const ControllerParams& params);

std::string ScheduleCsv(const DesignReport& report);
std::string PolesCsv(const DesignReport& report);
/// The human summary: the schedule, then at each design point (ω_i, δ_j) both closed loops.
std::string DesignSummary(const DesignReport& report);

struct DesignOptions {
  std::string scenario_path;  ///< empty: the default controller parameters
  std::vector<std::string> overrides;
  double zeta{NAN};     ///< NaN: the scenario's controller.design_zeta
  double d{NAN};        ///< NaN: the scenario's controller.design_d
  std::string out_dir;  ///< empty: print only
};

/// Runs `awdsim design`: prints the summary, writes schedule.csv and poles.csv into out_dir.
/// Throws InputError (bad scenario, ζ·d <= 1/2, ...) and OutputError.
void RunDesignCommand(const DesignOptions& options);

}  // namespace awdsim
