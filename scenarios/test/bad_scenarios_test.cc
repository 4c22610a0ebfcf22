// The bad-input catalogue tests/bad_scenarios/: every file there must be refused with an
// InputError whose message contains the file's `# expect: <text>` and names the line of its
// `# line: N` header (N = 0: the message names no line).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/input_error.h"
#include "scenarios/scenario_loader.h"

namespace awdsim {
namespace {

using ::testing::HasSubstr;

// fewer than this many files means the catalogue went missing
constexpr std::size_t kMinCatalogueSize = 18;

std::filesystem::path CatalogueDir() {
  return std::filesystem::path(AWDSIM_SOURCE_DIR) / "tests" / "bad_scenarios";
}

std::vector<std::string> CatalogueFiles() {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(CatalogueDir(), ec)) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path().filename().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

struct Expectation {
  std::string text;
  int line{-1};
};

// the `# expect:` and `# line:` headers of a catalogue file
Expectation ReadExpectation(const std::filesystem::path& path) {
  std::ifstream in(path);
  Expectation e;
  std::string line;
  while (std::getline(in, line) && line.rfind('#', 0) == 0) {
    const std::string expect = "# expect: ";
    const std::string line_tag = "# line: ";
    if (line.rfind(expect, 0) == 0) e.text = line.substr(expect.size());
    if (line.rfind(line_tag, 0) == 0) e.line = std::stoi(line.substr(line_tag.size()));
  }
  return e;
}

class BadScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(BadScenario, IsRefusedWithLineAndMessage) {
  const std::filesystem::path path = CatalogueDir() / GetParam();
  const Expectation expected = ReadExpectation(path);
  ASSERT_FALSE(expected.text.empty()) << path << " has no '# expect: ' header";
  ASSERT_GE(expected.line, 0) << path << " has no '# line: ' header";
  try {
    LoadScenarioFile(path.string());
    FAIL() << path << " was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, path.string()) << e.what();
    EXPECT_EQ(e.where().line, expected.line) << e.what();
    EXPECT_THAT(e.what(), HasSubstr(expected.text));
    const std::string prefix =
        path.string() + (expected.line > 0 ? ":" + std::to_string(expected.line) + ":" : ": ");
    EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
  }
}

std::string TestName(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param.substr(0, info.param.rfind('.'));
  for (char& ch : name) {
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadScenario, ::testing::ValuesIn(CatalogueFiles()), TestName);

TEST(BadScenarioCatalogue, IsLargeEnough) { EXPECT_GE(CatalogueFiles().size(), kMinCatalogueSize); }

TEST(BadScenarioCatalogue, MissingFileIsAnInputError) {
  const std::string path = (CatalogueDir() / "no_such_file.yaml").string();
  try {
    LoadScenarioFile(path);
    FAIL() << "missing file accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, path);
    EXPECT_EQ(e.where().line, 0);
    EXPECT_EQ(std::string(e.what()), path + ": cannot open the scenario file: no such file");
  }
}

TEST(BadScenarioCatalogue, DirectoryIsAnInputError) {
  try {
    LoadScenarioFile(CatalogueDir().string());
    FAIL() << "directory accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot open the scenario file: it is a directory"));
  }
}

TEST(BadScenarioCatalogue, TrulyEmptyFileIsAnInputError) {
  // the catalogue's "empty" files carry their header comment; this one has no byte at all
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "awdsim_empty_scenario_test.yaml";
  { std::ofstream(path).flush(); }
  try {
    LoadScenarioFile(path.string());
    FAIL() << "empty file accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 1);
    EXPECT_THAT(e.what(), HasSubstr("the scenario file is empty"));
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace awdsim
