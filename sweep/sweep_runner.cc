#include "sweep/sweep_runner.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

#include "common/input_error.h"
#include "output/output_error.h"
#include "scenarios/scenario_loader.h"
#include "sim/run_scenario.h"

namespace awdsim {
namespace {

using Clock = std::chrono::steady_clock;

// progress: the bar is redrawn at most this often; lines come every 10 % of the cases or this
// often, whichever is first
constexpr double kBarPeriod_s = 0.2;
constexpr double kLinePeriod_s = 10.0;
constexpr std::size_t kLineFractions = 10;
constexpr int kBarWidth = 24;

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

std::string ClockText(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const auto total = static_cast<long long>(std::llround(s));
  char buf[32];
  if (total >= 3600) {
    std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", total / 3600, total / 60 % 60, total % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%lld:%02lld", total / 60, total % 60);
  }
  return buf;
}

class Progress {
 public:
  Progress(std::FILE* out, ProgressMode mode, std::size_t shard_cases, std::size_t already)
      : out_(out), mode_(mode), shard_(shard_cases), already_(already), start_(Clock::now()) {
    if (out_ == nullptr) mode_ = ProgressMode::kNone;
    if (mode_ == ProgressMode::kAuto) {
      mode_ = ::isatty(::fileno(out_)) ? ProgressMode::kBar : ProgressMode::kLines;
    }
    last_ = start_;
  }

  // ran: cases finished in this process; bad: failed + invalid among them
  void Update(std::size_t ran, std::size_t bad, std::size_t to_run, bool final) {
    if (mode_ == ProgressMode::kNone) return;
    const Clock::time_point now = Clock::now();
    const double since = Seconds(now - last_);
    const std::size_t step =
        std::max<std::size_t>(1, (to_run + kLineFractions - 1) / kLineFractions);
    const bool due = mode_ == ProgressMode::kBar
                         ? since >= kBarPeriod_s
                         : (since >= kLinePeriod_s || ran / step > last_ran_ / step);
    if (!final && !due) return;
    if (final && mode_ == ProgressMode::kLines && printed_ && ran == last_ran_) return;
    printed_ = true;
    last_ = now;
    last_ran_ = ran;
    const double elapsed = Seconds(now - start_);
    const double rate = elapsed > 0 ? static_cast<double>(ran) / elapsed : 0.0;
    const double left = rate > 0 ? static_cast<double>(to_run - ran) / rate : NAN;
    const std::size_t done = already_ + ran;
    const double pct =
        shard_ > 0 ? 100.0 * static_cast<double>(done) / static_cast<double>(shard_) : 100.0;
    char stats[160];
    std::snprintf(stats, sizeof stats, "%zu/%zu cases (%.0f %%), %.2f cases/s, %s left%s", done,
                  shard_, pct, rate, final ? "0:00" : ClockText(left).c_str(),
                  bad ? (", " + std::to_string(bad) + " failed").c_str() : "");
    if (mode_ == ProgressMode::kBar) {
      const int filled = static_cast<int>(kBarWidth * pct / 100.0);
      std::string bar(static_cast<std::size_t>(filled), '#');
      bar.resize(kBarWidth, '.');
      // \r and clear to the end of the line: one line rewritten in place
      std::fprintf(out_, "\rsweep [%s] %s\x1b[K%s", bar.c_str(), stats, final ? "\n" : "");
    } else {
      std::fprintf(out_, "sweep: %s\n", stats);
    }
    std::fflush(out_);
  }

 private:
  std::FILE* out_;
  ProgressMode mode_;
  std::size_t shard_;
  std::size_t already_;
  Clock::time_point start_;
  Clock::time_point last_;
  std::size_t last_ran_{0};
  bool printed_{false};
};

struct Finished {
  std::string row;
  CaseStatus status;
};

// one case, start to row: never throws for the case's own failure
Finished RunCase(const SweepSpec& spec, const SweepOptions& options, std::size_t index) {
  const SweepCase c = CaseAt(spec, index);
  try {
    const Scenario s = LoadScenarioString(spec.base_text, spec.base_path, c.overrides);
    const RunReport r = options.keep_runs ? RunScenario(s, (std::filesystem::path(options.out_dir) /
                                                            "cases" / std::to_string(index))
                                                               .string())
                                          : SimulateScenario(s, nullptr);
    return {ResultsRow(spec, c, &r.metric_list, CaseStatus::kOk, ""), CaseStatus::kOk};
  } catch (const InputError& e) {
    return {ResultsRow(spec, c, nullptr, CaseStatus::kInvalid, e.what()), CaseStatus::kInvalid};
  } catch (const SimulationError& e) {
    return {ResultsRow(spec, c, nullptr, CaseStatus::kFailed, e.what()), CaseStatus::kFailed};
  } catch (const std::exception& e) {
    return {ResultsRow(spec, c, nullptr, CaseStatus::kFailed, e.what()), CaseStatus::kFailed};
  }
}

bool IsBad(CaseStatus s) { return s == CaseStatus::kFailed || s == CaseStatus::kInvalid; }

}  // namespace

