#pragma once
// Helpers shared by the whole-scenario tests: build a bench scenario from YAML, run it, and
// read signals out of the result.

#include <charconv>
#include <string>
#include <vector>

#include "scenarios/scenario_loader.h"
#include "sim/bench_simulation.h"

namespace awdsim::test {

/// Shortest round-trip text of a double, for building scenario YAML and --set values exactly.
inline std::string Exact(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

inline std::string SourcePath(const std::string& relative) {
  return std::string(AWDSIM_SOURCE_DIR) + "/" + relative;
}

struct BenchRun {
  std::vector<double> t, p, p_max, p_meas, setpoint, stiffness;
  RunHealth health;
};

inline BenchRun RunBench(const Scenario& s) {
  BenchSimulation sim(s);
  sim.Run();
  const SignalTable& tab = sim.signals();
  BenchRun r;
  r.t = tab.Column(tab.Index("time_s"));
  r.p = tab.Column(tab.Index("pressure_Pa"));
  r.p_max = tab.Column(tab.Index("pressure_max_Pa"));
  r.p_meas = tab.Column(tab.Index("pressure_measured_Pa"));
  r.setpoint = tab.Column(tab.Index("pressure_setpoint_Pa"));
  r.stiffness = tab.Column(tab.Index("stiffness_Pa_s_m3"));
  r.health = sim.health();
  return r;
}

/// Linear interpolation of samples (t, y) at time tq (t increasing, tq inside).
inline double Interp(const std::vector<double>& t, const std::vector<double>& y, double tq) {
  std::size_t i = 1;
  while (i + 1 < t.size() && t[i] < tq) ++i;
  const double w = (tq - t[i - 1]) / (t[i] - t[i - 1]);
  return y[i - 1] + w * (y[i] - y[i - 1]);
}

}  // namespace awdsim::test
