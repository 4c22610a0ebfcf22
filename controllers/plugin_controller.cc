#include "controllers/plugin_controller.h"

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "common/input_error.h"
#include "controllers/ecu_signals.h"

namespace awdsim {
namespace {

// the message a plugin wrote, or a stand-in when it wrote none (or no NUL within the buffer)
std::string Message(const std::array<char, AWDSIM_CONTROLLER_ERROR_SIZE>& error) {
  const std::size_t n = strnlen(error.data(), error.size());
  if (n == 0) return "(no message)";
  return std::string(error.data(), n);
}

std::string ParameterList(const awdsim_controller_plugin& table) {
  std::string out;
  if (table.parameters != nullptr) {
    for (const awdsim_controller_parameter* p = table.parameters; p->name != nullptr; ++p) {
      if (!out.empty()) out += ", ";
      out += p->name;
    }
  }
  return out.empty() ? "none" : out;
}

// the C struct has the canonical signals of controllers/ecu_signals.h, in order: 12 doubles,
// then the 3 flags (plugin_controller_test checks names and order field by field)
static_assert(kEcuInputCount == 15 && kEcuOutputCount == 4,
              "a new ECU signal needs a field in awdsim_controller_abi.h and a new ABI version");

void FillInputs(const EcuInputs& in, awdsim_ecu_inputs* c) {
  c->time_s = in.time_s;
  c->pressure_measured_Pa = in.pressure_measured_Pa;
  c->slip_speed_rad_s = in.slip_speed_rad_s;
  c->oil_temperature_degC = in.oil_temperature_degC;
  c->stepper_position_steps = in.stepper_position_steps;
  c->vehicle_speed_m_s = in.vehicle_speed_m_s;
  c->engine_torque_Nm = in.engine_torque_Nm;
  c->accelerator = in.accelerator;
  c->wheel_speed_fl_rad_s = in.wheel_speed_rad_s[0];
  c->wheel_speed_fr_rad_s = in.wheel_speed_rad_s[1];
  c->wheel_speed_rl_rad_s = in.wheel_speed_rad_s[2];
  c->wheel_speed_rr_rad_s = in.wheel_speed_rad_s[3];
  c->brake_light = in.brake_light ? 1 : 0;
  c->abs_active = in.abs_active ? 1 : 0;
  c->esp_active = in.esp_active ? 1 : 0;
}

awdsim_valve_command InitialCommand() {
  awdsim_valve_command c{};
  c.stiffness_cmd_Pa_s_m3 = 0.0;
  c.pressure_setpoint_Pa = NAN;
  c.valve_powered = 1;
  c.output_limited = 0;
  return c;
}

ValveCommand SafeCommand() {
  ValveCommand safe;
  safe.stiffness_cmd_Pa_s_m3 = 0.0;  // not used: the unpowered stepper opens the needle
  safe.pressure_setpoint_Pa = NAN;
  safe.valve_powered = false;
  return safe;
}

}  // namespace

PluginController::PluginController(const awdsim_controller_plugin* table,
                                   std::shared_ptr<void> library, std::string origin,
                                   const ControllerParams& params, const PluginParameters& given)
    : table_(table), library_(std::move(library)), origin_(std::move(origin)) {
  const std::string key = "controller.library";
  if (table_ == nullptr) RefuseKey(key, origin_ + ": the plugin's table is NULL");
  // the version is the one field every ABI version keeps in place: check it before any other
  if (table_->abi_version != AWDSIM_CONTROLLER_ABI_VERSION) {
    RefuseKey(key, origin_ + ": plugin ABI version " + std::to_string(table_->abi_version) +
                       ", this awdsim speaks version " +
                       std::to_string(AWDSIM_CONTROLLER_ABI_VERSION) +
                       " (rebuild the plugin against controllers/awdsim_controller_abi.h)");
  }
  if (table_->name == nullptr || table_->create == nullptr || table_->reset == nullptr ||
      table_->step == nullptr || table_->destroy == nullptr) {
    RefuseKey(key, origin_ +
                       ": the plugin's table lacks its name or one of create, reset, step, "
                       "destroy (NULL)");
  }
  name_ = table_->name;
  const std::string label = "plugin '" + name_ + "' (" + origin_ + ")";

  // every given name must be one of the table's
  for (const auto& [given_name, value] : given) {
    bool known = false;
    if (table_->parameters != nullptr) {
      for (const awdsim_controller_parameter* p = table_->parameters; p->name != nullptr; ++p)
        known = known || given_name == p->name;
    }
    if (!known) {
      RefuseKey("controller.parameters." + given_name,
                "unknown parameter of " + label + "; it takes: " + ParameterList(*table_));
    }
  }
  // every table parameter gets a value, given or default, in the table's order
  if (table_->parameters != nullptr) {
    for (const awdsim_controller_parameter* p = table_->parameters; p->name != nullptr; ++p) {
      const auto it = std::find_if(given.begin(), given.end(),
                                   [&](const auto& g) { return g.first == p->name; });
      if (it == given.end() && p->has_default == 0) {
        RefuseKey(std::string("controller.parameters.") + p->name,
                  "required parameter of " + label + " is missing" +
                      (p->description != nullptr ? std::string(" (") + p->description + ")" : ""));
      }
      resolved_.emplace_back(p->name, it != given.end() ? it->second : p->default_value);
    }
  }

  std::vector<const char*> names;
  std::vector<double> values;
  for (const auto& [n, v] : resolved_) {
    names.push_back(n.c_str());
    values.push_back(v);
  }
  std::vector<double> times, setpoints;
  for (const auto& point : params.pressure_setpoint_schedule.points) {
    times.push_back(point[0]);
    setpoints.push_back(point[1]);
  }
  awdsim_controller_config config{};
  config.sample_time_s = params.sample_time_s;
  config.parameter_count = names.size();
  config.parameter_names = names.data();
  config.parameter_values = values.data();
  config.setpoint_point_count = times.size();
  config.setpoint_time_s = times.data();
  config.setpoint_Pa = setpoints.data();
  error_.fill('\0');
  try {
    instance_ = table_->create(&config, error_.data(), error_.size());
  } catch (...) {
    RefuseKey("controller.parameters",
              label + ": create threw a C++ exception across the C ABI (a plugin must catch)");
  }
  if (instance_ == nullptr) {
    RefuseKey("controller.parameters", label + " refused its parameters: " + Message(error_));
  }
  fault_.reserve(512);
  out_ = InitialCommand();
}

PluginController::~PluginController() {
  if (instance_ != nullptr) table_->destroy(instance_);
}

void PluginController::Fault(const std::string& what) {
  fault_ = "plugin '" + name_ + "': " + what;
}

void PluginController::Reset() {
  fault_.clear();
  out_ = InitialCommand();
  error_[0] = '\0';
  int status = AWDSIM_CONTROLLER_OK;
  try {
    status = table_->reset(instance_, error_.data(), error_.size());
  } catch (...) {
    Fault("reset threw a C++ exception across the C ABI");
    return;
  }
  if (status != AWDSIM_CONTROLLER_OK)
    Fault("reset returned status " + std::to_string(status) + ": " + Message(error_));
}

ValveCommand PluginController::Step(const EcuInputs& in) {
  if (!fault_.empty()) return SafeCommand();
  awdsim_ecu_inputs c_in;
  FillInputs(in, &c_in);
  error_[0] = '\0';
  int status = AWDSIM_CONTROLLER_OK;
  try {
    status = table_->step(instance_, &c_in, &out_, error_.data(), error_.size());
  } catch (...) {
    Fault("step threw a C++ exception across the C ABI");
    return SafeCommand();
  }
  if (status != AWDSIM_CONTROLLER_OK) {
    Fault("step returned status " + std::to_string(status) + ": " + Message(error_));
    return SafeCommand();
  }
  if (!std::isfinite(out_.stiffness_cmd_Pa_s_m3)) {
    Fault("step returned stiffness_cmd_Pa_s_m3 = " + NumberText(out_.stiffness_cmd_Pa_s_m3) +
          " (must be finite)");
    return SafeCommand();
  }
  if (std::isinf(out_.pressure_setpoint_Pa)) {
    Fault("step returned pressure_setpoint_Pa = " + NumberText(out_.pressure_setpoint_Pa) +
          " (must be finite, or NaN for none)");
    return SafeCommand();
  }
  ValveCommand cmd;
  cmd.stiffness_cmd_Pa_s_m3 = out_.stiffness_cmd_Pa_s_m3;
  cmd.pressure_setpoint_Pa = out_.pressure_setpoint_Pa;
  cmd.valve_powered = out_.valve_powered != 0;
  cmd.output_limited = out_.output_limited != 0;
  return cmd;
}

std::unique_ptr<PluginController> LoadPluginController(const std::string& library,
                                                       const ControllerParams& params,
                                                       const PluginParameters& given) {
  const std::string key = "controller.library";
  if (library.empty())
    RefuseKey(key,
              "required key is missing (needed because controller.type is "
              "'plugin'); expected the path of a shared library (.so)");
  std::error_code ec;
  if (!std::filesystem::exists(library, ec)) RefuseKey(key, library + ": no such file");
  if (!std::filesystem::is_regular_file(library, ec))
    RefuseKey(key, library + ": not a regular file");
  // RTLD_LOCAL: the plugin's symbols stay its own, two plugins may define the same names
  void* handle = ::dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = ::dlerror();
    RefuseKey(key, library + ": cannot be loaded as a shared library: " +
                       (why != nullptr ? why : "unknown dlopen error"));
  }
  std::shared_ptr<void> owner(handle, [](void* h) { ::dlclose(h); });
  ::dlerror();  // clear, so that a NULL from dlsym can be told from an error
  void* symbol = ::dlsym(handle, AWDSIM_CONTROLLER_PLUGIN_SYMBOL);
  if (symbol == nullptr) {
    RefuseKey(key, library + ": has no symbol '" AWDSIM_CONTROLLER_PLUGIN_SYMBOL
                             "' (is it an awdsim controller plugin? the entry must be extern \"C\" "
                             "and exported)");
  }
  awdsim_controller_plugin_fn entry = nullptr;
  static_assert(sizeof entry == sizeof symbol);
  std::memcpy(&entry, &symbol, sizeof entry);  // POSIX: object pointer to function pointer
  const awdsim_controller_plugin* table = nullptr;
  try {
    table = entry();
  } catch (...) {
    RefuseKey(key, library + ": " AWDSIM_CONTROLLER_PLUGIN_SYMBOL
                             "() threw a C++ exception across the C ABI");
  }
  if (table == nullptr)
    RefuseKey(key, library + ": " AWDSIM_CONTROLLER_PLUGIN_SYMBOL "() returned NULL");
  return std::make_unique<PluginController>(table, std::move(owner), library, params, given);
}

}  // namespace awdsim