SweepSummary RunSweep(const SweepSpec& spec, const SweepOptions& options, std::FILE* progress) {
  namespace fs = std::filesystem;
  if (options.jobs < 1) {
    throw InputError(InputLocation{"command line", 0, 0, "--jobs"},
                     "expected at least 1 job, got " + std::to_string(options.jobs));
  }
  SweepSummary summary;
  summary.total = CaseCount(spec);
  summary.shard = options.shard.Size(summary.total);
  const fs::path out = options.out_dir;
  const std::string results = (out / "results.csv").string();
  const std::string meta_path = (out / "sweep.resolved.yaml").string();
  summary.results_csv = results;
  const std::string header = ResultsHeader(spec);
  const std::string metadata = SweepMetadataYaml(spec, options.shard);
  const InputLocation out_loc{options.out_dir, 0, 0, "--out"};

  // the folder: new, or a started sweep of this very spec and shard
  std::error_code ec;
  const bool has_meta = fs::exists(meta_path, ec);
  const bool has_results = fs::exists(results, ec);
  JournalState state;
  state.status.assign(summary.shard, CaseStatus::kPending);
  bool append = false;
  if (!options.resume && (has_meta || has_results)) {
    throw InputError(out_loc,
                     "already holds a sweep; finish it with --resume, or choose "
                     "another --out");
  }
  if (has_meta) {
    const SweepMetadata m = ReadSweepMetadata(meta_path);
    if (m.spec_hash != SpecHash(spec)) {
      throw InputError(out_loc, "was started from another sweep spec (spec_hash " + m.spec_hash +
                                    ", this spec " + SpecHash(spec) +
                                    "); a changed spec needs a new --out");
    }
    if (m.shard.index != options.shard.index || m.shard.count != options.shard.count) {
      throw InputError(out_loc, "holds shard " + m.shard.Text() + ", not " + options.shard.Text());
    }
    if (has_results) {
      state = ReadJournal(results, header, options.shard, summary.total, true);
      append = true;
    }
  } else {
    if (has_results) {
      throw InputError(out_loc, "holds a results.csv but no sweep.resolved.yaml");
    }
    fs::create_directories(out, ec);
    if (ec) throw OutputError("cannot create the folder '" + out.string() + "': " + ec.message());
    WriteFileAtomic((out / "base.resolved.yaml").string(), spec.base_resolved_yaml);
    WriteFileAtomic(meta_path, metadata);
  }
  JournalWriter writer(results, header, append);

  // the cases to run now, as indices k into the shard
  auto to_run = [&](std::size_t k) {
    return state.status[k] == CaseStatus::kPending ||
           (options.retry_failed && IsBad(state.status[k]));
  };
  std::size_t todo = 0;
  for (std::size_t k = 0; k < summary.shard; ++k) todo += to_run(k) ? 1 : 0;
  summary.skipped = summary.shard - todo;

  const Clock::time_point start = Clock::now();
  Progress bar(progress, options.progress, summary.shard, summary.skipped);
  std::mutex mutex;
  std::condition_variable ready_cv;
  std::deque<std::pair<std::size_t, Finished>> ready;  // (k, row)
  std::size_t cursor = 0;
  bool stop = false;
  auto worker = [&] {
    for (;;) {
      std::size_t k = 0;
      {
        std::lock_guard<std::mutex> lock(mutex);
        while (cursor < summary.shard && !to_run(cursor)) ++cursor;
        if (stop || cursor >= summary.shard) return;
        k = cursor++;
      }
      Finished f = RunCase(spec, options, options.shard.CaseOf(k));
      {
        std::lock_guard<std::mutex> lock(mutex);
        ready.emplace_back(k, std::move(f));
      }
      ready_cv.notify_one();
    }
  };
  // the worker threads read `state` only through to_run, under the mutex, for cases the main
  // thread does not change until they are finished
  std::vector<std::thread> pool;
  const auto jobs = static_cast<std::size_t>(std::min<std::size_t>(
      static_cast<std::size_t>(options.jobs), std::max<std::size_t>(todo, 1)));
  for (std::size_t j = 0; j < jobs; ++j) pool.emplace_back(worker);

  std::size_t ran = 0;
  std::size_t bad = 0;
  std::exception_ptr error;
  std::deque<std::pair<std::size_t, Finished>> batch;
  std::vector<std::pair<std::size_t, CaseStatus>> finished;
  while (ran < todo) {
    {
      std::unique_lock<std::mutex> lock(mutex);
      ready_cv.wait_for(lock, std::chrono::milliseconds(200), [&] { return !ready.empty(); });
      batch.swap(ready);
    }
    if (!batch.empty()) {
      std::string rows;
      finished.clear();
      for (auto& [k, f] : batch) {
        rows += f.row;
        finished.emplace_back(k, f.status);
      }
      batch.clear();
      try {
        writer.Append(rows);
      } catch (...) {
        error = std::current_exception();
        break;
      }
      {
        std::lock_guard<std::mutex> lock(mutex);
        for (const auto& [k, status] : finished) {
          // a retried case is written again; it is not picked again since cursor moved past it
          state.status[k] = status;
          bad += IsBad(status) ? 1 : 0;
        }
      }
      ran += finished.size();
    }
    bar.Update(ran, bad, todo, false);
  }
  {
    std::lock_guard<std::mutex> lock(mutex);
    stop = true;
  }
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  bar.Update(ran, bad, todo, true);

  summary.ran = ran;
  summary.wall_time_s = Seconds(Clock::now() - start);
  for (CaseStatus s : state.status) {
    summary.ok += s == CaseStatus::kOk ? 1 : 0;
    summary.failed += s == CaseStatus::kFailed ? 1 : 0;
    summary.invalid += s == CaseStatus::kInvalid ? 1 : 0;
  }
  // every case has its row: the table in case order (a kill here leaves a valid journal)
  const JournalState final_state =
      ReadJournal(results, header, options.shard, summary.total, false);
  SortJournal(results, header, options.shard, summary.total, final_state);
  return summary;
}

}  // namespace awdsim
