#include "controllers/ecu_signals.h"

namespace awdsim {
namespace {

constexpr double Flag(bool b) { return b ? 1.0 : 0.0; }
constexpr bool IsSet(double v) { return v > 0.5; }

}  // namespace

std::optional<EcuInput> FindEcuInput(std::string_view name) {
  for (std::size_t i = 0; i < kEcuInputCount; ++i)
    if (kEcuInputNames[i] == name) return static_cast<EcuInput>(i);
  return std::nullopt;
}

std::optional<EcuOutput> FindEcuOutput(std::string_view name) {
  for (std::size_t i = 0; i < kEcuOutputCount; ++i)
    if (kEcuOutputNames[i] == name) return static_cast<EcuOutput>(i);
  return std::nullopt;
}

std::array<double, kEcuInputCount> EcuInputValues(const EcuInputs& in) {
  return {in.time_s,
          in.pressure_measured_Pa,
          in.slip_speed_rad_s,
          in.oil_temperature_degC,
          in.stepper_position_steps,
          in.vehicle_speed_m_s,
          in.engine_torque_Nm,
          in.accelerator,
          in.wheel_speed_rad_s[0],
          in.wheel_speed_rad_s[1],
          in.wheel_speed_rad_s[2],
          in.wheel_speed_rad_s[3],
          Flag(in.brake_light),
          Flag(in.abs_active),
          Flag(in.esp_active)};
}

EcuInputs EcuInputsFromValues(const std::array<double, kEcuInputCount>& v) {
  auto at = [&v](EcuInput i) { return v[static_cast<std::size_t>(i)]; };
  EcuInputs in;
  in.time_s = at(EcuInput::kTime);
  in.pressure_measured_Pa = at(EcuInput::kPressureMeasured);
  in.slip_speed_rad_s = at(EcuInput::kSlipSpeed);
  in.oil_temperature_degC = at(EcuInput::kOilTemperature);
  in.stepper_position_steps = at(EcuInput::kStepperPosition);
  in.vehicle_speed_m_s = at(EcuInput::kVehicleSpeed);
  in.engine_torque_Nm = at(EcuInput::kEngineTorque);
  in.accelerator = at(EcuInput::kAccelerator);
  in.wheel_speed_rad_s = {at(EcuInput::kWheelSpeedFl), at(EcuInput::kWheelSpeedFr),
                          at(EcuInput::kWheelSpeedRl), at(EcuInput::kWheelSpeedRr)};
  in.brake_light = IsSet(at(EcuInput::kBrakeLight));
  in.abs_active = IsSet(at(EcuInput::kAbsActive));
  in.esp_active = IsSet(at(EcuInput::kEspActive));
  return in;
}

std::array<double, kEcuOutputCount> ValveCommandValues(const ValveCommand& cmd) {
  return {cmd.stiffness_cmd_Pa_s_m3, cmd.pressure_setpoint_Pa, Flag(cmd.valve_powered),
          Flag(cmd.output_limited)};
}

ValveCommand ValveCommandFromValues(const std::array<double, kEcuOutputCount>& v) {
  ValveCommand cmd;
  cmd.stiffness_cmd_Pa_s_m3 = v[static_cast<std::size_t>(EcuOutput::kStiffnessCmd)];
  cmd.pressure_setpoint_Pa = v[static_cast<std::size_t>(EcuOutput::kPressureSetpoint)];
  cmd.valve_powered = IsSet(v[static_cast<std::size_t>(EcuOutput::kValvePowered)]);
  cmd.output_limited = IsSet(v[static_cast<std::size_t>(EcuOutput::kOutputLimited)]);
  return cmd;
}

}  // namespace awdsim
