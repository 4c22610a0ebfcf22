// Suite files: the tolerance rule, and strict loading with messages naming line and key.
#include "regress/suite.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/input_error.h"

namespace awdsim {
namespace {

using ::testing::HasSubstr;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(WithinTolerance, TheRuleIsMaxOfAbsoluteAndRelative) {
  const Tolerance tol{1e-3, 0.01};
  EXPECT_TRUE(WithinTolerance(10.0, 10.1, tol));      // 0.1 <= 0.01·10
  EXPECT_FALSE(WithinTolerance(10.0, 10.1001, tol));  // just beyond
  EXPECT_TRUE(WithinTolerance(0.0, 1e-3, tol));       // near zero the absolute part holds
  EXPECT_FALSE(WithinTolerance(0.0, 1.1e-3, tol));
  EXPECT_TRUE(WithinTolerance(-10.0, -9.9, tol));       // |base| for negative baselines
  EXPECT_TRUE(WithinTolerance(5.0, 5.0, Tolerance{}));  // zero tolerance: bit-identical only
  EXPECT_FALSE(WithinTolerance(5.0, std::nextafter(5.0, 6.0), Tolerance{}));
}

TEST(WithinTolerance, NaNMatchesOnlyNaN) {
  const Tolerance wide{1e9, 1e9};
  EXPECT_TRUE(WithinTolerance(kNaN, kNaN, Tolerance{}));
  EXPECT_FALSE(WithinTolerance(kNaN, 1.0, wide));
  EXPECT_FALSE(WithinTolerance(1.0, kNaN, wide));
}

constexpr const char* kSuite = R"(name: demo
tolerance: {absolute: 1e-12, relative: 1e-9}
tolerances:
  rise_time_s: {relative: 0.01}
  step2_rise_time_s: {absolute: 0.5, relative: 0}
cases:
  - name: a
    scenario: ../scenarios/bench/pi_10rpm.yaml
    set: [controller.gain_s_m3=5e5]
    metrics: [rise_time_s, iae_Pa_s]
  - scenario: /abs/open_loop_10rpm.yaml
)";

TEST(LoadSuite, ReadsCasesAndTolerances) {
  const Suite s = LoadSuiteString(kSuite, "regression/suite.yaml");
  EXPECT_EQ(s.name, "demo");
  ASSERT_EQ(s.cases.size(), 2u);
  EXPECT_EQ(s.cases[0].name, "a");
  EXPECT_EQ(s.cases[0].scenario_file, "regression/../scenarios/bench/pi_10rpm.yaml");
  EXPECT_EQ(s.cases[0].overrides, std::vector<std::string>{"controller.gain_s_m3=5e5"});
  EXPECT_EQ(s.cases[0].metrics, (std::vector<std::string>{"rise_time_s", "iae_Pa_s"}));
  EXPECT_EQ(s.cases[0].line, 7);
  EXPECT_EQ(s.cases[1].name, "open_loop_10rpm");  // default: the file's stem
  EXPECT_EQ(s.cases[1].scenario_file, "/abs/open_loop_10rpm.yaml");
  // a listed name beats the catalogue name, which beats the default; missing fields default
  EXPECT_EQ(s.ToleranceFor("step2_rise_time_s").absolute, 0.5);
  EXPECT_EQ(s.ToleranceFor("step1_rise_time_s").relative, 0.01);
  EXPECT_EQ(s.ToleranceFor("step1_rise_time_s").absolute, 1e-12);
  EXPECT_EQ(s.ToleranceFor("needle_travel_steps").relative, 1e-9);
}

TEST(LoadSuite, TolerancesAreOptional) {
  const Suite s = LoadSuiteString("name: x\ncases:\n  - scenario: a.yaml\n", "s.yaml");
  EXPECT_EQ(s.ToleranceFor("rise_time_s").absolute, 0.0);  // default: bit for bit
  EXPECT_EQ(s.ToleranceFor("rise_time_s").relative, 0.0);
  EXPECT_TRUE(s.tolerances.empty());
}

std::string Error(const std::string& yaml) {
  try {
    LoadSuiteString(yaml, "s.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(LoadSuite, RefusesBadInputWithLineAndKey) {
  EXPECT_EQ(Error("name: x\ncases:\n  - scenario: a.yaml\n    metrics: [rise_time]\n"),
            "s.yaml:4:15: key 'cases.metrics': unknown metric 'rise_time'; did you mean "
            "'rise_time_s'?");
  EXPECT_THAT(Error("name: x\ntolerances:\n  iae_Pa: {absolute: 1}\ncases:\n  - scenario: a\n"),
              HasSubstr("s.yaml:3:3: key 'tolerances.iae_Pa': unknown metric; did you mean "
                        "'iae_Pa_s'?"));
  EXPECT_THAT(Error("name: x\ntolerance: {absolute: -1}\ncases:\n  - scenario: a\n"),
              HasSubstr("key 'tolerance.absolute': expected a number >= 0, got '-1'"));
  EXPECT_THAT(Error("name: x\ntolerance: {absolute: \"1\"}\ncases:\n  - scenario: a\n"),
              HasSubstr("expected a number >= 0"));
  EXPECT_THAT(Error("name: x\ncases:\n  - scenario: a.yaml\n  - scenario: b/a.yaml\n"),
              HasSubstr("s.yaml:4:5: key 'cases.name': duplicate case name 'a' (first at line 3)"));
  EXPECT_THAT(Error("name: x\ncases:\n  - name: a\n"),
              HasSubstr("key 'cases.scenario': every case needs a scenario"));
  EXPECT_THAT(Error("name: x\ncase:\n  - scenario: a\n"),
              HasSubstr("s.yaml:2:1: key 'case': unknown key (expected one of: name, tolerance, "
                        "tolerances, cases)"));
  EXPECT_THAT(Error("name: x\nname: y\ncases:\n  - scenario: a\n"),
              HasSubstr("s.yaml:2:1: key 'name': duplicate key"));
  EXPECT_THAT(Error("cases:\n  - scenario: a\n"), HasSubstr("key 'name': missing"));
  EXPECT_THAT(Error("name: x y\ncases:\n  - scenario: a\n"), HasSubstr("key 'name': expected"));
  EXPECT_THAT(Error("name: x\ncases: []\n"), HasSubstr("non-empty list of cases"));
  EXPECT_THAT(Error("name: [x\n"), HasSubstr("YAML syntax error"));
}

}  // namespace
}  // namespace awdsim
