#pragma once
/// @file
/// ValveActuator: the ECU's valve chain composed, command → table → stepper → needle valve
/// (thesis ch. 3.1):
///
///   x* = ValveTable(δ_cmd, T_meas),  s ← StepperMotor(x*) one step per period,
///   δ = NeedleValve(s/N, T_oil)
///
/// Reads:  stiffness command δ_cmd [Pa·s/m³] and measured oil temperature T_meas [°C]
///         (controller period), power flag, actual oil temperature T_oil [°C].
/// Writes: actual throttle stiffness δ [Pa·s/m³] (to HydraulicCircuit), the table-limited
///         command [Pa·s/m³] (for logging the saturation), the stepper (travel metrics).
/// Tick() once per stepper_step_period_s. With CouplingParams::ideal the actuator delivers the
/// commanded stiffness exactly and at once (no table, no needle law limits); unpowered in
/// ideal mode the valve is fully open at once.

#include "coupling/coupling_params.h"
#include "coupling/needle_valve.h"
#include "coupling/stepper_motor.h"
#include "coupling/valve_table.h"

namespace awdsim {

class ValveActuator {
 public:
  /// Builds table, stepper and valve from p; starts fully open (as after Reset()).
  explicit ValveActuator(const CouplingParams& p);

  /// Needle fully open, no command yet, stepper travel counter 0.
  void Reset();

  /// New stiffness command δ_cmd > 0 [Pa·s/m³] with the ECU's oil temperature [°C];
  /// unpowered → the spring opens the needle.
  void Command(double stiffness_cmd_Pa_s_m3, double oil_temperature_measured_degC, bool powered);

  /// One stepper period.
  void Tick();

  /// Actual throttle stiffness δ now [Pa·s/m³] at the actual oil temperature [°C]. Ideal:
  /// the last command exactly (before any command, or unpowered: the fully-open stiffness).
  double Stiffness_Pa_s_m3(double oil_temperature_degC) const;

  /// The last command after the table's limits [Pa·s/m³]; δ_open before any command.
  double LimitedCommand_Pa_s_m3() const { return limited_command_Pa_s_m3_; }

  /// The needle's stepper (position, travel).
  const StepperMotor& stepper() const { return stepper_; }

 private:
  ValveTable table_;
  StepperMotor stepper_;
  NeedleValve valve_;
  bool ideal_;                     // CouplingParams::ideal: command delivered exactly
  double open_stiffness_Pa_s_m3_;  // δ_open at η_ref
  bool has_command_{false};        // ideal mode: a powered command is held
  double command_Pa_s_m3_{0.0};    // last δ_cmd
  double limited_command_Pa_s_m3_{0.0};
};

}  // namespace awdsim
