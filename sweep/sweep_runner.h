#pragma once
/// @file
/// RunSweep: runs the cases of a sweep (or of one shard) on a fixed pool of worker threads and
/// streams their rows into OUT/results.csv (sweep/results_table.h), crash-safe and resumable.
///
/// Each case is independent: a worker loads the base scenario text read once at spec load
/// with the case's overrides (LoadScenarioString: the registry is immutable, the loader
/// reentrant), simulates it (SimulateScenario) and hands its row to the main thread, which
/// alone writes the journal (one write + fsync per batch of finished rows) and the progress.
/// A case that throws InputError is `invalid`, one that throws SimulationError (or any other
/// error) `failed`; its message goes into its row and the sweep goes on.
///
/// The output folder holds results.csv, sweep.resolved.yaml (the resolved spec, its hash and
/// the shard), base.resolved.yaml (the base scenario with `set:`) and, with keep_runs,
/// cases/<i>/ with each case's run files. Without resume the folder must not hold a
/// results.csv yet. With resume it must be a folder of the same spec (hash) and shard: cases
/// that have a row are skipped (failed and invalid ones too, unless retry_failed), a torn last
/// line is cut off. When every case of the shard has a row, results.csv is sorted by case.

#include <cstddef>
#include <cstdio>
#include <string>

#include "sweep/results_table.h"
#include "sweep/sweep_spec.h"

namespace awdsim {

enum class ProgressMode {
  kAuto,   ///< a bar if the progress stream is a terminal, else lines
  kBar,    ///< one line rewritten in place: done/total, rate, time left
  kLines,  ///< a line every 10 % of the cases or 10 s, whichever comes first
  kNone,
};

struct SweepOptions {
  std::string out_dir;
  int jobs{1};        ///< worker threads, >= 1
  Shard shard{1, 1};  ///< the cases to run
  bool resume{false};
  bool retry_failed{false};  ///< with resume: run failed and invalid cases again
  bool keep_runs{false};     ///< write cases/<i>/ run folders
  ProgressMode progress{ProgressMode::kAuto};
};

struct SweepSummary {
  std::size_t total{0};                      ///< cases of the sweep
  std::size_t shard{0};                      ///< cases of this shard
  std::size_t skipped{0};                    ///< already in the journal (resume)
  std::size_t ran{0};                        ///< run now
  std::size_t ok{0}, failed{0}, invalid{0};  ///< of the whole shard, after the run
  double wall_time_s{0.0};
  std::string results_csv;  ///< path
};

/// Runs the sweep as described above. Throws InputError (options, a folder of another spec) and
/// OutputError (the journal cannot be written); case failures are rows, not exceptions.
SweepSummary RunSweep(const SweepSpec& spec, const SweepOptions& options, std::FILE* progress);

}  // namespace awdsim
