#include "sim/bench_simulation.h"

#include <cmath>
#include <limits>

#include "common/input_error.h"

namespace awdsim {
namespace {

// state vector layout
constexpr int kPressure = 0;
constexpr int kPressureMax = 1;
constexpr int kSlipAngle = 2;
constexpr int kStates = 3;

// column layout of the signal table (ChannelNames() in the same order)
enum Column : std::size_t {
  kColTime,
  kColPressure,
  kColPressureMeasured,
  kColSetpoint,
  kColStiffnessCmd,
  kColStiffnessLimited,
  kColStiffness,
  kColNeedle,
  kColSlip,
  kColTorque,
  kColPressureMax,
  kColSaturated,
  kColCount
};

long Ratio(double period_s, double step_s) { return std::lround(period_s / step_s); }

}  // namespace

/// The right-hand side seen by CVODE: inputs (ω, δ) are held over the macro step.
class BenchSimulation::Plant final : public OdeSystem {
 public:
  Plant(const DifferentialPump& pump, const HydraulicCircuit& circuit, double elasticity_Pa_m3)
      : pump_(pump), circuit_(circuit), elasticity_Pa_m3_(elasticity_Pa_m3) {}

  int Size() const override { return kStates; }

  void Rhs(double /*t_s*/, const Eigen::Ref<const Eigen::VectorXd>& y,
           Eigen::Ref<Eigen::VectorXd> ydot) override {
    const double q = pump_.Flow_m3_s(slip_speed_rad_s, y[kSlipAngle]);
    ydot[kPressure] = circuit_.PressureRate_Pa_s(y[kPressure], q, stiffness_Pa_s_m3);
    ydot[kPressureMax] = circuit_.PressureRate_Pa_s(y[kPressureMax], q, kShut);
    ydot[kSlipAngle] = slip_speed_rad_s;
  }

  void Jacobian(double /*t_s*/, const Eigen::Ref<const Eigen::VectorXd>& y,
                Eigen::Ref<Eigen::MatrixXd> jac) override {
    jac(kPressure, kPressure) =
        circuit_.PressureRateDerivative_1_s(y[kPressure], stiffness_Pa_s_m3);
    jac(kPressureMax, kPressureMax) = circuit_.PressureRateDerivative_1_s(y[kPressureMax], kShut);
    // the ripple makes both pressures depend on the pump phase θ: c·∂Q/∂θ by central difference
    // of the pump law over a small phase step (exact enough for a Newton matrix)
    constexpr double kPhaseStep_rad = 1e-6;
    const double dq_dtheta = (pump_.Flow_m3_s(slip_speed_rad_s, y[kSlipAngle] + kPhaseStep_rad) -
                              pump_.Flow_m3_s(slip_speed_rad_s, y[kSlipAngle] - kPhaseStep_rad)) /
                             (2.0 * kPhaseStep_rad);
    jac(kPressure, kSlipAngle) = elasticity_Pa_m3_ * dq_dtheta;
    jac(kPressureMax, kSlipAngle) = elasticity_Pa_m3_ * dq_dtheta;
  }

  double slip_speed_rad_s{0.0};
  double stiffness_Pa_s_m3{0.0};

