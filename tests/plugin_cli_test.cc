// `controller.type: plugin` from the command line: the built-in PI and the same PI loaded as a
// shared library (through the adapter, and the C example) give byte-identical time series; a
// plugin that cannot be loaded is bad input (exit 2, nothing written, the key named); a fault
// during the run drives the valve to its safe state and ends the run with exit 1 and nothing
// written, or with controller.on_fault: continue finishes it with the valve held open and the
// fault in events.csv and metrics.json.

#include <gtest/gtest.h>

#include "tests/cli_test_util.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using Result = awdsim::test::CliResult;
using awdsim::test::Awdsim;
using awdsim::test::ReadFile;
using awdsim::test::Shell;
using awdsim::test::Src;
using awdsim::test::WriteFile;
fs::path TempDir(const std::string& name) { return awdsim::test::TempDir("plugin_cli_test", name); }

// scenarios/bench/pi_10rpm.yaml with its PI replaced by the plugin `library` given the same
// gains through controller.parameters (everything else, the set-point schedule included, kept)
std::string PiScenarioAsPlugin(const std::string& library) {
  std::string text = ReadFile(Src("scenarios/bench/pi_10rpm.yaml"));
  for (const char* line :
       {"  gain_s_m3: 9.89e+05\n", "  integral_time_s: 0.1632\n", "  tracking_time_s: 0.03\n"}) {
    const std::size_t at = text.find(line);
    EXPECT_NE(at, std::string::npos) << line;
    if (at != std::string::npos) text.erase(at, std::string(line).size());
  }
  const std::string type = "  type: pi\n";
  const std::size_t at = text.find(type);
  EXPECT_NE(at, std::string::npos);
  text.replace(at, type.size(),
               "  type: plugin\n  library: " + library +
                   "\n  parameters: {gain_s_m3: 9.89e+05, integral_time_s: 0.1632, "
                   "tracking_time_s: 0.03}\n");
  return text;
}

TEST(PluginCli, BuiltinAndPluginPiGiveByteIdenticalTimeseries) {
  const fs::path dir = TempDir("identical");
  const Result builtin = Awdsim("run " + Src("scenarios/bench/pi_10rpm.yaml") + " --out " +
                                (dir / "builtin").string());
  ASSERT_EQ(builtin.exit_code, 0) << builtin.err;
  const std::string expected = ReadFile(dir / "builtin" / "timeseries.csv");
  ASSERT_GT(expected.size(), 100000u);  // 16 001 rows: a whole run, not an empty file
  for (const std::string library : {AWDSIM_PLUGIN_BUILTIN_PI, AWDSIM_PLUGIN_PI}) {
    SCOPED_TRACE(library);
    const fs::path scenario = dir / "pi_plugin.yaml";
    WriteFile(scenario, PiScenarioAsPlugin(library));
    const fs::path out = dir / "plugin";
    fs::remove_all(out);
    const Result r = Awdsim("run " + scenario.string() + " --out " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("controller plugin"), std::string::npos) << r.out;
    EXPECT_TRUE(ReadFile(out / "timeseries.csv") == expected)
        << "timeseries.csv differs from the built-in's";
    EXPECT_EQ(ReadFile(out / "events.csv"), "time_s,source,message\n");
  }
  fs::remove_all(dir);
}

// a 1 s bench run of the constant-command test plugin `library` (faults strike at t = 0.5 s)
std::string FaultScenario(const std::string& library, const std::string& extra = "") {
  return "name: plugin_fault\nkind: bench\nduration_s: 1\nbench:\n  slip_speed_rad_s: 1.0\n"
         "controller:\n  type: plugin\n  library: " +
         library + "\n" + extra;
}

struct LoadFault {
  std::string library;
  std::string extra;  // more controller keys
  std::string key;    // the key the message must name
  std::string text;   // and a part of what it says
  int line;           // the scenario line it points at: the key's, its map's or its section's
};

