#include "app/merge_command.h"

#include <CLI/CLI.hpp>

#include <cstdio>

#include "sweep/merge.h"

namespace awdsim {

MergeCommand::MergeCommand(CLI::App& app) {
  command_ = app.add_subcommand(
      "merge",
      "Join the output folders of the shards of one sweep (awdsim sweep --shard I/N) into OUT:\n"
      "results.csv as an unsharded run writes it. Refused if the shards come from different\n"
      "specs, overlap, miss a shard or are not finished.");
  command_->add_option("OUT", out_dir_, "output folder (must not hold a sweep)")->required();
  command_->add_option("SHARD_DIRS", shard_dirs_, "the shards' --out folders")->required();
}

bool MergeCommand::parsed() const { return command_->parsed(); }

int MergeCommand::Run() {
  const MergeSummary s = MergeShards(out_dir_, shard_dirs_);
  std::printf("merge: %zu cases from %zu shards\n  wrote %s\n", s.cases, s.shards,
              s.results_csv.c_str());
  return 0;
}

}  // namespace awdsim
