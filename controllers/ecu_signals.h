#pragma once
/// @file
/// The canonical names of what the ECU sees (EcuInputs) and commands (ValveCommand), one name
/// per signal, with its unit suffix as in scenario keys. Plugins, FMUs (`controller.fmu_map`)
/// and logs refer to signals by these names; the index order is part of the plugin ABI
/// (controllers/awdsim_controller_abi.h) and only ever grows at the end.
/// Flags are 0 or 1 as numbers (a value > 0.5 reads as true).

#include <array>
#include <optional>
#include <string_view>

#include "controllers/controller.h"

namespace awdsim {

enum class EcuInput : int {
  kTime,
  kPressureMeasured,
  kSlipSpeed,
  kOilTemperature,
  kStepperPosition,
  kVehicleSpeed,
  kEngineTorque,
  kAccelerator,
  kWheelSpeedFl,
  kWheelSpeedFr,
  kWheelSpeedRl,
  kWheelSpeedRr,
  kBrakeLight,
  kAbsActive,
  kEspActive,
  kCount
};

enum class EcuOutput : int {
  kStiffnessCmd,
  kPressureSetpoint,
  kValvePowered,
  kOutputLimited,
  kCount
};

inline constexpr std::size_t kEcuInputCount = static_cast<std::size_t>(EcuInput::kCount);
inline constexpr std::size_t kEcuOutputCount = static_cast<std::size_t>(EcuOutput::kCount);

/// Names of the inputs, indexed by EcuInput.
inline constexpr std::array<std::string_view, kEcuInputCount> kEcuInputNames{
    "time_s",
    "pressure_measured_Pa",
    "slip_speed_rad_s",
    "oil_temperature_degC",
    "stepper_position_steps",
    "vehicle_speed_m_s",
    "engine_torque_Nm",
    "accelerator",
    "wheel_speed_fl_rad_s",
    "wheel_speed_fr_rad_s",
    "wheel_speed_rl_rad_s",
    "wheel_speed_rr_rad_s",
    "brake_light",
    "abs_active",
    "esp_active",
};

/// Names of the outputs, indexed by EcuOutput.
inline constexpr std::array<std::string_view, kEcuOutputCount> kEcuOutputNames{
    "stiffness_cmd_Pa_s_m3",
    "pressure_setpoint_Pa",
    "valve_powered",
    "output_limited",
};

/// The input or output index of a name, if it is one.
std::optional<EcuInput> FindEcuInput(std::string_view name);
std::optional<EcuOutput> FindEcuOutput(std::string_view name);

/// Every input as a number, in EcuInput order (flags 0/1). Allocates nothing.
std::array<double, kEcuInputCount> EcuInputValues(const EcuInputs& in);
/// Inputs from numbers in EcuInput order (flags: > 0.5 is true).
EcuInputs EcuInputsFromValues(const std::array<double, kEcuInputCount>& values);

/// Every output as a number, in EcuOutput order (flags 0/1).
std::array<double, kEcuOutputCount> ValveCommandValues(const ValveCommand& cmd);
/// A command from numbers in EcuOutput order (flags: > 0.5 is true).
ValveCommand ValveCommandFromValues(const std::array<double, kEcuOutputCount>& values);

}  // namespace awdsim
