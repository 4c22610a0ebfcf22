#include "app/regress_command.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "common/input_error.h"
#include "regress/baseline.h"
#include "regress/regress.h"
#include "regress/suite.h"

namespace awdsim {

RegressCommand::RegressCommand(CLI::App& app) {
  sub_ = app.add_subcommand(
      "regress",
      "Run a regression suite (scenario files with --set overrides and metric selections,\n"
      "per-metric tolerances; docs/REGRESSION.md) and compare every metric with the baseline:\n"
      "it passes when |now - base| <= max(absolute, relative*|base|), NaN matches only NaN.\n"
      "Prints a table (case, metric, baseline, now, change, allowed, verdict). Exit 1 on any\n"
      "regression, 2 on bad input (a missing baseline included: write it with --update).");
  sub_->add_option("SUITE", suite_path_, "suite file (.yaml)")->required();
  sub_->add_option("--baseline", baseline_path_, "baseline file (.json)")->required();
  sub_->add_flag("--update", update_,
                 "write the baseline from this run instead of comparing (atomically; review the\n"
                 "diff before committing it)");
  sub_->add_option("--jobs", jobs_, "cases run in parallel threads")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  sub_->add_flag("--failures-only", failures_only_, "print only the rows that are not ok");
  sub_->add_option("--case", only_cases_,
                   "run only this case of the suite (repeatable); the baseline's other cases\n"
                   "are not compared");
  sub_->add_option("--set", overrides_,
                   "override a scenario key in every case run, KEY=VALUE, after the suite's own\n"
                   "overrides (try a change against the baseline); repeatable")
      ->allow_extra_args(false);
}

bool RegressCommand::parsed() const { return sub_->parsed(); }

int RegressCommand::Run() const {
  Suite suite = LoadSuiteFile(suite_path_);
  if (update_ && (!only_cases_.empty() || !overrides_.empty())) {
    InputLocation where;
    where.file = "command line";
    throw InputError(where,
                     "--update writes the whole suite's baseline as the suite defines it; it "
                     "cannot be combined with --case or --set");
  }
  if (!only_cases_.empty()) {
    std::vector<SuiteCase> chosen;
    for (const std::string& name : only_cases_) {
      const auto it = std::find_if(suite.cases.begin(), suite.cases.end(),
                                   [&](const SuiteCase& c) { return c.name == name; });
      if (it == suite.cases.end()) {
        std::string names;
        for (const SuiteCase& c : suite.cases) names += (names.empty() ? "" : ", ") + c.name;
        InputLocation where;
        where.file = suite_path_;
        where.key = "cases.name";
        throw InputError(where, "no case '" + name + "' in the suite (cases: " + names + ")");
      }
      chosen.push_back(*it);
    }
    suite.cases = std::move(chosen);
  }
  for (SuiteCase& c : suite.cases)
    c.overrides.insert(c.overrides.end(), overrides_.begin(), overrides_.end());
  const std::vector<PreparedCase> cases = PrepareSuite(suite);
  Baseline baseline;
  bool have_baseline = std::filesystem::exists(baseline_path_);
  if (update_ && have_baseline) {
    // the old baseline is only shown against; one that cannot be read is simply replaced
    try {
      baseline = LoadBaselineFile(baseline_path_);
    } catch (const InputError& e) {
      std::printf("regress: note: replacing an unreadable baseline (%s)\n", e.what());
      have_baseline = false;
    }
  } else if (!update_) {
    baseline = LoadBaselineFile(baseline_path_);  // a missing one: InputError suggesting --update
  }
  if (have_baseline) {
    if (baseline.suite != suite.name) {
      InputLocation where;
      where.file = baseline_path_;
      where.key = "suite";
      throw InputError(where, "the baseline is for suite '" + baseline.suite + "', not '" +
                                  suite.name + "' (" + suite_path_ + ")");
    }
    // compare only the chosen cases: the others are not stale, just not run
    if (!only_cases_.empty()) {
      std::erase_if(baseline.cases, [&](const auto& kv) {
        return std::find(only_cases_.begin(), only_cases_.end(), kv.first) == only_cases_.end();
      });
    }
    if (baseline.awdsim_version != AWDSIM_VERSION)
      std::printf("regress: note: the baseline was written by awdsim %s, this is awdsim %s\n",
                  baseline.awdsim_version.c_str(), AWDSIM_VERSION);
  }
  const std::vector<CaseResult> results = RunSuite(cases, jobs_);

  if (update_) {
    bool all_ran = true;
    for (const CaseResult& r : results) {
      if (r.ok) continue;
      all_ran = false;
      std::fprintf(stderr, "awdsim regress: case '%s' failed: %s\n", r.name.c_str(),
                   r.error.c_str());
    }
    if (!all_ran) {
      std::fprintf(stderr, "awdsim regress: the baseline was not written\n");
      return 1;
    }
    if (have_baseline)
      std::fputs(FormatComparison(Compare(suite, baseline, results), true).c_str(), stdout);
    const Baseline updated = MakeBaseline(suite, results, AWDSIM_VERSION);
    WriteBaselineFile(baseline_path_, updated);
    std::size_t metrics = 0;
    for (const auto& [name, m] : updated.cases) metrics += m.size();
    std::printf("regress: wrote %s: %zu cases, %zu metrics (suite %s)\n", baseline_path_.c_str(),
                updated.cases.size(), metrics, suite.name.c_str());
    return 0;
  }

  const Comparison comparison = Compare(suite, baseline, results);
  std::fputs(FormatComparison(comparison, failures_only_).c_str(), stdout);
  return comparison.failures == 0 ? 0 : 1;
}

}  // namespace awdsim
