#pragma once
/// @file
/// `awdsim sweep SWEEP.yaml [--jobs N] [--out DIR] [--shard I/N] [--resume] ...`: the command
/// line of sweep/sweep_runner.h. Registered on the CLI11 app by main.cc, which calls Run() when
/// the subcommand was given and maps the exceptions Run() throws to exit codes.

#include <string>

namespace CLI {
class App;
}

namespace awdsim {

class SweepCommand {
 public:
  /// Adds the `sweep` subcommand and its options to `app`.
  explicit SweepCommand(CLI::App& app);
  bool parsed() const;
  /// Runs the sweep; 0 once every case of the shard has its row (failed cases included).
  int Run();

 private:
  CLI::App* command_;
  std::string spec_path_;
  std::string out_dir_;
  std::string shard_{"1/1"};
  std::string progress_{"auto"};
  int jobs_{1};
  bool resume_{false};
  bool retry_failed_{false};
  bool keep_runs_{false};
};

}  // namespace awdsim