 private:
  static constexpr double kShut = std::numeric_limits<double>::infinity();
  const DifferentialPump& pump_;
  const HydraulicCircuit& circuit_;
  double elasticity_Pa_m3_;  // c
};

std::vector<std::string> BenchSimulation::ChannelNames() {
  return {"time_s",
          "pressure_Pa",
          "pressure_measured_Pa",
          "pressure_setpoint_Pa",
          "stiffness_cmd_Pa_s_m3",
          "stiffness_limited_Pa_s_m3",
          "stiffness_Pa_s_m3",
          "needle_position_steps",
          "slip_speed_rad_s",
          "clutch_torque_Nm",
          "pressure_max_Pa",
          "valve_saturated"};
}

BenchSimulation::BenchSimulation(const Scenario& scenario)
    : scenario_(scenario),
      pump_(scenario.coupling),
      circuit_(scenario.coupling),
      valve_(scenario.coupling),
      clutch_(scenario.coupling),
      sensor_(scenario.coupling),
      controller_(MakeController(scenario.controller)),
      plant_(std::make_unique<Plant>(pump_, circuit_, scenario.coupling.elasticity_Pa_m3)),
      signals_(ChannelNames(),
               static_cast<std::size_t>(std::lround(scenario.duration_s / scenario.step_s)) + 1) {
  const double h = scenario.step_s;
  steps_total_ = static_cast<long>(signals_.rows()) - 1;
  adc_every_ = Ratio(scenario.coupling.adc_period_s, h);
  controller_every_ = Ratio(scenario.controller.sample_time_s, h);
  stepper_every_ = Ratio(scenario.coupling.stepper_step_period_s, h);

  const double p0 = scenario.coupling.initial_pressure_Pa;
  Eigen::VectorXd y0(kStates);
  y0 << p0, scenario.coupling.feed_pressure_Pa, 0.0;
  CvodeOptions options;
  options.relative_tolerance = scenario.solver.relative_tolerance;
  options.absolute_tolerance =
      Eigen::VectorXd::Constant(kStates, scenario.solver.pressure_tolerance_Pa);
  // θ only sets the ripple phase: 1e-6 rad is far below one ripple period
  options.absolute_tolerance[kSlipAngle] = 1e-6;
  options.max_steps = scenario.solver.max_steps_per_macro_step;
  options.initial_step_s = scenario.solver.initial_step_s;
  options.max_order = scenario.solver.max_order;
  solver_ = std::make_unique<CvodeSolver>(plant_.get(), 0.0, y0, options);
  valve_.Reset();
  sensor_.Reset(p0);
  controller_->Reset();
}

BenchSimulation::~BenchSimulation() = default;

void BenchSimulation::Sample(long k) {
  const double t = static_cast<double>(k) * scenario_.step_s;
  const double p = solver_->state()[kPressure];
  const double oil_degC = scenario_.coupling.oil_temperature_degC;
  // 1. the A/D samples the pressure sensor (sample and hold until its next period)
  if (k % adc_every_ == 0) sensor_.Sample(p);
  // 2. the controller samples what the ECU sees and commands the valve (zero-order hold)
  if (k % controller_every_ == 0) {
    EcuInputs in;
    in.time_s = t;
    in.pressure_measured_Pa = sensor_.Measured_Pa();
    in.slip_speed_rad_s = scenario_.bench.SlipSpeedAt(t);
    in.oil_temperature_degC = oil_degC;
    in.stepper_position_steps = valve_.stepper().PositionSteps();
    command_ = controller_->Step(in);
    valve_.Command(command_.stiffness_cmd_Pa_s_m3, oil_degC, command_.valve_powered);
    // saturated: the controller's limit or the table's clipped what was wanted
    saturated_ = command_.output_limited ||
                 valve_.LimitedCommand_Pa_s_m3() != command_.stiffness_cmd_Pa_s_m3;
    if (saturated_) ++health_.valve_saturated_samples;
  }
  // 3. the stepper moves the needle toward the table's target
  if (k % stepper_every_ == 0) valve_.Tick();
}

void BenchSimulation::Log(long k) {
  const auto y = solver_->state();
  const double omega = plant_->slip_speed_rad_s;
  const CouplingParams& c = scenario_.coupling;
  std::span<double> row = signals_.Row(static_cast<std::size_t>(k));
  row[kColTime] = static_cast<double>(k) * scenario_.step_s;
  row[kColPressure] = y[kPressure];
  row[kColPressureMeasured] = sensor_.Measured_Pa();
  // open loop has no set-point: log the level the commanded stiffness should give, p_f + k·ω·δ
  row[kColSetpoint] =
      std::isnan(command_.pressure_setpoint_Pa)
          ? HydraulicCircuit::EquilibriumPressure_Pa(c.feed_pressure_Pa, c.pump_capacity_m3_rad,
                                                     omega, command_.stiffness_cmd_Pa_s_m3)
          : command_.pressure_setpoint_Pa;
  row[kColStiffnessCmd] = command_.stiffness_cmd_Pa_s_m3;
  row[kColStiffnessLimited] = valve_.LimitedCommand_Pa_s_m3();
  row[kColStiffness] = plant_->stiffness_Pa_s_m3;
  row[kColNeedle] = valve_.stepper().PositionSteps();
  row[kColSlip] = omega;
  row[kColTorque] = clutch_.Torque_Nm(y[kPressure], omega);
  row[kColPressureMax] = y[kPressureMax];
  row[kColSaturated] = saturated_ ? 1.0 : 0.0;
}

void BenchSimulation::Run() {
  const double h = scenario_.step_s;
  for (long k = 0; k <= steps_total_; ++k) {
    const double t = static_cast<double>(k) * h;
    Sample(k);
    // 4. inputs for the next interval; a jump in them restarts CVODE's history
    const double omega = scenario_.bench.SlipSpeedAt(t);
    const double delta = valve_.Stiffness_Pa_s_m3(scenario_.coupling.oil_temperature_degC);
    if (k > 0 && (omega != plant_->slip_speed_rad_s || delta != plant_->stiffness_Pa_s_m3))
      solver_->Reinit(t);
    plant_->slip_speed_rad_s = omega;
    plant_->stiffness_Pa_s_m3 = delta;
    // 5. log the state at t with the inputs in force from t on
    Log(k);
    if (k == steps_total_) break;
    // 6. the coupling's hydraulics integrate to t + h
    solver_->AdvanceTo(static_cast<double>(k + 1) * h);
    const auto y = solver_->state();
    if (!y.allFinite())
      throw SimulationError("state became non-finite at t = " + std::to_string(t + h) + " s");
    ++health_.macro_steps;
  }
  health_.cvode = solver_->Stats();
  health_.needle_travel_steps = valve_.stepper().StepsTravelled();
}

}  // namespace awdsim
