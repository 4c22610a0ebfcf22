#pragma once
/// @file
/// A regression suite: scenario files to run (each with optional --set overrides and a metric
/// selection) and the tolerances within which each metric must match its baseline. Read from
/// a strict YAML file (docs/REGRESSION.md):
///
///     name: awdsim_regression            # [A-Za-z0-9_.-]+, recorded in the baseline
///     tolerance: {absolute: 0, relative: 1e-9}   # default for every metric
///     tolerances:                        # per metric (catalogue name, or a listed name such
///       rise_time_s: {absolute: 1e-3}    #   as step2_rise_time_s); missing fields: default
///     cases:
///       - name: pi_10rpm                 # unique, [A-Za-z0-9_.-]+; default: the file's stem
///         scenario: ../scenarios/bench/pi_10rpm.yaml   # relative to the suite file
///         set: [controller.gain_s_m3=5e5]              # optional, as awdsim run --set
///         metrics: [rise_time_s, iae_Pa_s]             # optional; default: all of the kind
///
/// A metric passes when |now − base| <= max(absolute, relative·|base|); NaN matches NaN only.
/// Bad input throws InputError naming the suite file, line, column and key.

#include <map>
#include <string>
#include <vector>

namespace awdsim {

/// How far a metric may move from its baseline.
struct Tolerance {
  double absolute{0.0};  ///< in the metric's unit, >= 0
  double relative{0.0};  ///< fraction of |baseline|, >= 0
};

/// True if `now` matches `base` under `tol`: |now − base| <= max(abs, rel·|base|), and NaN
/// matches NaN (an undefined metric that stays undefined) but never a number.
bool WithinTolerance(double base, double now, const Tolerance& tol);

struct SuiteCase {
  std::string name;                    ///< unique within the suite
  std::string scenario_file;           ///< as resolved (relative to the suite's folder)
  std::vector<std::string> overrides;  ///< KEY=VALUE, applied like --set
  std::vector<std::string> metrics;    ///< catalogue names; empty: every metric of the kind
  int line{0};                         ///< where the case starts in the suite file
};

struct Suite {
  std::string name;
  std::string file;  ///< the suite file as given
  Tolerance default_tolerance;
  /// per-metric tolerances, by catalogue name ("rise_time_s") or listed name
  /// ("step2_rise_time_s"); the listed name wins over the catalogue name
  std::map<std::string, Tolerance> tolerances;
  std::vector<SuiteCase> cases;

  /// The tolerance for a listed metric name.
  Tolerance ToleranceFor(const std::string& metric_name) const;
};

/// Loads and validates a suite file; throws InputError.
Suite LoadSuiteFile(const std::string& path);

/// As LoadSuiteFile from text; `file_label` names it in messages, relative scenario paths are
/// resolved against its folder.
Suite LoadSuiteString(const std::string& yaml, const std::string& file_label);

}  // namespace awdsim
