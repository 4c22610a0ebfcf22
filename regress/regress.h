#pragma once
/// @file
/// Running a regression suite and comparing it with its baseline (`awdsim regress`). Each case
/// is one scenario run (sim/run_scenario.h, no files written) whose metrics
/// (sim/metric_list.h, narrowed to the case's selection) are compared one by one with the
/// baseline under the suite's tolerances (regress/suite.h).

#include <string>
#include <vector>

#include "metrics/metric_catalog.h"
#include "regress/baseline.h"
#include "regress/suite.h"
#include "scenarios/scenario.h"

namespace awdsim {

/// One case, loaded and ready to run.
struct PreparedCase {
  const SuiteCase* spec;
  Scenario scenario;
};

/// Loads every case's scenario with its overrides and checks its metric selection against the
/// scenario's kind. Throws InputError naming the suite file, the case's line and the problem.
std::vector<PreparedCase> PrepareSuite(const Suite& suite);

struct CaseResult {
  std::string name;
  bool ok{false};      ///< the run finished
  std::string error;   ///< why it did not (a SimulationError's message)
  MetricList metrics;  ///< the selected metrics, in list order
};

/// Runs the cases on `jobs` threads (>= 1); results in suite order, independent of `jobs`.
std::vector<CaseResult> RunSuite(const std::vector<PreparedCase>& cases, int jobs);

enum class Verdict {
  kOk,       ///< within tolerance
  kFail,     ///< outside tolerance
  kMissing,  ///< in the baseline, not computed now
  kNew,      ///< computed now, not in the baseline
  kError,    ///< the case's run failed
  kStale,    ///< a baseline case that the suite no longer has
};

/// "ok", "FAIL", "missing", "new", "error", "stale".
const char* VerdictText(Verdict v);

struct ComparisonRow {
  std::string case_name;
  std::string metric;  ///< empty for a whole-case row (error, stale)
  double base;         ///< NaN if none
  double now;          ///< NaN if none
  double allowed;      ///< max(absolute, relative·|base|), NaN if not compared
  Verdict verdict;
  std::string note;  ///< error message or hint
};

struct Comparison {
  std::vector<ComparisonRow> rows;  ///< suite order, each case's metrics in list order
  int metrics_compared{0};
  int failures{0};  ///< rows whose verdict is not kOk
  int cases_failed{0};
  int cases{0};
};

/// Compares the results with the baseline, metric by metric.
Comparison Compare(const Suite& suite, const Baseline& baseline,
                   const std::vector<CaseResult>& results);

/// The table: case, metric, baseline, now, change (absolute and relative), allowed, verdict;
/// only the rows that are not ok if failures_only; then a one-line summary.
std::string FormatComparison(const Comparison& c, bool failures_only);

/// A baseline holding the results (every case must have run).
Baseline MakeBaseline(const Suite& suite, const std::vector<CaseResult>& results,
                      const std::string& awdsim_version);

}  // namespace awdsim
