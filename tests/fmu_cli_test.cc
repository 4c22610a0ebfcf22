// controller.type: fmu from the command line: the project's PI packaged as an FMU
// (examples/fmu_pi/) against the built-in PI on the bench, byte for byte; a bad FMU is exit 2
// and a failing one exit 1, with nothing written either way.

#include <gtest/gtest.h>

#include "tests/cli_test_util.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

#include "controllers/fmu/test/fmu_test_util.h"

namespace {

namespace fs = std::filesystem;
using Result = awdsim::test::CliResult;
using awdsim::test::Awdsim;
using awdsim::test::ReadFile;
using awdsim::test::Shell;
using awdsim::test::Src;
using awdsim::test::WriteFile;

// a fresh folder for one test, removed with its content at the end of the test
struct ScratchDir {
  explicit ScratchDir(const std::string& name)
      : path(fs::temp_directory_path() /
             ("awdsim_fmu_cli_test_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  fs::path path;
};

// scenarios/bench/fmu_pi_10rpm.yaml names the FMU in the README's build folder; this build's
// FMU may be elsewhere (another build folder), and the loader checks the file's own path before
// --set replaces it: the test runs a copy of the scenario with this build's FMU in it
fs::path FmuScenario(const fs::path& dir) {
  std::string text = ReadFile(Src("scenarios/bench/fmu_pi_10rpm.yaml"));
  const std::string from = "fmu: ../../build/examples/fmu_pi/pi.fmu";
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "the scenario's fmu line changed";
  if (at != std::string::npos) text.replace(at, from.size(), "fmu: " + std::string(AWDSIM_PI_FMU));
  const fs::path path = dir / "fmu_pi_10rpm.yaml";
  WriteFile(path, text);
  return path;
}

TEST(FmuCli, PiFmuRunIsByteIdenticalToTheBuiltinPi) {
  const ScratchDir scratch("identical");
  const fs::path& dir = scratch.path;
  const Result builtin =
      Awdsim("run " + Src("scenarios/bench/pi_10rpm.yaml") + " --out " + (dir / "pi").string());
  ASSERT_EQ(builtin.exit_code, 0) << builtin.err;
  const Result fmu =
      Awdsim("run " + FmuScenario(dir).string() + " --out " + (dir / "fmu").string());
  ASSERT_EQ(fmu.exit_code, 0) << fmu.err;
  const std::string a = ReadFile(dir / "pi" / "timeseries.csv");
  const std::string b = ReadFile(dir / "fmu" / "timeseries.csv");
  ASSERT_GT(a.size(), 100000u);  // 16 001 rows were written
  EXPECT_TRUE(a == b) << "the FMU's time series differs from the built-in's";
  // the step metrics too, apart from the scenario's name and the controller's type
  std::string ma = ReadFile(dir / "pi" / "metrics.json");
  std::string mb = ReadFile(dir / "fmu" / "metrics.json");
  const auto strip = [](std::string s) {
    return s.substr(s.find("\"definitions\""));  // after "scenario", "kind", "controller"
  };
  EXPECT_EQ(strip(ma), strip(mb));
  // the resolved scenario reproduces the run
  const Result again = Awdsim("run " + (dir / "fmu" / "scenario.resolved.yaml").string() +
                              " --out " + (dir / "again").string());
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_TRUE(ReadFile(dir / "again" / "timeseries.csv") == b);
}

TEST(FmuCli, ShippedScenarioRunsFromTheReadmeBuildFolder) {
  // only meaningful when this build is the README's `build/` (CI's), else skipped
  if (!fs::exists(Src("build/examples/fmu_pi/pi.fmu"))) GTEST_SKIP() << "no build/ folder";
  const ScratchDir scratch("shipped");
  const fs::path& dir = scratch.path;
  const Result r = Awdsim("run " + Src("scenarios/bench/fmu_pi_10rpm.yaml") + " --out " +
                          (dir / "out").string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(FmuCli, BadFmuIsExitTwoAndWritesNothing) {
  const ScratchDir scratch("bad");
  const fs::path& dir = scratch.path;
  const fs::path scenario = FmuScenario(dir);
  WriteFile(dir / "text.fmu", "not a zip\n");
  const fs::path out = dir / "out";
  const Result r =
      Awdsim("run " + scenario.string() + " --set controller.fmu=" + (dir / "text.fmu").string() +
             " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  // where the scenario gives the key (here: the --set), the FMU named in the message
  EXPECT_NE(r.err.find("--set:1:16: key 'controller.fmu': " + (dir / "text.fmu").string() +
                       ": not a readable FMU"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out));
  // a parameter the FMU does not have
  const Result p = Awdsim("run " + scenario.string() +
                          " --set controller.parameters.gain_s_m4=1 --out " + out.string());
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_NE(p.err.find("--set:1:33: key 'controller.parameters.gain_s_m4': "), std::string::npos)
      << p.err;
  EXPECT_NE(p.err.find(".fmu: the FMU has no variable 'gain_s_m4'"), std::string::npos) << p.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(FmuCli, FmuFailingInTheRunIsExitOneAndWritesNothing) {
  // the PI binary built with test faults: fmi2DoStep returns fmi2Error from fault_time_s on
  const ScratchDir scratch("fault");
  const fs::path& dir = scratch.path;
  std::string xml = ReadFile(AWDSIM_PI_FMU_XML);
  xml.replace(xml.find("  </ModelVariables>"), 0,
              "    <ScalarVariable name=\"fault_mode\" valueReference=\"20\" "
              "causality=\"parameter\" variability=\"fixed\"><Integer start=\"0\"/>"
              "</ScalarVariable>\n"
              "    <ScalarVariable name=\"fault_time_s\" valueReference=\"21\" "
              "causality=\"parameter\" variability=\"fixed\"><Real start=\"0\"/>"
              "</ScalarVariable>\n");
  const std::string fmu =
      awdsim::fmu::test::MakeFmu(dir.string(), "fault", xml, AWDSIM_PI_FMU_FAULTS_SO);
  const fs::path out = dir / "out";
  const Result r = Awdsim("run " + FmuScenario(dir).string() + " --set controller.fmu=" + fmu +
                          " --set controller.parameters.fault_mode=1"
                          " --set controller.parameters.fault_time_s=2.5 --out " +
                          out.string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("fmi2DoStep returned fmi2Error at t = 2.5 s"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("test fault: step refused"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  // on_fault: continue finishes the run with the valve held safe and logs the fault
  const Result c = Awdsim("run " + FmuScenario(dir).string() + " --set controller.fmu=" + fmu +
                          " --set controller.parameters.fault_mode=1"
                          " --set controller.parameters.fault_time_s=2.5"
                          " --set controller.on_fault=continue --out " +
                          out.string());
  EXPECT_EQ(c.exit_code, 0) << c.err;
  EXPECT_NE(
      ReadFile(out / "events.csv")
          .find("2.5,\"controller fmu\",\"" + fmu + ": fmi2DoStep returned fmi2Error at t = 2.5 s"),
      std::string::npos)
      << ReadFile(out / "events.csv");
}

TEST(FmuCli, FmuWithItsOwnNamesIsWiredByTheScenariosMap) {
  // the PI binary under other variable names, wired with controller.fmu_map in YAML
  const ScratchDir scratch("renamed");
  const fs::path& dir = scratch.path;
  std::string xml = ReadFile(AWDSIM_PI_FMU_XML);
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"pressure_measured_Pa", "y"},
                                 {"pressure_setpoint_Pa", "r"},
                                 {"stiffness_cmd_Pa_s_m3", "u"},
                                 {"output_limited", "clipped"},
                                 {"gain_s_m3", "K"},
                                 {"integral_time_s", "Ti"},
                                 {"tracking_time_s", "Tt"}}) {
    xml.replace(xml.find("name=\"" + from + "\""), from.size() + 7, "name=\"" + to + "\"");
  }
  const std::string fmu =
      awdsim::fmu::test::MakeFmu(dir.string(), "renamed", xml, AWDSIM_PI_FMU_SO);
  std::string text = ReadFile(FmuScenario(dir));
  const std::size_t params = text.find("  parameters:");
  ASSERT_NE(params, std::string::npos);
  text = text.substr(0, params) + "  parameters: {K: 9.89e+05, Ti: 0.1632, Tt: 0.03}\n";
  text.replace(text.find("fmu: /"), 5 + std::string(AWDSIM_PI_FMU).size(), "fmu: " + fmu);
  WriteFile(dir / "unmapped.yaml", text);
  WriteFile(dir / "renamed.yaml", text +
                                      "  fmu_map:\n"
                                      "    y: pressure_measured_Pa\n"
                                      "    r: pressure_setpoint_Pa\n"
                                      "    u: stiffness_cmd_Pa_s_m3\n"
                                      "    clipped: output_limited\n");
  const Result builtin =
      Awdsim("run " + Src("scenarios/bench/pi_10rpm.yaml") + " --out " + (dir / "pi").string());
  ASSERT_EQ(builtin.exit_code, 0) << builtin.err;
  const Result r =
      Awdsim("run " + (dir / "renamed.yaml").string() + " --out " + (dir / "fmu").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(ReadFile(dir / "pi" / "timeseries.csv") == ReadFile(dir / "fmu" / "timeseries.csv"));
  // without the map the FMU's first input is not connected: bad input, nothing written
  const Result unmapped =
      Awdsim("run " + (dir / "unmapped.yaml").string() + " --out " + (dir / "x").string());
  EXPECT_EQ(unmapped.exit_code, 2);
  // controller.fmu_map is not given: the message points at the controller section
  const std::size_t at = text.find("\ncontroller:");
  ASSERT_NE(at, std::string::npos);
  const auto section_line =
      2 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n');
  EXPECT_NE(unmapped.err.find("unmapped.yaml:" + std::to_string(section_line) +
                              ":1: key 'controller.fmu_map': "),
            std::string::npos)
      << unmapped.err;
  EXPECT_NE(unmapped.err.find("renamed.fmu: the FMU input 'y' is not connected"), std::string::npos)
      << unmapped.err;
  EXPECT_FALSE(fs::exists(dir / "x"));
}

}  // namespace
