// Comparing runs with a baseline: every verdict, the table's content, and a suite run that
// does not depend on the number of threads.
#include "regress/regress.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/input_error.h"

namespace awdsim {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Suite TwoCaseSuite() {
  Suite s;
  s.name = "demo";
  s.default_tolerance = {0.0, 1e-6};
  s.tolerances["rise_time_s"] = {0.01, 0.0};
  s.cases.resize(2);
  s.cases[0].name = "a";
  s.cases[1].name = "b";
  return s;
}

TEST(Compare, EveryVerdict) {
  const Suite suite = TwoCaseSuite();
  Baseline base;
  base.suite = "demo";
  base.cases["a"] = {{"step0_rise_time_s", 0.20},
                     {"pressure_final_Pa", 5e6},
                     {"settling_time_s", kNaN},
                     {"gone_s", 1.0}};
  base.cases["old"] = {{"x_s", 1.0}};
  std::vector<CaseResult> results(2);
  results[0] = {"a",
                true,
                "",
                {{"step0_rise_time_s", 0.205},  // within the absolute 0.01
                 {"pressure_final_Pa", 5.1e6},  // 2 % off, 1e-6 allowed
                 {"settling_time_s", kNaN},     // NaN == NaN
                 {"brand_new_s", 3.0}}};
  results[1] = {"b", false, "CVODE failed at t = 1.2 s", {}};
  const Comparison c = Compare(suite, base, results);
  auto verdict = [&](const std::string& case_name, const std::string& metric) {
    for (const ComparisonRow& r : c.rows)
      if (r.case_name == case_name && r.metric == metric) return r.verdict;
    ADD_FAILURE() << "no row " << case_name << " " << metric;
    return Verdict::kOk;
  };
  EXPECT_EQ(verdict("a", "step0_rise_time_s"), Verdict::kOk);
  EXPECT_EQ(verdict("a", "pressure_final_Pa"), Verdict::kFail);
  EXPECT_EQ(verdict("a", "settling_time_s"), Verdict::kOk);
  EXPECT_EQ(verdict("a", "brand_new_s"), Verdict::kNew);
  EXPECT_EQ(verdict("a", "gone_s"), Verdict::kMissing);
  EXPECT_EQ(verdict("b", ""), Verdict::kError);
  EXPECT_EQ(verdict("old", ""), Verdict::kStale);
  EXPECT_EQ(c.failures, 5);
  EXPECT_EQ(c.cases_failed, 2);
  EXPECT_EQ(c.metrics_compared, 3);

  const std::string table = FormatComparison(c, false);
  EXPECT_THAT(table, HasSubstr("case"));
  EXPECT_THAT(table, HasSubstr("verdict"));
  // the failing row shows baseline, now, the change with its percentage, what was allowed
  EXPECT_THAT(table,
              ::testing::ContainsRegex(
                  "a +pressure_final_Pa +5000000 +5100000 +\\+1e\\+05 \\(\\+2 %\\) +5 +FAIL"));
  EXPECT_THAT(table, HasSubstr("error: CVODE failed at t = 1.2 s"));
  EXPECT_THAT(table, HasSubstr("regress: FAILED: 5 of"));
  const std::string failures = FormatComparison(c, true);
  EXPECT_THAT(failures, Not(HasSubstr("step0_rise_time_s")));
  EXPECT_THAT(failures, HasSubstr("pressure_final_Pa"));
}

TEST(Compare, AllWithinToleranceSaysOk) {
  Suite suite = TwoCaseSuite();
  suite.cases.resize(1);
  Baseline base;
  base.cases["a"] = {{"x_s", 1.0}};
  const std::vector<CaseResult> results = {{"a", true, "", {{"x_s", 1.0 + 1e-7}}}};
  const Comparison c = Compare(suite, base, results);
  EXPECT_EQ(c.failures, 0);
  EXPECT_THAT(FormatComparison(c, false),
              HasSubstr("regress: ok: 1 metrics of 1 cases within tolerance"));
}

std::string Src(const std::string& rel) { return std::string(AWDSIM_SOURCE_DIR) + "/" + rel; }

// two short bench cases (1 s each, a bench second costs ~1 ms)
Suite ShortBenchSuite() {
  Suite s;
  s.name = "short";
  s.file = "short.yaml";
  SuiteCase pi;
  pi.name = "pi";
  pi.scenario_file = Src("scenarios/bench/pi_10rpm.yaml");
  pi.overrides = {"duration_s=1", "controller.pressure_setpoint_schedule=[[0,3e6]]"};
  pi.metrics = {"rise_time_s", "iae_Pa_s", "needle_travel_steps"};
  SuiteCase ol;
  ol.name = "ol";
  ol.scenario_file = Src("scenarios/bench/open_loop_10rpm.yaml");
  ol.overrides = {"duration_s=1", "controller.stiffness_schedule=[[0,2e12]]"};
  s.cases = {pi, ol};
  return s;
}

TEST(RunSuite, SameResultsOnOneOrTwoThreadsAndTheSelectionApplies) {
  const Suite suite = ShortBenchSuite();
  const std::vector<PreparedCase> cases = PrepareSuite(suite);
  const std::vector<CaseResult> one = RunSuite(cases, 1);
  const std::vector<CaseResult> two = RunSuite(cases, 2);
  ASSERT_EQ(one.size(), 2u);
  ASSERT_TRUE(one[0].ok && one[1].ok) << one[0].error << one[1].error;
  // the selection: step0_rise_time_s, step0_iae_Pa_s, needle_travel_steps
  ASSERT_EQ(one[0].metrics.size(), 3u);
  EXPECT_EQ(one[0].metrics[0].name, "step0_rise_time_s");
  EXPECT_EQ(one[0].metrics[1].name, "step0_iae_Pa_s");
  EXPECT_EQ(one[0].metrics[2].name, "needle_travel_steps");
  EXPECT_GT(one[1].metrics.size(), 3u);  // no selection: every bench metric
  for (std::size_t i = 0; i < one.size(); ++i) {
    ASSERT_EQ(one[i].metrics.size(), two[i].metrics.size());
    for (std::size_t k = 0; k < one[i].metrics.size(); ++k) {
      EXPECT_EQ(one[i].metrics[k].name, two[i].metrics[k].name);
      const double a = one[i].metrics[k].value, b = two[i].metrics[k].value;
      EXPECT_TRUE(a == b || (std::isnan(a) && std::isnan(b))) << one[i].metrics[k].name;
    }
  }
  // its own baseline passes with zero tolerance: same build, bit for bit
  Suite exact = suite;
  exact.default_tolerance = {};
  EXPECT_EQ(Compare(exact, MakeBaseline(exact, one, "t"), two).failures, 0);
}

TEST(PrepareSuite, RefusesAMetricOfTheOtherKindAndBadOverrides) {
  Suite suite = ShortBenchSuite();
  suite.cases[0].line = 7;
  suite.cases[0].metrics = {"speed_gain_1s_m_s"};
  try {
    PrepareSuite(suite);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "short.yaml:7: key 'cases.metrics': case 'pi': metric 'speed_gain_1s_m_s' does "
                 "not apply to a bench scenario");
  }
  suite = ShortBenchSuite();
  suite.cases[1].overrides.push_back("coupling.elastcity_Pa_m3=1");
  try {
    PrepareSuite(suite);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("case 'ol': --set:1:1: key 'coupling.elastcity_Pa_m3'"));
  }
}

}  // namespace
}  // namespace awdsim
