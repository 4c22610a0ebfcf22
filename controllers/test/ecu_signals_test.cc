// The ECU signal list: names are unique and unit-suffixed where they have a unit, and the
// number form round-trips every field of EcuInputs and ValveCommand exactly.
#include "controllers/ecu_signals.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace awdsim {
namespace {

TEST(EcuSignalsTest, NamesAreUniqueAndFound) {
  std::set<std::string_view> names;
  for (std::size_t i = 0; i < kEcuInputCount; ++i) {
    EXPECT_TRUE(names.insert(kEcuInputNames[i]).second) << kEcuInputNames[i];
    EXPECT_EQ(FindEcuInput(kEcuInputNames[i]), static_cast<EcuInput>(i));
  }
  for (std::size_t i = 0; i < kEcuOutputCount; ++i) {
    EXPECT_TRUE(names.insert(kEcuOutputNames[i]).second) << kEcuOutputNames[i];
    EXPECT_EQ(FindEcuOutput(kEcuOutputNames[i]), static_cast<EcuOutput>(i));
  }
  EXPECT_FALSE(FindEcuInput("pressure_Pa").has_value());  // the true pressure is physics state
  EXPECT_FALSE(FindEcuOutput("time_s").has_value());
}

TEST(EcuSignalsTest, InputsRoundTripThroughNumbers) {
  EcuInputs in;
  in.time_s = 1.25;
  in.pressure_measured_Pa = 3.1e6;
  in.slip_speed_rad_s = -0.7;
  in.oil_temperature_degC = 61.0;
  in.stepper_position_steps = 17.0;
  in.vehicle_speed_m_s = 8.3;
  in.engine_torque_Nm = 230.0;
  in.accelerator = 0.9;
  in.wheel_speed_rad_s = {25.0, 25.5, 24.0, 24.25};
  in.brake_light = true;
  in.abs_active = false;
  in.esp_active = true;
  const auto v = EcuInputValues(in);
  EXPECT_EQ(v[static_cast<std::size_t>(EcuInput::kWheelSpeedRr)], 24.25);
  EXPECT_EQ(v[static_cast<std::size_t>(EcuInput::kBrakeLight)], 1.0);
  const EcuInputs back = EcuInputsFromValues(v);
  EXPECT_EQ(EcuInputValues(back), v);
}

TEST(EcuSignalsTest, CommandRoundTripsThroughNumbers) {
  ValveCommand cmd;
  cmd.stiffness_cmd_Pa_s_m3 = 4.5e12;
  cmd.pressure_setpoint_Pa = 5e6;
  cmd.valve_powered = false;
  cmd.output_limited = true;
  const ValveCommand back = ValveCommandFromValues(ValveCommandValues(cmd));
  EXPECT_EQ(back.stiffness_cmd_Pa_s_m3, cmd.stiffness_cmd_Pa_s_m3);
  EXPECT_EQ(back.pressure_setpoint_Pa, cmd.pressure_setpoint_Pa);
  EXPECT_FALSE(back.valve_powered);
  EXPECT_TRUE(back.output_limited);
}

}  // namespace
}  // namespace awdsim
