// Baselines: sorted, deterministic text that reads back bit for bit, NaN included.
#include "regress/baseline.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include <unistd.h>

#include "common/input_error.h"

namespace awdsim {
namespace {

using ::testing::HasSubstr;

TEST(Baseline, RoundTripsBitForBitAndSorts) {
  Baseline b;
  b.suite = "demo";
  b.awdsim_version = "0.1.0";
  std::mt19937_64 rng(12345);  // seeded: doubles of every magnitude and sign
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-300, 300);
  for (int i = 0; i < 200; ++i)
    b.cases["zcase"][std::string("m").append(std::to_string(i))] =  // append: GCC 12 -Wrestrict
        std::ldexp(mantissa(rng), exponent(rng));
  b.cases["acase"]["nan_s"] = std::numeric_limits<double>::quiet_NaN();
  b.cases["acase"]["tiny"] = std::numeric_limits<double>::denorm_min();
  b.cases["acase"]["zero"] = -0.0;
  const std::string text = BaselineJson(b);
  const Baseline back = LoadBaselineString(text, "b.json");
  EXPECT_EQ(back.suite, "demo");
  EXPECT_EQ(back.awdsim_version, "0.1.0");
  ASSERT_EQ(back.cases.size(), 2u);
  for (const auto& [name, metrics] : b.cases) {
    ASSERT_EQ(back.cases.at(name).size(), metrics.size());
    for (const auto& [metric, value] : metrics) {
      const double v = back.cases.at(name).at(metric);
      if (std::isnan(value)) {
        EXPECT_TRUE(std::isnan(v)) << metric;
      } else {
        EXPECT_EQ(v, value) << metric;
        EXPECT_EQ(std::signbit(v), std::signbit(value)) << metric;  // -0 stays -0
      }
    }
  }
  // deterministic and sorted: writing the read-back gives the same text; "acase" comes first
  EXPECT_EQ(BaselineJson(back), text);
  EXPECT_LT(text.find("\"acase\""), text.find("\"zcase\""));
  EXPECT_NE(text.find("\"nan_s\": null"), std::string::npos);
}

std::string Error(const std::string& json) {
  try {
    LoadBaselineString(json, "b.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(Baseline, RefusesWhatIsNotABaseline) {
  EXPECT_THAT(Error("{\"suite\": \"x\"}"), HasSubstr("not a regression baseline"));
  EXPECT_THAT(Error("{\"format\": \"awdsim-regression-baseline-1\", \"suite\": \"x\", "
                    "\"cases\": {\"a\": {\"m\": \"1\"}}}"),
              HasSubstr("key 'cases.a.m': expected a number or null"));
  EXPECT_THAT(Error("{\"format\": \"awdsim-regression-baseline-1\", \"suite\": \"x\", "
                    "\"cases\": {\"a\": {\"m\": 1e999}}}"),
              HasSubstr("expected a number or null"));
  EXPECT_THAT(Error("{"), HasSubstr("JSON syntax error"));
}

TEST(Baseline, MissingFileSuggestsUpdate) {
  try {
    LoadBaselineFile("/nonexistent/baseline.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("--update"));
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/baseline.json"));
  }
}

TEST(Baseline, WriteReplacesAtomicallyAndReadsBack) {
  const auto dir = std::filesystem::temp_directory_path() /
                   std::string("awdsim_baseline_test_").append(std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "baseline.json").string();
  Baseline b;
  b.suite = "demo";
  b.cases["a"]["x_s"] = 0.1;
  WriteBaselineFile(path, b);
  b.cases["a"]["x_s"] = 0.2;
  WriteBaselineFile(path, b);
  EXPECT_EQ(LoadBaselineFile(path).cases.at("a").at("x_s"), 0.2);
  // nothing but the baseline is left in the folder (no temporaries)
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace awdsim
