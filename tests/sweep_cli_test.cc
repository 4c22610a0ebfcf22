// awdsim sweep and awdsim merge as users and batch systems run them: the table is the same
// with 1 and 2 jobs, after SIGKILLs and --resume, from shards merged (also run by GNU
// parallel), and failing cases are rows with their message while the sweep goes on. The cases
// are bench runs of ~15 ms; the 216-case car sweep is not run here (CI budget, bench/).

#include <gtest/gtest.h>

#include "tests/cli_test_util.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;
using Result = awdsim::test::CliResult;
using awdsim::test::Awdsim;
using awdsim::test::ReadFile;
using awdsim::test::Shell;
using awdsim::test::Src;
using awdsim::test::WriteFile;
fs::path TempDir(const std::string& name) { return awdsim::test::TempDir("sweep_test", name); }

std::size_t Lines(const fs::path& p) {
  const std::string text = ReadFile(p);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

const std::string kBase = std::string(AWDSIM_SOURCE_DIR) + "/scenarios/bench/pi_10rpm.yaml";

// 16 bench cases: PI gain x integral time around the thesis's 10 rpm design
std::string SpecText(const std::string& gains = "[5.0e5, 9.89e5, 1.5e6, 2.0e6]") {
  return "base: " + kBase +
         "\n"
         "axes:\n"
         "  - key: controller.gain_s_m3\n"
         "    values: " +
         gains +
         "\n"
         "  - key: controller.integral_time_s\n"
         "    range: {start: 0.08, stop: 0.32, count: 4}\n";
}

constexpr std::size_t kCases = 16;

// one uninterrupted run with 1 job: the table every other way of running must reproduce
class SweepCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(TempDir("ref"));
    WriteFile(*dir_ / "sweep.yaml", SpecText());
    const Result r = Awdsim("sweep " + (*dir_ / "sweep.yaml").string() + " --jobs 1 --out " +
                            (*dir_ / "ref").string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    reference_ = new std::string(ReadFile(*dir_ / "ref" / "results.csv"));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete reference_;
  }
  static std::string Spec() { return (*dir_ / "sweep.yaml").string(); }
  static const std::string& Reference() { return *reference_; }

  static fs::path* dir_;
  static std::string* reference_;
};
fs::path* SweepCli::dir_ = nullptr;
std::string* SweepCli::reference_ = nullptr;

TEST_F(SweepCli, TableHasOneRowPerCaseInCaseOrder) {
  std::istringstream in(Reference());
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("case,controller.gain_s_m3,controller.integral_time_s,step0_t_step_s,", 0),
            0u)
      << line;
  // the bench's run totals are metric columns (their order is the metric catalogue's), and the
  // row ends with the case's status and message
  for (const char* metric : {",pressure_final_Pa,", ",pressure_max_final_Pa,",
                             ",clutch_torque_final_Nm,", ",needle_travel_steps,"})
    EXPECT_NE(line.find(metric), std::string::npos) << metric << " in " << line;
  EXPECT_EQ(line.substr(line.size() - std::string(",status,message").size()), ",status,message")
      << line;
  for (std::size_t i = 0; i < kCases; ++i) {
    ASSERT_TRUE(std::getline(in, line));
    EXPECT_EQ(line.rfind(std::to_string(i) + ",", 0), 0u) << line;
    EXPECT_EQ(line.substr(line.size() - 4), ",ok,") << line;
  }
  EXPECT_FALSE(std::getline(in, line));
  // case 5 = gain 9.89e5 (index 1) x Ti 0.16 (index 1, lerp's 0.15999999999999998 as the 0.16
  // it is meant as); its values as the case was given them
  EXPECT_NE(Reference().find("\n5,9.89e5,0.16,"), std::string::npos);
}

