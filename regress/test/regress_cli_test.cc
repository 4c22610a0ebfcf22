// `awdsim regress` and `awdsim compare` as CI and users meet them: the repository's suite
// passes against its reviewed baseline, a deliberately worse controller fails with a readable
// table, bad input is exit 2, --update writes (only when asked) a deterministic baseline, and
// compare prints two runs side by side (and plots them when matplotlib is there).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/cli_test_util.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using Result = awdsim::test::CliResult;
using awdsim::test::Awdsim;
using awdsim::test::ReadFile;
using awdsim::test::Shell;
using awdsim::test::Src;
fs::path TempDir(const std::string& name) {
  return awdsim::test::TempDir("regress_cli_test", name);
}
using ::testing::HasSubstr;

const std::string kSuite = Src("regression/suite.yaml");
const std::string kBaseline = Src("regression/baseline.json");

// the repository's suite against its reviewed baseline: what CI runs
TEST(RegressCli, RepositorySuitePassesAgainstItsBaseline) {
  const std::string before = ReadFile(kBaseline);
  const Result r = Awdsim("regress " + kSuite + " --baseline " + kBaseline + " --jobs 2");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("regress: ok:"));
  EXPECT_EQ(ReadFile(kBaseline), before);  // compared, never rewritten without --update
}

// the must-show: a PI gain 5x below its design makes the loop slower (closed-loop bandwidth
// ∝ K), and regress says so, row by row
TEST(RegressCli, WorseControllerSettingFailsWithAReadableTable) {
  const Result r = Awdsim("regress " + kSuite + " --baseline " + kBaseline +
                          " --case pi_10rpm --set controller.gain_s_m3=2e5 --failures-only");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_THAT(r.out,
              ::testing::ContainsRegex("case +metric +baseline +now +change +allowed +verdict"));
  // the rise-time row: case, metric, baseline, now, change (absolute and %), allowed, FAIL
  std::smatch m;
  const std::regex row(
      "pi_10rpm +step1_rise_time_s +([0-9.e+-]+) +([0-9.e+-]+) +\\+[0-9.e+-]+ \\(\\+[0-9.e+]+ "
      "%\\) +0\\.002 +FAIL\\n");
  ASSERT_TRUE(std::regex_search(r.out, m, row)) << r.out;
  const double base = std::stod(m[1]), now = std::stod(m[2]);
  EXPECT_GT(now, 2.0 * base);  // much slower, not a rounding difference
  EXPECT_THAT(r.out, ::testing::ContainsRegex("pi_10rpm +step1_iae_Pa_s .* FAIL"));
  EXPECT_THAT(r.out, HasSubstr("regress: FAILED:"));
  // the rows that did not change are left out with --failures-only
  EXPECT_THAT(r.out, ::testing::Not(HasSubstr("step1_target_Pa")));
  // the same case with its design gain passes: only the gain made the difference
  const Result same = Awdsim("regress " + kSuite + " --baseline " + kBaseline +
                             " --case pi_10rpm --set controller.gain_s_m3=9.89e5");
  EXPECT_EQ(same.exit_code, 0) << same.out << same.err;
}

// a case whose run fails is a regression (exit 1) with the solver's message in the table
TEST(RegressCli, AFailingRunIsARegressionWithItsMessage) {
  const Result r = Awdsim("regress " + kSuite + " --baseline " + kBaseline +
                          " --case pi_10rpm --set solver.max_steps_per_macro_step=1");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_THAT(r.out, ::testing::ContainsRegex("pi_10rpm +- +- +- +- +- +error: CVode failed"));
}

TEST(RegressCli, BadInputIsExitTwoWithAClearMessage) {
  const fs::path dir = TempDir("bad");
  Result r = Awdsim("regress " + kSuite + " --baseline " + (dir / "none.json").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("none.json: no baseline to compare with"));
  EXPECT_THAT(r.err, HasSubstr("--update"));
  EXPECT_FALSE(fs::exists(dir / "none.json"));

  std::ofstream(dir / "suite.yaml") << "name: s\ncases:\n  - scenario: x.yaml\n    metric: [a]\n";
  r = Awdsim("regress " + (dir / "suite.yaml").string() + " --baseline " + kBaseline);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("suite.yaml:4:5: key 'cases.metric': unknown key"));

  r = Awdsim("regress " + kSuite + " --baseline " + kBaseline + " --case pi_10rmp");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("no case 'pi_10rmp' in the suite"));

  r = Awdsim("regress " + kSuite + " --baseline " + kBaseline +
             " --case pi_10rpm --set controller.gain_s_m=1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("case 'pi_10rpm'"));
  EXPECT_THAT(r.err, HasSubstr("did you mean 'controller.gain_s_m3'?"));

  // a baseline of another suite
  std::ofstream(dir / "other.json") << "{\"format\": \"awdsim-regression-baseline-1\", "
                                       "\"suite\": \"other\", \"cases\": {}}\n";
  r = Awdsim("regress " + kSuite + " --baseline " + (dir / "other.json").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("the baseline is for suite 'other', not 'awdsim_regression'"));
  fs::remove_all(dir);
}

