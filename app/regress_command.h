#pragma once
/// @file
/// `awdsim regress SUITE.yaml --baseline BASELINE.json [--update] [--jobs N] [--case NAME]...
/// [--set KEY=VALUE]... [--failures-only]`: runs a regression suite (or some of its cases, with
/// extra overrides to try a change against the baseline), compares every metric with the baseline
/// and prints the table. Exit codes: 0 all within tolerance (or the baseline was written), 1 a
/// regression (or a case's run failed), 2 bad input (suite, scenario, baseline missing or
/// unreadable).

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace awdsim {

class RegressCommand {
 public:
  /// Registers the subcommand and its options on `app`.
  explicit RegressCommand(CLI::App& app);

  /// True if the command line chose this subcommand.
  bool parsed() const;

  /// Runs it; returns the exit code. Bad input throws InputError / OutputError (exit 2).
  int Run() const;

 private:
  CLI::App* sub_;
  std::string suite_path_;
  std::string baseline_path_;
  bool update_{false};
  bool failures_only_{false};
  int jobs_{1};
  std::vector<std::string> only_cases_;
  std::vector<std::string> overrides_;
};

}  // namespace awdsim