TEST(PluginCli, PluginsThatCannotBeLoadedAreBadInput) {
  const fs::path dir = TempDir("load");
  const fs::path not_elf = dir / "not_a_plugin.so";
  WriteFile(not_elf, "not an ELF file\n");
  const std::vector<LoadFault> faults = {
      {(dir / "missing.so").string(), "", "controller.library", "missing.so", 8},
      {not_elf.string(), "", "controller.library", "cannot be loaded as a shared library", 8},
      {AWDSIM_PLUGIN_FAULT_NO_SYMBOL, "", "controller.library",
       "has no symbol 'awdsim_controller_plugin_v1'", 8},
      {AWDSIM_PLUGIN_FAULT_WRONG_ABI, "", "controller.library",
       "plugin ABI version 99, this awdsim speaks version 1", 8},
      // controller.parameters not given: the controller section (line 6)
      {AWDSIM_PLUGIN_FAULT_CREATE_NULL, "", "controller.parameters",
       "refused its parameters: stiffness_Pa_s_m3 is not to my liking", 6},
      {AWDSIM_PLUGIN_FAULT_HEALTHY, "  parameters: {stiffness_Pa_s_m: 1e12}\n",
       "controller.parameters.stiffness_Pa_s_m", "unknown parameter of plugin 'constant'", 9},
      // a required entry missing: the map it belongs in
      {AWDSIM_PLUGIN_PI, "  parameters: {gain_s_m3: 1e6}\n",
       "controller.parameters.integral_time_s", "required parameter of plugin 'plugin_pi'", 9},
  };
  for (const LoadFault& f : faults) {
    SCOPED_TRACE(f.library + " " + f.extra);
    const fs::path scenario = dir / "fault.yaml";
    WriteFile(scenario, FaultScenario(f.library, f.extra));
    const fs::path out = dir / "run";
    const Result r = Awdsim("run " + scenario.string() + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(scenario.string() + ":" + std::to_string(f.line) + ":"), std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("key '" + f.key + "'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(f.text), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
    // awdsim check loads the controller too, and refuses alike
    const Result c = Awdsim("check " + scenario.string());
    EXPECT_EQ(c.exit_code, 2) << c.err;
    EXPECT_EQ(c.err, r.err);
  }
  fs::remove_all(dir);
}

struct RunFault {
  std::string library;
  std::string text;
};

const std::vector<RunFault>& RunFaults() {
  static const std::vector<RunFault> faults = {
      {AWDSIM_PLUGIN_FAULT_STEP_STATUS, "step returned status 7: integrator overflow"},
      {AWDSIM_PLUGIN_FAULT_STEP_NAN, "step returned stiffness_cmd_Pa_s_m3 = nan"},
      {AWDSIM_PLUGIN_FAULT_STEP_INF, "step returned stiffness_cmd_Pa_s_m3 = inf"},
      {AWDSIM_PLUGIN_FAULT_THROWING, "step threw a C++ exception across the C ABI"},
  };
  return faults;
}

TEST(PluginCli, FaultDuringARunStopsItWithExitOneAndWritesNothing) {
  const fs::path dir = TempDir("stop");
  for (const RunFault& f : RunFaults()) {
    SCOPED_TRACE(f.library);
    const fs::path scenario = dir / "fault.yaml";
    WriteFile(scenario, FaultScenario(f.library));  // on_fault: stop is the default
    const fs::path out = dir / "run";
    const Result r = Awdsim("run " + scenario.string() + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find("controller plugin " + f.library + " fault at t = 0.5 s"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find(f.text), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("safe state"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("nothing was written"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
  fs::remove_all(dir);
}

// column `name` of a CSV text, as numbers
std::vector<double> Column(const std::string& csv, const std::string& name) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string cell; std::getline(hs, cell, ',');) header.push_back(cell);
  const auto col = std::find(header.begin(), header.end(), name) - header.begin();
  std::vector<double> values;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::string cell;
    for (long i = 0; i <= col; ++i) std::getline(ls, cell, ',');
    values.push_back(std::stod(cell));
  }
  return values;
}

TEST(PluginCli, OnFaultContinueFinishesWithTheValveHeldOpen) {
  const fs::path dir = TempDir("continue");
  for (const RunFault& f : RunFaults()) {
    SCOPED_TRACE(f.library);
    const fs::path scenario = dir / "fault.yaml";
    WriteFile(scenario, FaultScenario(f.library, "  on_fault: continue\n"));
    const fs::path out = dir / "run";
    fs::remove_all(out);
    const Result r = Awdsim("run " + scenario.string() + " --out " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("event at t = 0.500 s"), std::string::npos) << r.out;
    // events.csv: the header and the one fault, at its time
    const std::string events = ReadFile(out / "events.csv");
    EXPECT_EQ(events.rfind("time_s,source,message\n0.5,\"controller plugin ", 0), 0u) << events;
    EXPECT_NE(events.find(f.text), std::string::npos) << events;
    EXPECT_EQ(std::count(events.begin(), events.end(), '\n'), 2) << events;
    EXPECT_NE(ReadFile(out / "metrics.json").find("\"controller_faults\": 1"), std::string::npos);
    // the needle: closed by the plugin's command before the fault, fully open (0) after it
    // once the spring has returned it, and never closed again
    const std::string ts = ReadFile(out / "timeseries.csv");
    const std::vector<double> t = Column(ts, "time_s"),
                              needle = Column(ts, "needle_position_steps");
    ASSERT_EQ(t.size(), needle.size());
    ASSERT_GT(t.size(), 900u);
    double before = 0.0;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] < 0.5) before = needle[i];
    EXPECT_GT(before, 0.0);
    EXPECT_EQ(needle.back(), 0.0);
    const auto open_at =
        std::find(needle.begin() + static_cast<long>(t.size() / 2), needle.end(), 0.0);
    ASSERT_NE(open_at, needle.end());
    EXPECT_TRUE(std::all_of(open_at, needle.end(), [](double s) { return s == 0.0; }));
  }
  fs::remove_all(dir);
}

TEST(PluginCli, HealthyPluginRunLogsNoEvents) {
  const fs::path dir = TempDir("healthy");
  const fs::path scenario = dir / "healthy.yaml";
  WriteFile(scenario, FaultScenario(AWDSIM_PLUGIN_FAULT_HEALTHY));
  const Result r = Awdsim("run " + scenario.string() + " --out " + (dir / "run").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(ReadFile(dir / "run" / "events.csv"), "time_s,source,message\n");
  EXPECT_NE(ReadFile(dir / "run" / "metrics.json").find("\"controller_faults\": 0"),
            std::string::npos);
  fs::remove_all(dir);
}

}  // namespace

// the car's master uses the same ECU stage: a plugin drives the car's valve, set through --set
// (controller.parameters.NAME=VALUE sets one parameter), and its fault is handled the same way
TEST(PluginCli, CarRunTakesAPluginAndHandlesItsFault) {
  const fs::path dir = TempDir("car");
  const std::string car = Src("scenarios/vehicle/launch_tarmac_2nd_30kmh.yaml");
  const std::string plugin = " --set controller.type=plugin --set controller.library=";
  Result r = Awdsim("run " + car + " --out " + (dir / "stop").string() + plugin +
                    AWDSIM_PLUGIN_FAULT_STEP_STATUS);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("fault at t = 0.5 s"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "stop"));
  r = Awdsim(
      "run " + car + " --out " + (dir / "continue").string() + plugin +
      AWDSIM_PLUGIN_FAULT_STEP_STATUS +
      " --set controller.on_fault=continue --set controller.parameters.stiffness_Pa_s_m3=2e12");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string events = ReadFile(dir / "continue" / "events.csv");
  EXPECT_EQ(events.rfind("time_s,source,message\n0.5,", 0), 0u) << events;
  EXPECT_NE(events.find("step returned status 7"), std::string::npos) << events;
  EXPECT_NE(ReadFile(dir / "continue" / "metrics.json").find("\"controller_faults\": 1"),
            std::string::npos);
  // the parameter reached the plugin: its constant command before the fault, the open valve's
  // after it
  const std::string ts = ReadFile(dir / "continue" / "timeseries.csv");
  const std::vector<double> t = Column(ts, "time_s"), cmd = Column(ts, "stiffness_cmd_Pa_s_m3");
  ASSERT_EQ(t.size(), cmd.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    // from the second controller sample (10 ms) on, whatever the order of the first log row
    // and the first sample
    if (t[i] >= 0.01 && t[i] < 0.5) {
      ASSERT_EQ(cmd[i], 2e12) << "t = " << t[i];
    }
    if (t[i] >= 0.5) {
      ASSERT_LT(cmd[i], 2e12) << "t = " << t[i];
    }
  }
  fs::remove_all(dir);
}
