#pragma once
/// @file
/// FmuController: a valve controller packaged as an FMI 2.0 Co-Simulation FMU
/// (`controller.type: fmu`). The FMU is unpacked into a private temporary folder, its
/// modelDescription.xml read, its linux64 binary loaded and one instance created.
///
/// Wiring. Every FMU input is connected to an ECU input signal, and FMU outputs to the
/// ECU's outputs, by name (an FMU variable named exactly like the signal) or through
/// `controller.fmu_map` (FMU variable -> signal; it overrides the name). Every input must be
/// connected; the output stiffness_cmd_Pa_s_m3 must exist, the others are optional. Besides
/// what the ECU measures, the input `pressure_setpoint_Pa` offers the set-point a built-in
/// closed loop tracks: controller.pressure_setpoint_schedule at the ECU clock, or the car's
/// torque-share set-point (controller.setpoint_source: torque_share). Real, Integer and Boolean
/// variables connect to any signal: a Boolean is 1 or 0, an Integer input gets the signal rounded
/// to the nearest integer, any nonzero output is true.
///
/// Life cycle (FMI 2.0 ch. 4.2.4). Construction: fmi2Instantiate, fmi2SetupExperiment
/// (start time 0, no stop time), the parameters from `controller.parameters` set,
/// fmi2EnterInitializationMode, fmi2ExitInitializationMode. Step(in) at t_k: the inputs set,
/// fmi2DoStep(t_k, h = sample_time_s), the outputs read and returned, held by the master over
/// [t_k, t_k + h) — the same timing as a built-in controller, whose command at t_k is computed
/// from the inputs at t_k. Reset: fmi2Reset and the initialisation again. Destruction:
/// fmi2Terminate, fmi2FreeInstance, dlclose, the folder removed.
///
/// Errors. A bad FMU or wiring throws InputError (see fmu_error.h). In Step, a call that
/// returns fmi2Error or fmi2Fatal (or fmi2Discard / fmi2Pending from fmi2DoStep), and a
/// non-finite output, are a fault naming the function, the time and the last message the FMU
/// logged: latched in fault_message() for the master (sim/coupling_ecu.h: safe valve, event,
/// controller.on_fault). Reset failing throws FmuFault (a SimulationError). Step allocates
/// nothing on the host side unless it records a fault (the FMU's own code may).

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common/input_error.h"
#include "common/named_values.h"
#include "common/schedule.h"
#include "controllers/controller.h"
#include "controllers/fmu/fmi2.h"

namespace awdsim {

namespace fmu {
class UnpackedFmu;
class FmuLibrary;
struct ModelDescription;
}  // namespace fmu

/// A failed FMU call or a non-finite FMU output during a run.
class FmuFault : public SimulationError {
 public:
  using SimulationError::SimulationError;
};

/// What the importer needs: the scenario's controller keys for an FMU.
struct FmuControllerConfig {
  std::string fmu_path;  ///< controller.fmu: the .fmu file
  /// controller.fmu_map: FMU variable name -> ECU signal name, in file order
  NameMap fmu_map;
  /// controller.parameters: FMU parameter name -> value, in file order
  NumberMap parameters;
  double sample_time_s{0.01};  ///< h: the communication step
  /// feeds the input signal pressure_setpoint_Pa at the ECU clock, unless `setpoint` is set;
  /// one of them is required if an FMU input reads it
  Schedule pressure_setpoint_schedule;
  /// the set-point from what the ECU sees (the factory passes the car's torque-share set-point,
  /// controllers/setpoint.h); called once per step, must not allocate
  std::function<double(const EcuInputs&)> setpoint;
};

/// The scenario's controller keys for type fmu: controller.fmu, fmu_map, parameters,
/// sample_time_s and pressure_setpoint_schedule.
FmuControllerConfig FmuConfigFrom(const ControllerParams& params);

/// The input that carries controller.pressure_setpoint_schedule to an FMU.
inline constexpr const char* kSetpointInputName = "pressure_setpoint_Pa";

/// The signals an FMU can be wired to: inputs are the ECU's (controllers/ecu_signals.h, in its
/// order) and then kSetpointInputName; outputs are the ECU's outputs.
const std::vector<std::string>& FmuInputSignalNames();
const std::vector<std::string>& FmuOutputSignalNames();

class FmuController final : public Controller {
 public:
  /// Loads and initialises the FMU; throws InputError for a bad FMU or wiring, FmuFault if
  /// its initialisation fails.
  explicit FmuController(const FmuControllerConfig& config);
  ~FmuController() override;
  FmuController(const FmuController&) = delete;
  FmuController& operator=(const FmuController&) = delete;

  void Reset() override;
  /// One period; a fault (see the file comment) is latched: fault_message() tells it, the
  /// command is the safe one (valve unpowered, the spring opens the needle) and the FMU is not
  /// stepped again until Reset.
  ValveCommand Step(const EcuInputs& in) override;
  std::string_view fault_message() const override { return fault_; }

  /// The folder the FMU was unpacked into (removed by the destructor).
  std::string unpacked_folder() const;

 private:
  struct Binding {
    fmi2ValueReference vr;
    int signal;  // index into FmuInputSignalNames() / FmuOutputSignalNames()
  };
  // one list per FMI type, with the buffers its Set/Get call uses
  struct RealPort {
    std::vector<Binding> bindings;
    std::vector<fmi2ValueReference> vrs;
    std::vector<fmi2Real> values;
  };
  struct IntegerPort {
    std::vector<Binding> bindings;
    std::vector<fmi2ValueReference> vrs;
    std::vector<fmi2Integer> values;
  };
  struct BooleanPort {
    std::vector<Binding> bindings;
    std::vector<fmi2ValueReference> vrs;
    std::vector<fmi2Boolean> values;
  };

  ValveCommand StepOrThrow(const EcuInputs& in);
  void Wire(const fmu::ModelDescription& md, const FmuControllerConfig& config);
  void PrepareParameters(const fmu::ModelDescription& md, const FmuControllerConfig& config);
  void Initialise();
  void Check(fmi2Status status, const char* function, double time_s, bool in_step = false);
  static void Logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                     fmi2String category, fmi2String message, ...);

  std::string fmu_path_;
  double sample_time_s_;
  Schedule setpoint_schedule_;
  std::function<double(const EcuInputs&)> setpoint_;
  bool reads_setpoint_{false};
  std::unique_ptr<fmu::UnpackedFmu> unpacked_;
  std::unique_ptr<fmu::FmuLibrary> library_;
  std::string guid_;
  std::string instance_name_;
  std::string resource_uri_;
  fmi2CallbackFunctions callbacks_{};
  fmi2Component instance_{nullptr};
  bool initialised_{false};
  bool failed_{false};  // fmi2Error/fmi2Fatal seen: only fmi2Reset or fmi2FreeInstance now
  bool fatal_{false};
  RealPort real_in_, real_out_, real_par_;
  IntegerPort int_in_, int_out_, int_par_;
  BooleanPort bool_in_, bool_out_, bool_par_;
  std::vector<std::string> output_variable_;  // per output signal: the FMU variable, or ""
  char last_message_[512]{};
  std::string fault_;  // the latched fault of a step, empty while healthy
};

}  // namespace awdsim
