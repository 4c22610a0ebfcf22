// The controller plugin ABI: a built-in through its adapter, in-process and dlopen'd, and the
// C example plugin reproduce the direct C++ controller bit for bit; every load fault is refused
// with an InputError naming the key; every run fault is latched with its message and the safe
// command; instances are independent (no globals).

#include "controllers/plugin_controller.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "common/input_error.h"
#include "controllers/builtin_adapter.h"
#include "controllers/ecu_signals.h"

namespace awdsim {
namespace {

ControllerParams PiParams() {
  ControllerParams p;
  p.type = "pi";
  p.sample_time_s = 0.01;
  p.gain_s_m3 = 9.89e5;  // the pi_10rpm design (zeta 0.7, d 1.75)
  p.integral_time_s = 0.1632;
  p.pressure_setpoint_schedule.points = {{0.0, 3.0e6}, {1.0, 5.0e6}, {2.0, 7.0e6}};
  return p;
}

ControllerParams ParamsFor(const std::string& type) {
  ControllerParams p = PiParams();
  p.type = type;
  if (type == "p") p.p_bias_Pa_s_m3 = 1.0e12;
  return p;
}

// a seeded, reproducible sequence of what the ECU sees: readings spread far enough around the
// set-points to drive the command into both limits
std::vector<EcuInputs> InputSequence(int samples) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> pressure(0.0, 9.0e6), slip(0.2, 2.5);
  std::vector<EcuInputs> seq(static_cast<std::size_t>(samples));
  for (int k = 0; k < samples; ++k) {
    EcuInputs& in = seq[static_cast<std::size_t>(k)];
    in.time_s = 0.01 * k;
    in.pressure_measured_Pa = pressure(rng);
    in.slip_speed_rad_s = slip(rng);
  }
  return seq;
}

std::uint64_t Bits(double v) { return std::bit_cast<std::uint64_t>(v); }

// runs both controllers over the same inputs; every output must be identical to the bit
void ExpectIdentical(Controller& a, Controller& b, int samples = 300) {
  a.Reset();
  b.Reset();
  int limited = 0;
  for (const EcuInputs& in : InputSequence(samples)) {
    const ValveCommand x = a.Step(in), y = b.Step(in);
    ASSERT_EQ(Bits(x.stiffness_cmd_Pa_s_m3), Bits(y.stiffness_cmd_Pa_s_m3)) << "t = " << in.time_s;
    ASSERT_EQ(Bits(x.pressure_setpoint_Pa), Bits(y.pressure_setpoint_Pa)) << "t = " << in.time_s;
    ASSERT_EQ(x.valve_powered, y.valve_powered);
    ASSERT_EQ(x.output_limited, y.output_limited);
    limited += x.output_limited ? 1 : 0;
  }
  EXPECT_TRUE(a.fault_message().empty()) << a.fault_message();
  EXPECT_TRUE(b.fault_message().empty()) << b.fault_message();
  // the comparison covers the clamp too (for the types that clamp), not just the linear part
  EXPECT_GT(limited, 0);
}

PluginParameters PiGiven() { return {{"gain_s_m3", 9.89e5}, {"integral_time_s", 0.1632}}; }

// the C structs carry the canonical ECU signals (controllers/ecu_signals.h): each field named
// exactly as its signal, in the signal list's order
#define AWDSIM_FIELD_OF(type, member) \
  std::pair<std::string_view, std::size_t> { #member, offsetof(type, member) }

template <std::size_t N, std::size_t M>
void ExpectFieldsAre(const std::array<std::pair<std::string_view, std::size_t>, N>& fields,
                     const std::array<std::string_view, M>& names) {
  static_assert(N == M, "one struct field per canonical signal");
  for (std::size_t i = 0; i < N; ++i) {
    EXPECT_EQ(fields[i].first, names[i]);
    if (i > 0) {
      EXPECT_GT(fields[i].second, fields[i - 1].second) << fields[i].first;
    }
  }
}

TEST(PluginAbi, StructsFollowTheCanonicalSignalList) {
  ExpectFieldsAre(std::array{AWDSIM_FIELD_OF(awdsim_ecu_inputs, time_s),
                             AWDSIM_FIELD_OF(awdsim_ecu_inputs, pressure_measured_Pa),
                             AWDSIM_FIELD_OF(awdsim_ecu_inputs, slip_speed_rad_s),
                             AWDSIM_FIELD_OF(awdsim_ecu_inputs, oil_temperature_degC),
                             AWDSIM_FIELD_OF(awdsim_ecu_inputs, stepper_position_steps),
                             AWDSIM_FIELD_OF(awdsim_ecu_inputs, vehicle_speed_m_s),
                             AWDSIM_FIELD_OF(awdsim_ecu_inputs, engine_torque_Nm),
                             AWDSIM_FIELD_OF(awdsim_ecu_inputs, accelerator),
                             AWDSIM_FIELD_OF(awdsim_ecu_inputs, wheel_speed_fl_rad_s),
                             AWDSIM_FIELD_OF(awdsim_ecu_inputs, wheel_speed_fr_rad_s),
                             AWDSIM_FIELD_OF(awdsim_ecu_inputs, wheel_speed_rl_rad_s),
                             AWDSIM_FIELD_OF(awdsim_ecu_inputs, wheel_speed_rr_rad_s),
                             AWDSIM_FIELD_OF(awdsim_ecu_inputs, brake_light),
                             AWDSIM_FIELD_OF(awdsim_ecu_inputs, abs_active),
                             AWDSIM_FIELD_OF(awdsim_ecu_inputs, esp_active)},
                  kEcuInputNames);
  ExpectFieldsAre(std::array{AWDSIM_FIELD_OF(awdsim_valve_command, stiffness_cmd_Pa_s_m3),
                             AWDSIM_FIELD_OF(awdsim_valve_command, pressure_setpoint_Pa),
                             AWDSIM_FIELD_OF(awdsim_valve_command, valve_powered),
                             AWDSIM_FIELD_OF(awdsim_valve_command, output_limited)},
                  kEcuOutputNames);
}

// an in-test plugin whose command is one input, chosen by its canonical index (parameter
// "index"): it shows what the host copied into each field
struct EchoInstance {
  std::size_t index;
};
void* EchoCreate(const awdsim_controller_config* config, char*, std::size_t) {
  return new EchoInstance{static_cast<std::size_t>(config->parameter_values[0])};
}
int EchoReset(void*, char*, std::size_t) { return AWDSIM_CONTROLLER_OK; }
int EchoStep(void* instance, const awdsim_ecu_inputs* in, awdsim_valve_command* out, char*,
             std::size_t) {
  const double values[] = {in->time_s,
                           in->pressure_measured_Pa,
                           in->slip_speed_rad_s,
                           in->oil_temperature_degC,
                           in->stepper_position_steps,
                           in->vehicle_speed_m_s,
                           in->engine_torque_Nm,
                           in->accelerator,
                           in->wheel_speed_fl_rad_s,
                           in->wheel_speed_fr_rad_s,
                           in->wheel_speed_rl_rad_s,
                           in->wheel_speed_rr_rad_s,
                           static_cast<double>(in->brake_light),
                           static_cast<double>(in->abs_active),
                           static_cast<double>(in->esp_active)};
  out->stiffness_cmd_Pa_s_m3 = values[static_cast<EchoInstance*>(instance)->index];
  return AWDSIM_CONTROLLER_OK;
}
void EchoDestroy(void* instance) { delete static_cast<EchoInstance*>(instance); }
const awdsim_controller_parameter kEchoParameters[] = {{"index", 0, 0.0, nullptr},
                                                       {nullptr, 0, 0.0, nullptr}};
const awdsim_controller_plugin kEcho = {AWDSIM_CONTROLLER_ABI_VERSION,
                                        "echo",
                                        kEchoParameters,
                                        &EchoCreate,
                                        &EchoReset,
                                        &EchoStep,
                                        &EchoDestroy};

TEST(PluginController, EveryInputReachesThePluginInItsField) {
  EcuInputs in;
  in.time_s = 1.25;
  in.pressure_measured_Pa = 2.0e6;
  in.slip_speed_rad_s = 0.75;
  in.oil_temperature_degC = 55.0;
  in.stepper_position_steps = 17.0;
  in.vehicle_speed_m_s = 13.5;
  in.engine_torque_Nm = 210.0;
  in.accelerator = 0.6;
  in.wheel_speed_rad_s = {40.0, 41.0, 42.0, 43.0};
  in.brake_light = true;
  in.abs_active = false;
  in.esp_active = true;
  const auto expected = EcuInputValues(in);
  for (std::size_t i = 0; i < kEcuInputCount; ++i) {
    SCOPED_TRACE(kEcuInputNames[i]);
    PluginController echo(&kEcho, nullptr, "test", PiParams(), {{"index", double(i)}});
    echo.Reset();
    EXPECT_EQ(echo.Step(in).stiffness_cmd_Pa_s_m3, expected[i]);
  }
}

TEST(PluginController, BuiltinsThroughTheAbiMatchTheDirectCallBitForBit) {
  for (const std::string type : {"pi", "p", "three_point", "pi_scheduled"}) {
    SCOPED_TRACE(type);
    const ControllerParams p = ParamsFor(type);
    auto direct = MakeController(p);
    auto through_abi = MakeBuiltinThroughAbi(p);
    ExpectIdentical(*direct, *through_abi);
  }
}

TEST(PluginController, WhatTheAbiCannotCarryIsRefused) {
  ControllerParams p;
  EXPECT_EQ(BuiltinPluginTable("open_loop"), nullptr);
  EXPECT_EQ(BuiltinPluginTable("existing"), nullptr);
  EXPECT_THROW(MakeBuiltinThroughAbi(p), InputError);
  ControllerParams car = PiParams();
  car.setpoint_source = "torque_share";
  EXPECT_THROW(MakeBuiltinThroughAbi(car), InputError);
}

TEST(PluginController, DlopenedBuiltinPiMatchesTheBuiltinBitForBit) {
  auto direct = MakeController(PiParams());
  auto plugin = LoadPluginController(AWDSIM_PLUGIN_BUILTIN_PI, PiParams(), PiGiven());
  EXPECT_EQ(plugin->name(), "pi");
  ExpectIdentical(*direct, *plugin);
}

// the C example has the same equations in the same order, compiled as C99 without contraction:
// it gives the same doubles
TEST(PluginController, CExamplePiMatchesTheBuiltinBitForBit) {
  auto direct = MakeController(PiParams());
  auto plugin = LoadPluginController(AWDSIM_PLUGIN_PI, PiParams(), PiGiven());
  EXPECT_EQ(plugin->name(), "plugin_pi");
  // defaults filled in, in the table's order
  ASSERT_EQ(plugin->resolved_parameters().size(), 6u);
  EXPECT_EQ(plugin->resolved_parameters()[2].first, "tracking_time_s");
  EXPECT_EQ(plugin->resolved_parameters()[2].second, 0.03);
  ExpectIdentical(*direct, *plugin);
}

// two instances of one library live at once and interleave: each must give what it gives alone
TEST(PluginController, InstancesOfOneLibraryAreIndependent) {
  PluginParameters other = PiGiven();
  other[0].second = 2.0e6;
  auto a = LoadPluginController(AWDSIM_PLUGIN_PI, PiParams(), PiGiven());
  auto b = LoadPluginController(AWDSIM_PLUGIN_PI, PiParams(), other);
  auto a_alone = MakeController(PiParams());
  ControllerParams pb = PiParams();
  pb.gain_s_m3 = 2.0e6;
  auto b_alone = MakeController(pb);
  a->Reset();
  b->Reset();
  a_alone->Reset();
  b_alone->Reset();
  for (const EcuInputs& in : InputSequence(200)) {
    ASSERT_EQ(Bits(a->Step(in).stiffness_cmd_Pa_s_m3),
              Bits(a_alone->Step(in).stiffness_cmd_Pa_s_m3));
    ASSERT_EQ(Bits(b->Step(in).stiffness_cmd_Pa_s_m3),
              Bits(b_alone->Step(in).stiffness_cmd_Pa_s_m3));
  }
}

// the InputError's key and a part of its message
void ExpectRefused(const std::string& library, const PluginParameters& given,
                   const std::string& key, const std::string& text,
                   const ControllerParams& params = PiParams()) {
  try {
    LoadPluginController(library, params, given);
    ADD_FAILURE() << library << " was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, key) << e.what();
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

TEST(PluginController, LoadFaultsAreRefusedNamingTheKey) {
  ExpectRefused("/nonexistent/plugin.so", {}, "controller.library", "no such file");
  ExpectRefused("", {}, "controller.library", "required key is missing");
  // a text file is not a shared object: dlopen's own reason is shown
  const std::filesystem::path text =
      std::filesystem::temp_directory_path() /
      ("awdsim_not_a_plugin_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
       ".so");
  std::ofstream(text) << "not an ELF file\n";
  ExpectRefused(text.string(), {}, "controller.library", "cannot be loaded as a shared library");
  std::filesystem::remove(text);
  ExpectRefused(AWDSIM_PLUGIN_FAULT_NO_SYMBOL, {}, "controller.library",
                "has no symbol 'awdsim_controller_plugin_v1'");
  ExpectRefused(AWDSIM_PLUGIN_FAULT_NULL_TABLE, {}, "controller.library", "returned NULL");
  ExpectRefused(AWDSIM_PLUGIN_FAULT_WRONG_ABI, {}, "controller.library",
                "plugin ABI version 99, this awdsim speaks version 1");
  ExpectRefused(AWDSIM_PLUGIN_FAULT_NO_STEP, {}, "controller.library", "step, destroy (NULL)");
  ExpectRefused(AWDSIM_PLUGIN_FAULT_CREATE_NULL, {}, "controller.parameters",
                "refused its parameters: stiffness_Pa_s_m3 is not to my liking");
}

TEST(PluginController, ParameterNamesAreCheckedAgainstTheTable) {
  ExpectRefused(AWDSIM_PLUGIN_PI, {{"gain_s_m3", 1e6}, {"integral_time", 0.1}},
                "controller.parameters.integral_time", "unknown parameter of plugin 'plugin_pi'");
  ExpectRefused(AWDSIM_PLUGIN_PI, {{"gain_s_m3", 1e6}}, "controller.parameters.integral_time_s",
                "required parameter of plugin 'plugin_pi'");
  // the plugin's own range check, through create's message
  ExpectRefused(AWDSIM_PLUGIN_PI, {{"gain_s_m3", -1.0}, {"integral_time_s", 0.1}},
                "controller.parameters", "gain_s_m3 = -1 must be a finite number > 0");
  ExpectRefused(AWDSIM_PLUGIN_FAULT_HEALTHY, {{"stiffness_Pa_s_m3", 0.0}}, "controller.parameters",
                "stiffness_Pa_s_m3 = 0 must be > 0");
}

// the adapter turns the C++ controller's InputError into create's NULL and message (no
// exception crosses the C boundary)
TEST(PluginController, AdapterCatchesTheBuiltinsExceptionAtTheBoundary) {
  ControllerParams no_setpoint = PiParams();
  no_setpoint.pressure_setpoint_schedule.points.clear();
  const awdsim_controller_plugin* table = BuiltinPluginTable("pi");
  ASSERT_NE(table, nullptr);
  try {
    PluginController c(table, nullptr, "built-in", no_setpoint, PiGiven());
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("controller.pressure_setpoint_schedule"),
              std::string::npos)
        << e.what();
  }
}

// a run fault: from t = 0.5 s on (the test plugins' fault time) the plugin fails; before it the
// constant command passes, after it the safe command comes back and the message stays
void ExpectRunFault(const std::string& library, const std::string& text) {
  SCOPED_TRACE(library);
  auto c = LoadPluginController(library, PiParams(), {});
  c->Reset();
  std::string first;
  for (const EcuInputs& in : InputSequence(100)) {
    const ValveCommand cmd = c->Step(in);
    if (in.time_s < 0.5 - 1e-9) {  // 1e-9 s: far below the 10 ms sample spacing
      EXPECT_TRUE(c->fault_message().empty()) << c->fault_message();
      EXPECT_EQ(cmd.stiffness_cmd_Pa_s_m3, 1.0e12);
      EXPECT_TRUE(cmd.valve_powered);
      continue;
    }
    EXPECT_FALSE(cmd.valve_powered) << "t = " << in.time_s;
    if (first.empty()) first = c->fault_message();
    // the first fault is kept, not overwritten by later samples
    EXPECT_EQ(c->fault_message(), first);
  }
  EXPECT_NE(first.find(text), std::string::npos) << first;
  // Reset clears the fault (a new run)
  c->Reset();
  EXPECT_TRUE(c->fault_message().empty());
}

TEST(PluginController, RunFaultsAreLatchedWithTheSafeCommand) {
  ExpectRunFault(AWDSIM_PLUGIN_FAULT_STEP_STATUS,
                 "step returned status 7: integrator overflow (test plugin)");
  ExpectRunFault(AWDSIM_PLUGIN_FAULT_STEP_NAN, "step returned stiffness_cmd_Pa_s_m3 = nan");
  ExpectRunFault(AWDSIM_PLUGIN_FAULT_STEP_INF, "step returned stiffness_cmd_Pa_s_m3 = inf");
  ExpectRunFault(AWDSIM_PLUGIN_FAULT_THROWING, "step threw a C++ exception across the C ABI");
}

}  // namespace
}  // namespace awdsim
