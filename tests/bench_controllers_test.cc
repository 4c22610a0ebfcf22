// The built-in three_point, p and pi_scheduled controllers on the bench (thesis ch. 5, 8):
// whole runs against the closed forms of the linearised loop and against each other.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "bench_test_util.h"
#include "coupling/pressure_sensor_chain.h"
#include "metrics/step_response.h"
#include "sim/bench_metrics.h"

namespace awdsim {
namespace {

using test::BenchRun;
using test::Exact;
using test::Interp;
using test::RunBench;
using test::SourcePath;

constexpr double kPi = 3.14159265358979323846;

double RpmToRadS(double rpm) { return rpm * 2.0 * kPi / 60.0; }

BenchMetrics RunMetrics(const Scenario& s) {
  BenchSimulation sim(s);
  sim.Run();
  return ComputeBenchMetrics(sim);
}

std::string Rpm(int rpm) { return std::string(rpm < 10 ? "0" : "").append(std::to_string(rpm)); }

// pi_scheduled at 5, 10, 15, 20 rpm with the real chain: zero stationary error where the valve
// is not saturated (within 2 A/D LSB, as the fixed PI in bench_pi_test), and every unsaturated
// step rises faster than the open-loop stiffness step to the same pressure (open_loop_*.yaml).
TEST(BenchPiScheduled, NoStationaryErrorAndFasterThanOpenLoopAtEveryBenchSpeed) {
  for (int rpm : {5, 10, 15, 20}) {
    SCOPED_TRACE(std::to_string(rpm) + " rpm");
    const Scenario s =
        LoadScenarioFile(SourcePath("scenarios/bench/pi_scheduled_10rpm.yaml"),
                         {"bench.slip_speed_rad_s=" + Exact(RpmToRadS(rpm)), "duration_s=32",
                          "output.final_window_fraction=0.25",
                          "controller.pressure_setpoint_schedule=[[0, 3e6], [8, 5e6], [16, 7e6], "
                          "[24, 3e6]]"});
    const BenchMetrics m = RunMetrics(s);
    const BenchMetrics open = RunMetrics(
        LoadScenarioFile(SourcePath("scenarios/bench/open_loop_" + Rpm(rpm) + "rpm.yaml")));
    ASSERT_EQ(m.steps.size(), 4u);
    ASSERT_EQ(open.steps.size(), 4u);
    const double lsb_Pa = PressureSensorChain(s.coupling).Lsb_Pa();
    for (const BenchStepMetrics& st : m.steps) {
      // only 70 bar at 5 rpm needs more than the table's 8e12 (9.1e12, see bench_pi_test)
      const bool unreachable = rpm == 5 && st.index == 2;
      EXPECT_EQ(st.stiffness_saturated, unreachable) << "step " << st.index;
      if (unreachable) continue;
      // (at 15 rpm and 50 bar the operating point δ = 2.14e12 sits on the 2e12 Ti boundary:
      // without the schedule's hysteresis the ripple switched Ti at the ripple frequency and
      // the mean settled 0.4 bar off; GainSchedule::Hysteretic)
      EXPECT_LT(std::abs(st.response.steady_state_error), 2.0 * lsb_Pa) << "step " << st.index;
      // after the 5 rpm saturation the 30 bar step starts from the saturated pressure, not
      // from 70 bar as the open loop's does: not comparable
      if (rpm == 5 && st.index == 3) continue;
      EXPECT_LT(st.response.rise_time_s, open.steps[st.index].response.rise_time_s)
          << "step " << st.index;
    }
  }
}

// Anti-windup (thesis 5.2.1): at 5 rpm 70 bar is out of reach and the command saturates for
// 4 s; on the following step down to 50 bar the loop with tracking (Tt = 30 ms) overshoots
// less than the one without (Tt = 1e9 s: the tracking term is 1e-11 of the integral's).
TEST(BenchPiScheduled, TrackingReducesTheOvershootAfterSaturation) {
  const std::vector<std::string> base = {
      "bench.slip_speed_rad_s=" + Exact(RpmToRadS(5)), "duration_s=12",
      "controller.pressure_setpoint_schedule=[[0, 3e6], [4, 7e6], [8, 5e6]]"};
  std::vector<std::string> no_tracking = base;
  no_tracking.push_back("controller.tracking_time_s=1e9");
  const std::string file = SourcePath("scenarios/bench/pi_scheduled_10rpm.yaml");
  const BenchMetrics with = RunMetrics(LoadScenarioFile(file, base));
  const BenchMetrics without = RunMetrics(LoadScenarioFile(file, no_tracking));
  ASSERT_EQ(with.steps.size(), 3u);
  ASSERT_TRUE(with.steps[1].stiffness_saturated);
  ASSERT_TRUE(without.steps[1].stiffness_saturated);
  const double os_with = with.steps[2].response.overshoot_pct;
  const double os_without = without.steps[2].response.overshoot_pct;
  RecordProperty("overshoot_with_tracking_pct", std::to_string(os_with));
  RecordProperty("overshoot_without_tracking_pct", std::to_string(os_without));
  EXPECT_LT(os_with, os_without);
}

// three_point with the ideal chain: the command ramps at its rate while the error is outside
// the band, and at the end of every level the pressure is held within the dead band.
TEST(BenchThreePoint, MovesAtItsRateAndHoldsWithinTheDeadBand) {
  const Scenario s = LoadScenarioFile(SourcePath("scenarios/bench/three_point_10rpm.yaml"),
                                      {"coupling.ideal=true"});
  const BenchRun r = RunBench(s);
  const double rate = s.controller.three_point_rate_Pa_s_m3_s;
  // 30 -> 50 bar at t = 10 s: far outside the band from 10 s until about 16 s
  const double slope = (Interp(r.t, r.stiffness, 15.0) - Interp(r.t, r.stiffness, 12.0)) / 3.0;
  // the command moves in steps of rate·h every h, so a 3 s difference is exact to one step
  const double one_step = rate * s.controller.sample_time_s;
  EXPECT_NEAR(slope, rate, one_step / 3.0);
  const BenchMetrics m = RunMetrics(s);
  ASSERT_EQ(m.steps.size(), 4u);
  for (const BenchStepMetrics& st : m.steps) {
    EXPECT_LE(std::abs(st.response.steady_state_error), s.controller.three_point_dead_band_Pa)
        << "step " << st.index;
  }
}

// p with the ideal chain: a small set-point step Δr from the bias's operating point leaves
// e_ss = Δr·α/(α + Kβ) = Δr/(1 + K·k·ω) (the static plant p = p_f + k·ω·δ is affine in δ, so
// the linearised closed form is exact in steady state).
TEST(BenchP, StationaryErrorMatchesTheLinearisedLoop) {
  const Scenario base = LoadScenarioFile(SourcePath("scenarios/bench/p_10rpm.yaml"));
  const double k = base.coupling.pump_capacity_m3_rad;
  const double omega = base.bench.slip_speed_rad_s;
  const double gain = base.controller.gain_s_m3;
  const double p0 = base.coupling.feed_pressure_Pa + k * omega * base.controller.p_bias_Pa_s_m3;
  const double step_Pa = 2.0e4;  // 0.2 bar
  const Scenario s = LoadScenarioFile(
      SourcePath("scenarios/bench/p_10rpm.yaml"),
      {"coupling.ideal=true", "duration_s=4", "solver.relative_tolerance=1e-10",
       "solver.pressure_tolerance_Pa=1e-4", "coupling.initial_pressure_Pa=" + Exact(p0),
       "controller.pressure_setpoint_schedule=[[0, " + Exact(p0 + step_Pa) + "]]"});
  const BenchRun r = RunBench(s);
  const double e_ss = step_Pa / (1.0 + gain * k * omega);
  const double e_end = p0 + step_Pa - r.p.back();
  // the closed loop's pole α + Kβ = 7.1 1/s has decayed to e^-28 after 4 s: what remains is
  // the solver's error (rtol 1e-10 of 50 bar = 5e-4 Pa); 1e-4 of the step bounds both
  EXPECT_NEAR(e_end, e_ss, 1e-4 * step_Pa);
  // and a P loop does leave an error: 41 % of the step
  EXPECT_GT(e_end, 0.3 * step_Pa);
}

}  // namespace
}  // namespace awdsim

