#pragma once
/// @file
/// PluginController: the host side of the controller plugin ABI
/// (controllers/awdsim_controller_abi.h). A C++ Controller that drives any ABI table — one
/// dlopen'd from a shared library (LoadPluginController, `controller.type: plugin`) or a
/// built-in's adapter table (controllers/builtin_adapter.h) — so every controller reaches the
/// co-simulation master through the same Controller interface.
///
/// Per step: the EcuInputs are copied into the C struct, the plugin's step runs on the previous
/// command, and the C command is copied back. A fault — a non-zero status
/// from reset or step, a C++ exception escaping the table, a stiffness command that is NaN or
/// infinite, an infinite set-point — is latched: fault_message() tells it, the plugin is not
/// called again, and Step returns the safe command (valve unpowered, the spring opens the
/// needle). What to do with the run is the master's decision (controller.on_fault, see
/// sim/coupling_ecu.h). Step allocates only when it records a fault.

#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common/named_values.h"
#include "controllers/awdsim_controller_abi.h"
#include "controllers/controller.h"

namespace awdsim {

/// controller.parameters as the scenario gives them: name and value, in file order.
using PluginParameters = NumberMap;

class PluginController final : public Controller {
 public:
  /// Checks the table (ABI version first, then that every function is there), matches `given`
  /// against the table's parameter list and creates the instance. `library` keeps the shared
  /// library loaded while the instance lives (nullptr for a table in this program); `origin`
  /// names where the table came from in messages (the library's path). Throws InputError:
  /// key controller.library for a bad table, controller.parameters.NAME for an unknown name or a
  /// missing required one, controller.parameters when create refuses them (with its message).
  PluginController(const awdsim_controller_plugin* table, std::shared_ptr<void> library,
                   std::string origin, const ControllerParams& params,
                   const PluginParameters& given);
  ~PluginController() override;
  PluginController(const PluginController&) = delete;
  PluginController& operator=(const PluginController&) = delete;

  void Reset() override;
  ValveCommand Step(const EcuInputs& in) override;
  std::string_view fault_message() const override { return fault_; }

  /// The plugin's own name (its table's `name`).
  const std::string& name() const { return name_; }
  /// The parameter values create was given, in the table's order (defaults filled in).
  const PluginParameters& resolved_parameters() const { return resolved_; }

 private:
  void Fault(const std::string& what);

  const awdsim_controller_plugin* table_;
  std::shared_ptr<void> library_;  // declared before instance_: destroyed after it
  std::string origin_;
  std::string name_;
  PluginParameters resolved_;
  void* instance_{nullptr};
  awdsim_valve_command out_{};
  std::array<char, AWDSIM_CONTROLLER_ERROR_SIZE> error_{};
  std::string fault_;
};

/// `controller.type: plugin`: dlopen(library, RTLD_NOW | RTLD_LOCAL), look up
/// AWDSIM_CONTROLLER_PLUGIN_SYMBOL, call it for the table and build a PluginController on it.
/// Throws InputError naming controller.library: a file that is missing or not a shared object
/// (with dlerror's text), a missing symbol, an entry returning NULL, a wrong ABI version; and
/// the parameter errors of the constructor. The library is closed when the controller is
/// destroyed.
std::unique_ptr<PluginController> LoadPluginController(const std::string& library,
                                                       const ControllerParams& params,
                                                       const PluginParameters& given);

}  // namespace awdsim