// --update: writes the suite's baseline only when asked, deterministically; a new case then
// fails as "new" until the baseline is updated
TEST(RegressCli, UpdateWritesADeterministicBaselineOnlyWhenAsked) {
  const fs::path dir = TempDir("update");
  // a small suite of one short bench case (1 s simulated)
  std::ofstream(dir / "suite.yaml")
      << "name: small\ncases:\n  - name: pi\n    scenario: " << Src("scenarios/bench/pi_10rpm.yaml")
      << "\n    set: [duration_s=1, 'controller.pressure_setpoint_schedule=[[0,3e6]]']\n";
  const std::string suite = (dir / "suite.yaml").string();
  const std::string baseline = (dir / "baseline.json").string();
  Result r = Awdsim("regress " + suite + " --baseline " + baseline + " --update");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("wrote " + baseline));
  const std::string first = ReadFile(baseline);
  EXPECT_THAT(first, HasSubstr("\"suite\": \"small\""));
  EXPECT_THAT(first, HasSubstr("\"awdsim_version\": "));
  EXPECT_THAT(first, HasSubstr("\"step0_rise_time_s\": "));
  ASSERT_EQ(Awdsim("regress " + suite + " --baseline " + baseline + " --update").exit_code, 0);
  EXPECT_EQ(ReadFile(baseline), first);  // same build, same bytes
  r = Awdsim("regress " + suite + " --baseline " + baseline);
  EXPECT_EQ(r.exit_code, 0) << r.out;

  // --update refuses --set: a baseline is the suite as it is defined
  r = Awdsim("regress " + suite + " --baseline " + baseline +
             " --update --set controller.gain_s_m3=1e5");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(ReadFile(baseline), first);

  // a case added to the suite is "new" until the baseline is updated
  std::ofstream(dir / "suite.yaml", std::ios::app)
      << "  - name: ol\n    scenario: " << Src("scenarios/bench/open_loop_10rpm.yaml")
      << "\n    set: [duration_s=1, 'controller.stiffness_schedule=[[0,2e12]]']\n"
      << "    metrics: [needle_travel_steps]\n";
  r = Awdsim("regress " + suite + " --baseline " + baseline + " --failures-only");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.out, ::testing::ContainsRegex("ol +needle_travel_steps +NaN +[0-9]+ .*new"));
  fs::remove_all(dir);
}

// compare: two runs' metrics side by side; the numbers are those of their metrics.json
TEST(CompareCli, PrintsBothRunsMetricsWithTheChange) {
  const fs::path dir = TempDir("compare");
  const std::string common =
      " --set duration_s=2 --set controller.pressure_setpoint_schedule=[[0,3e6]]";
  ASSERT_EQ(Awdsim("run " + Src("scenarios/bench/pi_10rpm.yaml") + " --out " +
                   (dir / "a").string() + common)
                .exit_code,
            0);
  ASSERT_EQ(Awdsim("run " + Src("scenarios/bench/pi_10rpm.yaml") + " --out " +
                   (dir / "b").string() + common + " --set controller.gain_s_m3=2e5")
                .exit_code,
            0);
  const Result r = Awdsim("compare " + (dir / "a").string() + " " + (dir / "b").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("A: " + (dir / "a").string() + " (bench_pi_10rpm, bench"));
  EXPECT_THAT(r.out, ::testing::ContainsRegex("metric +A +B +change B-A"));
  // the rise-time row against the value in each metrics.json ("step0_rise_time_s": v)
  auto json_value = [&](const char* run) {
    const std::string json = ReadFile(dir / run / "metrics.json");
    std::smatch m;
    EXPECT_TRUE(std::regex_search(json, m, std::regex("\"step0_rise_time_s\": ([0-9.e+-]+)")));
    return std::stod(m[1]);
  };
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      r.out, m, std::regex("step0_rise_time_s +([0-9.e+-]+) +([0-9.e+-]+) +\\+([0-9.e+-]+) \\(")))
      << r.out;
  const double a = json_value("a"), b = json_value("b");
  // the table prints 9 significant digits and the change with 4
  EXPECT_NEAR(std::stod(m[1]), a, 1e-8 * a);
  EXPECT_NEAR(std::stod(m[2]), b, 1e-8 * b);
  EXPECT_NEAR(std::stod(m[3]), b - a, 1e-3 * (b - a));
  EXPECT_THAT(r.out, ::testing::ContainsRegex("needle_travel_steps +[0-9]+ +[0-9]+ "));

  const Result bad = Awdsim("compare " + (dir / "a").string() + " " + (dir / "none").string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("metrics.json: cannot open"));

  if (std::system("/usr/bin/python3 -c 'import matplotlib' 2>/dev/null") == 0) {
    const fs::path png = dir / "both.png";
    const Result p = Awdsim("compare " + (dir / "a").string() + " " + (dir / "b").string() +
                            " --plot " + png.string() + " --signals pressure_Pa,stiffness_Pa_s_m3");
    EXPECT_EQ(p.exit_code, 0) << p.err;
    const std::string bytes = ReadFile(png);
    ASSERT_GT(bytes.size(), 8u);
    EXPECT_EQ(bytes.substr(1, 3), "PNG");
    const Result q = Awdsim("compare " + (dir / "a").string() + " " + (dir / "b").string() +
                            " --plot " + png.string() + " --signals no_such_column");
    EXPECT_EQ(q.exit_code, 2);
    EXPECT_THAT(q.err, HasSubstr("no_such_column"));
  }
  fs::remove_all(dir);
}

}  // namespace
