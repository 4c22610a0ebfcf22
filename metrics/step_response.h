#pragma once
/// @file
/// Step-response characteristics of a sampled signal, as MATLAB's `stepinfo(y, t, yfinal,
/// yinit)` defines them, plus the final value and the integral error criteria that the
/// controller comparison reports. All functions are pure: they read the samples they are
/// given and allocate nothing.
///
/// The samples (t_i, y_i) are joined by straight lines: a crossing of a level between two
/// samples is placed where that line crosses it, and integrals are those of the polyline
/// (trapezoidal rule). Times are in seconds.
///
/// Preconditions (programming errors, checked and aborting in every build type): t and y (or
/// e) have the same length and t is non-decreasing.

#include <span>

namespace awdsim {

/// Levels of the step-response definitions, as fractions of the step size |Δ|.
struct StepResponseOptions {
  double rise_low{0.1};      ///< lower rise level, fraction of Δ, in [0, rise_high)
  double rise_high{0.9};     ///< upper rise level, fraction of Δ, in (rise_low, 1]
  double settle_band{0.02};  ///< half-width of the settling band, fraction of |Δ|, > 0
};

/// Characteristics of one step, Δ = y_final − y_init. Only the samples with t >= t_step_s
/// (the analysis window, ending at the last sample given) enter any of them. "In the step
/// direction" means increasing y for Δ > 0 and decreasing y for Δ < 0, so a downward step
/// gives the same numbers as its mirror image. For Δ = 0 (or an empty window) every ratio
/// below is NaN.
struct StepResponse {
  double t_step_s;  ///< time of the step [s], as given
  double y_init;    ///< y_init: the value before the step, as given
  double y_final;   ///< y_final: the value the response settles to, as given (e.g. FinalValue)
  double target;    ///< the set-point; may differ from y_final

  /// Time [s] from the first crossing of y_init + rise_low·Δ to the first crossing of
  /// y_init + rise_high·Δ (both interpolated); NaN if either level is never reached.
  double rise_time_s;
  /// Time [s] from t_step_s to the last time |y − y_final| crosses the band edge
  /// settle_band·|Δ|, i.e. the end of the last excursion outside the band (interpolated on
  /// the segment from the last sample outside to the next one); 0 if no sample in the window
  /// is outside the band; NaN if the last sample still is.
  double settling_time_s;
  /// 100·max(0, (peak − y_final)/Δ) [%], the peak taken in the step direction.
  double overshoot_pct;
  /// 100·max(0, (y_init − y_min)/Δ) [%], y_min the extreme against the step direction (the
  /// minimum for Δ > 0, the maximum for Δ < 0).
  double undershoot_pct;
  /// The extreme sample in the step direction (max y for Δ > 0, min y for Δ < 0); the first
  /// one if several are equal. A sample, not interpolated: its error is at most
  /// |y''|·dt²/8 near a smooth peak.
  double peak;
  double peak_time_s;         ///< time of that sample minus t_step_s [s] (stepinfo: absolute)
  double steady_state_error;  ///< target − y_final
};

/// stepinfo-style characteristics of the step at t_step_s from y_init to y_final; see
/// StepResponse for each definition. The caller passes the window of one step (the samples
/// up to the next step); samples before t_step_s are ignored.
StepResponse AnalyseStep(std::span<const double> t, std::span<const double> y, double t_step_s,
                         double y_init, double y_final, double target,
                         const StepResponseOptions& options = {});

/// Mean of y over the last window_fraction of [t_begin, t_end], i.e. over
/// [t_end − window_fraction·(t_end − t_begin), t_end]: the trapezoidal time average
/// (1/T)·∫ y dt of the polyline, the window edges interpolated. This deliberately differs from
/// stepinfo's default y_final (the last sample): pump ripple makes a single sample noisy, and
/// averaging over whole ripple periods removes it. If the samples cover only part of the
/// window, the average is over the covered part; NaN if that has zero length.
/// Requires 0 < window_fraction <= 1 and t_begin < t_end.
double FinalValue(std::span<const double> t, std::span<const double> y, double t_begin,
                  double t_end, double window_fraction);

/// Integral error criteria of an error signal e over [t_begin, t_end].
struct IntegralErrors {
  double iae;   ///< IAE = ∫ |e| dt            [unit(e)·s]
  double ise;   ///< ISE = ∫ e² dt             [unit(e)²·s]
  double itae;  ///< ITAE = ∫ (t − t_begin)·|e| dt  [unit(e)·s²]
};

/// IAE, ISE and ITAE of e over [t_begin, t_end] by the trapezoidal rule on the samples, the
/// window edges interpolated linearly and each segment split where e changes sign (so |e| is
/// integrated as the polyline it is). Only the part of the window covered by the samples
/// counts. Requires t_begin <= t_end.
IntegralErrors ComputeIntegralErrors(std::span<const double> t, std::span<const double> e,
                                     double t_begin, double t_end);

}  // namespace awdsim
