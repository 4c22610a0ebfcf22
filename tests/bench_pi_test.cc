// The PI pressure loop on the bench (thesis ch. 5.2, 7.1): zero stationary error, and with the
// ideal chain its step response agrees with the linearised second-order closed loop of the
// design equations.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "bench_test_util.h"
#include "coupling/hydraulic_circuit.h"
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

// Closed-loop step response of G_d(s) = (Kβ·s + Kβ/Ti)/(s² + (α + Kβ)·s + Kβ/Ti) (thesis 5.2.2)
// for a unit set-point step. With ω_n² = Kβ/Ti, 2ζω_n = α + Kβ, σ = ζω_n, ω_d = ω_n·√(1 − ζ²),
// partial fractions give y(t) = 1 − e^(−σt)·[cos(ω_d t) + (α − σ)/ω_d · sin(ω_d t)].
double ClosedLoopStep(double alpha, double k_beta, double ti, double t) {
  const double wn = std::sqrt(k_beta / ti);
  const double zeta = (alpha + k_beta) / (2.0 * wn);
  const double sigma = zeta * wn;
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  return 1.0 - std::exp(-sigma * t) * (std::cos(wd * t) + (alpha - sigma) / wd * std::sin(wd * t));
}

// Design (ζ = 0.7, d = 1.75) at 10 rpm and 50 bar, then a small set-point step with the ideal
// chain, the A/D and controller at the macro step (so the loop is nearly continuous).
TEST(BenchPi, IdealStepMatchesLinearisedSecondOrderLoop) {
  const CouplingParams c;
  const double omega = 10.0 * 2.0 * kPi / 60.0;
  const double p_star = 5.0e6;
  const double delta = (p_star - c.feed_pressure_Pa) / (c.pump_capacity_m3_rad * omega);
  const HydraulicCircuit::Linearisation lin = HydraulicCircuit::Linearise(
      c.elasticity_Pa_m3, c.pump_capacity_m3_rad, omega, delta, c.feed_pressure_Pa);
  const double zeta = 0.7;
  const double d = 1.75;
  const double gain = (2.0 * zeta * d - 1.0) / (c.pump_capacity_m3_rad * omega);
  const double ti = (2.0 * zeta * d - 1.0) * delta / (d * d * c.elasticity_Pa_m3);
  // the design puts the poles at ω_cl = d·α with damping ζ
  const double wn = std::sqrt(gain * lin.beta / ti);
  EXPECT_NEAR(wn, d * lin.alpha_1_s, 1e-12 * wn);
  EXPECT_NEAR((lin.alpha_1_s + gain * lin.beta) / (2.0 * wn), zeta, 1e-12);

  const double step_Pa = 2.0e4;  // 0.2 bar: Δp/(p* − p_f) = 0.4 %, the plant's nonlinearity
  const Scenario s = LoadScenarioFile(
      SourcePath("scenarios/bench/pi_10rpm.yaml"),
      {"coupling.ideal=true", "duration_s=4", "step_s=1e-4", "coupling.adc_period_s=1e-4",
       "coupling.stepper_step_period_s=1e-4", "controller.sample_time_s=1e-4",
       "solver.relative_tolerance=1e-10", "solver.pressure_tolerance_Pa=1e-4",
       "coupling.initial_pressure_Pa=" + Exact(p_star), "controller.gain_s_m3=" + Exact(gain),
       "controller.integral_time_s=" + Exact(ti),
       "controller.initial_stiffness_Pa_s_m3=" + Exact(delta),
       "controller.pressure_setpoint_schedule=[[0, " + Exact(p_star + step_Pa) + "]]"});
  const BenchRun r = RunBench(s);
  double worst = 0.0;
  for (std::size_t j = 0; j < r.t.size(); ++j) {
    const double linear = step_Pa * ClosedLoopStep(lin.alpha_1_s, gain * lin.beta, ti, r.t[j]);
    worst = std::max(worst, std::abs(r.p[j] - p_star - linear));
  }
  // bound: plant nonlinearity O(Δp/(p* − p_f)) = 0.4 % plus the sampled loop's delay of one
  // sample, O(h·ω_cl) = 1e−4·5.1 = 0.05 %, of the step; 1 % leaves room for both
  EXPECT_LT(worst, 0.01 * step_Pa);
  // zero stationary error: the integrator removes it (ideal chain); after 4 s the transient
  // e^(−ζ·ω_cl·t) has decayed to 1e−6, so the remaining error is the solver's
  EXPECT_NEAR(r.p.back(), p_star + step_Pa, 1e-4 * step_Pa);
}

// With the real chain (ripple, 10-bit A/D, filter, stepper, table) the PI still has no
// stationary error where the valve is not saturated: each step's final mean pressure is within
// a few A/D steps of the set-point (thesis ch. 7.1: "elimination of stationary error").
TEST(BenchPi, NoStationaryErrorWithRealChain) {
  for (const char* file : {"pi_10rpm.yaml", "pi_15rpm.yaml", "pi_20rpm.yaml"}) {
    SCOPED_TRACE(file);
    const Scenario s = LoadScenarioFile(SourcePath(std::string("scenarios/bench/") + file));
    BenchSimulation sim(s);
    sim.Run();
    const BenchMetrics m = ComputeBenchMetrics(sim);
    const double lsb_Pa = PressureSensorChain(s.coupling).Lsb_Pa();
    for (const BenchStepMetrics& st : m.steps) {
      ASSERT_FALSE(st.stiffness_saturated) << "step " << st.index;
      // the loop integrates the measured error, so the mean settles to within the A/D
      // resolution (LSB ≈ 0.1 bar) plus the ripple's residual over the averaging window
      EXPECT_LT(std::abs(st.response.steady_state_error), 2.0 * lsb_Pa) << "step " << st.index;
    }
  }
}

// At 5 rpm the 70 bar set-point needs δ = 9.1e12, beyond the table's 8e12: the thesis's first
// measurement (fig. B-5) saturates, and so does the model.
TEST(BenchPi, FiveRpmSaturatesAtSeventyBar) {
  const Scenario s = LoadScenarioFile(SourcePath("scenarios/bench/pi_05rpm.yaml"));
  BenchSimulation sim(s);
  sim.Run();
  const BenchMetrics m = ComputeBenchMetrics(sim);
  ASSERT_EQ(m.steps.size(), 4u);
  EXPECT_TRUE(m.steps[2].stiffness_saturated);
  EXPECT_GT(m.steps[2].response.steady_state_error, 5e5);  // short by more than 5 bar
}

}  // namespace
}  // namespace awdsim