TEST_F(SweepCli, TwoJobsGiveTheSameTableAsOne) {
  const fs::path dir = TempDir("jobs2");
  const Result r = Awdsim("sweep " + Spec() + " --jobs 2 --out " + (dir / "j2").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(ReadFile(dir / "j2" / "results.csv"), Reference());
  EXPECT_EQ(ReadFile(dir / "j2" / "sweep.resolved.yaml"),
            ReadFile(*dir_ / "ref" / "sweep.resolved.yaml"));
  EXPECT_NE(r.out.find("16 cases: 16 ok, 0 failed, 0 invalid"), std::string::npos) << r.out;
  fs::remove_all(dir);
}

// starts awdsim sweep, SIGKILLs it once the journal holds at least `rows` rows; returns false if
// the sweep finished first
bool KillAfterRows(const std::string& spec, const fs::path& out, std::size_t rows, int jobs) {
  std::vector<std::string> args = {
      AWDSIM_EXE,           "sweep",    spec,         "--out", out.string(), "--jobs",
      std::to_string(jobs), "--resume", "--progress", "none"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) != 0) return false;
  posix_spawn_file_actions_destroy(&actions);
  const fs::path journal = out / "results.csv";
  int status = 0;
  for (;;) {
    if (::waitpid(pid, &status, WNOHANG) == pid) return false;  // finished before the kill
    if (fs::exists(journal) && Lines(journal) >= rows + 1) break;
    std::this_thread::sleep_for(std::chrono::microseconds(300));
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
}

TEST_F(SweepCli, KilledTwiceAndResumedGivesTheSameTable) {
  const fs::path dir = TempDir("kill");
  const fs::path out = dir / "k";
  // --resume on a folder that does not exist yet starts the sweep (one command for requeues)
  ASSERT_TRUE(KillAfterRows(Spec(), out, 2, 1)) << "the sweep finished before the first kill";
  const std::size_t after_first = Lines(out / "results.csv") - 1;
  EXPECT_LT(after_first, kCases);
  ASSERT_TRUE(KillAfterRows(Spec(), out, after_first + 2, 2))
      << "the sweep finished before the second kill";
  const std::size_t after_second = Lines(out / "results.csv") - 1;
  EXPECT_LT(after_second, kCases);
  const Result r = Awdsim("sweep " + Spec() + " --jobs 2 --resume --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // no case run twice: the resume ran exactly the cases without a row
  EXPECT_NE(r.out.find("ran " + std::to_string(kCases - after_second) + " now (" +
                       std::to_string(after_second) + " already done)"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(ReadFile(out / "results.csv"), Reference());
  // resuming a finished sweep runs nothing and changes nothing
  const Result again = Awdsim("sweep " + Spec() + " --resume --out " + out.string());
  EXPECT_EQ(again.exit_code, 0);
  EXPECT_NE(again.out.find("ran 0 now (16 already done)"), std::string::npos) << again.out;
  EXPECT_EQ(ReadFile(out / "results.csv"), Reference());
  fs::remove_all(dir);
}

TEST_F(SweepCli, ATornLastLineIsCutOffAndItsCaseRunAgain) {
  const fs::path dir = TempDir("torn");
  const fs::path out = dir / "t";
  fs::create_directories(out);
  for (const char* f : {"sweep.resolved.yaml", "base.resolved.yaml"}) {
    fs::copy_file(*dir_ / "ref" / f, out / f);
  }
  // the header, rows 0..4 in another order (as a 2-job run may finish them), half of row 5
  std::istringstream in(Reference());
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line + "\n");
  WriteFile(out / "results.csv", lines[0] + lines[3] + lines[1] + lines[2] + lines[5] + lines[4] +
                                     lines[6].substr(0, lines[6].size() / 2));
  const Result r = Awdsim("sweep " + Spec() + " --resume --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("ran 11 now (5 already done)"), std::string::npos) << r.out;
  EXPECT_EQ(ReadFile(out / "results.csv"), Reference());
  fs::remove_all(dir);
}

TEST_F(SweepCli, ResumeRefusesAChangedSpecAndAStartedFolderNeedsResume) {
  const fs::path dir = TempDir("changed");
  WriteFile(dir / "changed.yaml", SpecText("[5.0e5, 9.89e5, 1.5e6, 2.5e6]"));
  const Result r = Awdsim("sweep " + (dir / "changed.yaml").string() + " --resume --out " +
                          (*dir_ / "ref").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("was started from another sweep spec"), std::string::npos) << r.err;
  const Result again = Awdsim("sweep " + Spec() + " --out " + (*dir_ / "ref").string());
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("already holds a sweep; finish it with --resume"), std::string::npos)
      << again.err;
  const Result other_shard =
      Awdsim("sweep " + Spec() + " --resume --shard 1/2 --out " + (*dir_ / "ref").string());
  EXPECT_EQ(other_shard.exit_code, 2);
  EXPECT_NE(other_shard.err.find("holds shard 1/1, not 1/2"), std::string::npos);
  EXPECT_EQ(ReadFile(*dir_ / "ref" / "results.csv"), Reference());  // untouched
  fs::remove_all(dir);
}

TEST_F(SweepCli, FailingCasesAreRowsWithTheirMessageAndTheSweepGoesOn) {
  const fs::path dir = TempDir("failing");
  // case 1: a gain out of range (the loader refuses it: invalid); case 2: CVODE allowed one
  // step per macro step gives up at once (SimulationError: failed)
  WriteFile(dir / "f.yaml", "base: " + kBase +
                                "\ncombine: zip\naxes:\n"
                                "  - {key: controller.gain_s_m3, values: [9.89e5, -1, 9.89e5]}\n"
                                "  - {key: solver.max_steps_per_macro_step, values: [5000, 5000, "
                                "1]}\n");
  const Result r =
      Awdsim("sweep " + (dir / "f.yaml").string() + " --jobs 2 --out " + (dir / "o").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;  // the sweep finished: every case has its row
  EXPECT_NE(r.out.find("3 cases: 1 ok, 1 failed, 1 invalid"), std::string::npos) << r.out;
  const std::string table = ReadFile(dir / "o" / "results.csv");
  std::istringstream in(table);
  std::string header, ok, invalid, failed;
  std::getline(in, header);
  std::getline(in, ok);
  std::getline(in, invalid);
  std::getline(in, failed);
  EXPECT_EQ(ok.substr(ok.size() - 4), ",ok,");
  EXPECT_EQ(invalid.rfind("1,-1,5000,,,", 0), 0u) << invalid;
  EXPECT_NE(invalid.find(",invalid,"), std::string::npos);
  EXPECT_NE(invalid.find("controller.gain_s_m3"), std::string::npos) << invalid;
  EXPECT_NE(failed.find(",failed,"), std::string::npos) << failed;
  EXPECT_NE(failed.find("CV_TOO_MUCH_WORK"), std::string::npos) << failed;
  // --retry-failed runs the two again (they fail again, deterministically): same table
  const Result retry = Awdsim("sweep " + (dir / "f.yaml").string() +
                              " --resume --retry-failed --out " + (dir / "o").string());
  ASSERT_EQ(retry.exit_code, 0) << retry.err;
  EXPECT_NE(retry.out.find("ran 2 now (1 already done)"), std::string::npos) << retry.out;
  EXPECT_EQ(ReadFile(dir / "o" / "results.csv"), table);
  fs::remove_all(dir);
}

TEST_F(SweepCli, ShardsMergeIntoTheUnshardedTable) {
  const fs::path dir = TempDir("shards");
  for (int i = 1; i <= 3; ++i) {
    const Result r = Awdsim("sweep " + Spec() + " --shard " + std::to_string(i) + "/3 --out " +
                            (dir / ("s" + std::to_string(i))).string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const std::string s1 = (dir / "s1").string(), s2 = (dir / "s2").string(),
                    s3 = (dir / "s3").string();
  // refused: a shard missing, a shard twice, a shard of another spec
  Result bad = Awdsim("merge " + (dir / "m").string() + " " + s1 + " " + s3);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("shard 2/3 is missing"), std::string::npos) << bad.err;
  bad = Awdsim("merge " + (dir / "m").string() + " " + s1 + " " + s2 + " " + s3 + " " + s2);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("the shards overlap"), std::string::npos) << bad.err;
  WriteFile(dir / "other.yaml", SpecText("[5.0e5, 9.89e5, 1.5e6, 2.5e6]"));
  ASSERT_EQ(Awdsim("sweep " + (dir / "other.yaml").string() + " --shard 2/3 --out " +
                   (dir / "o2").string())
                .exit_code,
            0);
  bad = Awdsim("merge " + (dir / "m").string() + " " + s1 + " " + (dir / "o2").string() + " " + s3);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("is a shard of another sweep"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir / "m" / "results.csv"));
  // the three, in any order
  const Result r = Awdsim("merge " + (dir / "m").string() + " " + s3 + " " + s1 + " " + s2);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(ReadFile(dir / "m" / "results.csv"), Reference());
  EXPECT_EQ(ReadFile(dir / "m" / "sweep.resolved.yaml"),
            ReadFile(*dir_ / "ref" / "sweep.resolved.yaml"));
  fs::remove_all(dir);
}

TEST_F(SweepCli, AnUnfinishedShardIsNotMerged) {
  const fs::path dir = TempDir("unfinished");
  ASSERT_EQ(Awdsim("sweep " + Spec() + " --shard 1/2 --out " + (dir / "s1").string()).exit_code, 0);
  ASSERT_EQ(Awdsim("sweep " + Spec() + " --shard 2/2 --out " + (dir / "s2").string()).exit_code, 0);
  // cut shard 2 back to its header and two rows, as a killed run leaves it
  std::istringstream in(ReadFile(dir / "s2" / "results.csv"));
  std::string cut, line;
  for (int i = 0; i < 3 && std::getline(in, line); ++i) cut += line + "\n";
  WriteFile(dir / "s2" / "results.csv", cut);
  const Result r = Awdsim("merge " + (dir / "m").string() + " " + (dir / "s1").string() + " " +
                          (dir / "s2").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("shard 2/2 is not finished (2 of 8 cases)"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

// the README's GNU parallel line, run locally: three shards on two job slots, then merge
TEST_F(SweepCli, GnuParallelRunsTheShardsAndMergeJoinsThem) {
  if (!fs::exists("/usr/bin/parallel")) GTEST_SKIP() << "GNU parallel is not installed";
  const fs::path dir = TempDir("parallel");
  const std::string exe = AWDSIM_EXE;
  const Result p = Shell("parallel --will-cite --halt now,fail=1 -j 2 " + exe + " sweep " + Spec() +
                         " --shard {}/3 --out " + (dir / "shard-{}").string() + " ::: 1 2 3");
  ASSERT_EQ(p.exit_code, 0) << p.err;
  const Result m = Awdsim("merge " + (dir / "all").string() + " " + (dir / "shard-1").string() +
                          " " + (dir / "shard-2").string() + " " + (dir / "shard-3").string());
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_EQ(ReadFile(dir / "all" / "results.csv"), Reference());
  fs::remove_all(dir);
}

TEST_F(SweepCli, ProgressIsQuietLinesWithoutATerminalAndOneLineWithBar) {
  const fs::path dir = TempDir("progress");
  const Result lines = Awdsim("sweep " + Spec() + " --out " + (dir / "a").string());
  ASSERT_EQ(lines.exit_code, 0);
  // stderr is a file here: whole lines, at most one per 10 % of the cases (and the last)
  EXPECT_EQ(lines.err.find('\r'), std::string::npos);
  EXPECT_NE(lines.err.find("sweep: 16/16 cases (100 %)"), std::string::npos) << lines.err;
  EXPECT_LE(std::count(lines.err.begin(), lines.err.end(), '\n'), 11);
  const Result bar = Awdsim("sweep " + Spec() + " --progress bar --out " + (dir / "b").string());
  ASSERT_EQ(bar.exit_code, 0);
  EXPECT_NE(bar.err.find("\rsweep ["), std::string::npos);
  EXPECT_EQ(std::count(bar.err.begin(), bar.err.end(), '\n'), 1);  // one line, redrawn
  EXPECT_NE(bar.err.find("cases/s"), std::string::npos);
  fs::remove_all(dir);
}

TEST_F(SweepCli, KeepRunsWritesEachCasesRunFolder) {
  const fs::path dir = TempDir("keep");
  WriteFile(dir / "k.yaml", "base: " + kBase +
                                "\naxes: [{key: controller.gain_s_m3, values: "
                                "[9.89e5, 2.0e6]}]\n");
  const Result r =
      Awdsim("sweep " + (dir / "k.yaml").string() + " --keep-runs --out " + (dir / "o").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* c : {"0", "1"}) {
    for (const char* f : {"timeseries.csv", "metrics.json", "scenario.resolved.yaml"}) {
      EXPECT_TRUE(fs::exists(dir / "o" / "cases" / c / f)) << c << "/" << f;
    }
  }
  EXPECT_NE(ReadFile(dir / "o" / "cases" / "1" / "scenario.resolved.yaml").find("gain_s_m3: 2e+06"),
            std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
