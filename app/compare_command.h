#pragma once
/// @file
/// `awdsim compare RUN_A RUN_B [--plot OUT.png] [--signals a,b,...]`: two run folders'
/// metrics (metrics.json) side by side with the change; with --plot, chosen signals of both
/// runs drawn together (scripts/awdsim_compare.py, Debian's python3-matplotlib).

#include <string>

namespace CLI {
class App;
}

namespace awdsim {

class CompareCommand {
 public:
  /// Registers the subcommand and its options on `app`.
  explicit CompareCommand(CLI::App& app);

  /// True if the command line chose this subcommand.
  bool parsed() const;

  /// Runs it; returns the exit code. Bad input throws InputError (exit 2).
  int Run() const;

 private:
  CLI::App* sub_;
  std::string run_a_;
  std::string run_b_;
  std::string plot_out_;
  std::string signals_;
};

}  // namespace awdsim
