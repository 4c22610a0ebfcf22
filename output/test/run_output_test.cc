#include "output/run_output.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace awdsim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void Write(const fs::path& p, const std::string& content) {
  std::ofstream(p, std::ios::binary) << content;
}

// every entry of dir, by name
std::vector<std::string> Entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

class RunOutputDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    base_ = fs::temp_directory_path() /
            ("awdsim_run_output_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(base_);
    fs::create_directories(base_);
  }
  void TearDown() override {
    fs::permissions(base_, fs::perms::owner_all, fs::perm_options::add);
    fs::remove_all(base_);
  }
  fs::path base_;
};

TEST_F(RunOutputDirTest, NothingOnDiskBeforeCommitThenAllFilesAndParents) {
  const fs::path dir = base_ / "runs" / "2024" / "step";
  RunOutputDir out(dir);
  out.Add("log.csv", "t_s,y\n0,1\n");
  out.Add("metrics.json", "{}\n");
  out.Add("empty.txt", "");
  EXPECT_FALSE(fs::exists(base_ / "runs"));

  out.Commit();
  EXPECT_EQ(Read(dir / "log.csv"), "t_s,y\n0,1\n");
  EXPECT_EQ(Read(dir / "metrics.json"), "{}\n");
  EXPECT_EQ(Read(dir / "empty.txt"), "");
  EXPECT_EQ(Entries(dir), (std::vector<std::string>{"empty.txt", "log.csv", "metrics.json"}));
}

// Replacing by rename, not by rewriting in place: a reader that opened the old file before
// the commit still reads the old bytes (a new inode took the name).
TEST_F(RunOutputDirTest, ReplacesOldFilesAtomicallyAndLeavesOthersAlone) {
  Write(base_ / "log.csv", "old log\n");
  Write(base_ / "notes.txt", "mine\n");
  std::ifstream reader(base_ / "log.csv", std::ios::binary);

  RunOutputDir out(base_);
  out.Add("log.csv", "new log\n");
  out.Commit();

  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(reader), {}), "old log\n");
  EXPECT_EQ(Read(base_ / "log.csv"), "new log\n");
  EXPECT_EQ(Read(base_ / "notes.txt"), "mine\n");
  EXPECT_EQ(Entries(base_), (std::vector<std::string>{"log.csv", "notes.txt"}));
}

TEST_F(RunOutputDirTest, TargetThatIsARegularFileThrowsAndIsUntouched) {
  const fs::path target = base_ / "results";
  Write(target, "not a directory\n");
  RunOutputDir out(target);
  out.Add("log.csv", "x\n");
  try {
    out.Commit();
    FAIL() << "expected OutputError";
  } catch (const OutputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(target.string()));
    EXPECT_THAT(e.what(), HasSubstr("Not a directory"));
  }
  EXPECT_EQ(Read(target), "not a directory\n");
  EXPECT_EQ(Entries(base_), (std::vector<std::string>{"results"}));
}

TEST_F(RunOutputDirTest, ParentThatIsARegularFileThrows) {
  Write(base_ / "file", "x");
  RunOutputDir out(base_ / "file" / "run");
  out.Add("log.csv", "x\n");
  try {
    out.Commit();
    FAIL() << "expected OutputError";
  } catch (const OutputError& e) {
    EXPECT_THAT(e.what(), HasSubstr((base_ / "file" / "run").string()));
    EXPECT_THAT(e.what(), HasSubstr("Not a directory"));
  }
}

// Disk full half-way: the second file's temporary is a symlink to /dev/full, where every
// write fails with ENOSPC. Both old files must survive and no temporary may remain.
TEST_F(RunOutputDirTest, DiskFullLeavesOldFilesAndNoTemporaries) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  Write(base_ / "a.csv", "old a\n");
  Write(base_ / "b.csv", "old b\n");
  fs::create_symlink("/dev/full", base_ / (".b.csv.tmp-" + std::to_string(::getpid())));

  RunOutputDir out(base_);
  out.Add("a.csv", "new a\n");
  out.Add("b.csv", "new b\n");
  try {
    out.Commit();
    FAIL() << "expected OutputError";
  } catch (const OutputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(".b.csv.tmp-"));
    EXPECT_THAT(e.what(), HasSubstr("No space left on device"));
  }
  EXPECT_EQ(Read(base_ / "a.csv"), "old a\n");
  EXPECT_EQ(Read(base_ / "b.csv"), "old b\n");
  EXPECT_EQ(Entries(base_), (std::vector<std::string>{"a.csv", "b.csv"}));

  // the failure kept the queued files: a retry once the disk has room succeeds
  out.Commit();
  EXPECT_EQ(Read(base_ / "a.csv"), "new a\n");
  EXPECT_EQ(Read(base_ / "b.csv"), "new b\n");
}

// A directory where a file should go is caught before any rename, so no file is replaced.
TEST_F(RunOutputDirTest, FinalNameThatIsADirectoryReplacesNothing) {
  Write(base_ / "a.csv", "old a\n");
  fs::create_directory(base_ / "b.csv");
  RunOutputDir out(base_);
  out.Add("a.csv", "new a\n");
  out.Add("b.csv", "new b\n");
  EXPECT_THROW(out.Commit(), OutputError);
  EXPECT_EQ(Read(base_ / "a.csv"), "old a\n");
  EXPECT_TRUE(fs::is_directory(base_ / "b.csv"));
  EXPECT_EQ(Entries(base_), (std::vector<std::string>{"a.csv", "b.csv"}));
}

TEST_F(RunOutputDirTest, UnwritableDirectoryThrowsWithStrerror) {
  if (::geteuid() == 0) GTEST_SKIP() << "root ignores directory permissions";
  fs::permissions(base_, fs::perms::owner_read | fs::perms::owner_exec);
  RunOutputDir out(base_);
  out.Add("a.csv", "x\n");
  try {
    out.Commit();
    FAIL() << "expected OutputError";
  } catch (const OutputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("Permission denied"));
  }
}

TEST(RunOutputDirDeathTest, BadFileNamesAbort) {
  RunOutputDir out("unused");
  EXPECT_DEATH(out.Add("../escape.csv", ""), "plain file name");
  EXPECT_DEATH(out.Add(".hidden", ""), "plain file name");
  EXPECT_DEATH(out.Add("", ""), "plain file name");
  out.Add("a.csv", "");
  EXPECT_DEATH(out.Add("a.csv", ""), "added once");
}

}  // namespace
}  // namespace awdsim