namespace awdsim {
namespace {

// `existing` on the bench, its bus signals from the scenario (thesis 6.2: CANalyzer). It sets
// the stiffness that gives its wanted pressure p_w at the slip speed it supposes from the
// vehicle speed, ω_sup = 0.13 rad/m·v. With the ideal chain and its constants equal to the
// coupling's, the open-loop equilibrium p_f + k·ω·δ is p_w when the bench turns at ω_sup, and
// p_f + (ω/ω_sup)·(p_w − p_f) at another ω: the stationary error of a control without pressure
// feedback (thesis ch. 7.2), which the pressure controllers remove. Tolerance 1e-4 relative:
// 6 s is 60 time constants δ/c of the pressure (residual e^-60) and CVODE's rtol is 1e-6.
TEST(BenchExisting, ReachesItsWantedPressureOnlyAtTheSupposedSlipSpeed) {
  const std::string file = SourcePath("scenarios/bench/existing_10rpm.yaml");
  for (double factor : {1.0, 2.0}) {
    SCOPED_TRACE(factor);
    const Scenario s = LoadScenarioFile(
        file, {"coupling.ideal=true", "bench.slip_speed_rad_s=" + Exact(factor * 1.047197551)});
    const BenchRun r = RunBench(s);
    const double wanted_Pa = r.setpoint.back();
    const double p_f = s.coupling.feed_pressure_Pa;
    ASSERT_GT(wanted_Pa, 10e5);  // 17.2 bar: well above the feed pressure
    const double expected_Pa = p_f + factor * (wanted_Pa - p_f);
    EXPECT_NEAR(r.p.back(), expected_Pa, 1e-4 * expected_Pa);
  }
}

}  // namespace
}  // namespace awdsim
