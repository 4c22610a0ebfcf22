/// @file
/// The project's PI pressure controller (controllers/pi_controller.cc, thesis ch. 5.2) packaged
/// as an FMI 2.0 Co-Simulation FMU: the FMU awdsim's importer is tested with. It links the same
/// PiController the built-in `controller.type: pi` runs, so the two give identical commands.
///
/// Variables (value references; modelDescription.xml.in lists them with their start values):
///   inputs      0 pressure_measured_Pa   y: the ECU's pressure reading
///               1 pressure_setpoint_Pa   r: the set-point to track
///   outputs     2 stiffness_cmd_Pa_s_m3  u: the valve command
///               3 output_limited         (Boolean) the command was clipped to [min, max]
///   parameters 10 gain_s_m3 (K, required), 11 integral_time_s (Ti, required),
///              12 tracking_time_s (Tt), 13 stiffness_min_Pa_s_m3, 14 stiffness_max_Pa_s_m3,
///              15 initial_stiffness_Pa_s_m3 (NaN: stiffness_min)
///
/// fmi2DoStep(t, h) samples the inputs set before it (their values at t), runs one PI period of
/// length h and leaves u(k) in the outputs: the command for [t, t + h). The first step fixes h;
/// a later step of another size is refused (canHandleVariableCommunicationStepSize = false).
///
/// Built with AWDSIM_PI_FMU_TEST_FAULTS it also has parameters 20 fault_mode (Integer: 0 none,
/// 1 fmi2DoStep returns fmi2Error, 2 the output becomes NaN) and 21 fault_time_s (from then
/// on), for the importer's tests; with AWDSIM_PI_FMU_OMIT_DO_STEP it lacks fmi2DoStep.

#include <cmath>
#include <cstdio>
#include <cstring>
#include <new>
#include <optional>
#include <string>
#include <type_traits>

#include "controllers/fmu/fmi2.h"
#include "controllers/pi_controller.h"

#ifndef AWDSIM_PI_FMU_GUID
#error "AWDSIM_PI_FMU_GUID must be defined by the build (the guid of modelDescription.xml)"
#endif

namespace {

enum ValueReference : fmi2ValueReference {
  kPressureMeasured = 0,
  kPressureSetpoint = 1,
  kStiffnessCmd = 2,
  kOutputLimited = 3,
  kGain = 10,
  kIntegralTime = 11,
  kTrackingTime = 12,
  kStiffnessMin = 13,
  kStiffnessMax = 14,
  kInitialStiffness = 15,
  kFaultMode = 20,
  kFaultTime = 21,
};

struct Instance {
  fmi2CallbackFunctions callbacks{};
  std::string name;
  // parameters (start values of modelDescription.xml.in)
  double gain_s_m3{NAN};
  double integral_time_s{NAN};
  double tracking_time_s{0.03};
  double stiffness_min_Pa_s_m3{2.0e11};
  double stiffness_max_Pa_s_m3{8.0e12};
  double initial_stiffness_Pa_s_m3{NAN};
  int fault_mode{0};
  double fault_time_s{0.0};
  // inputs and outputs
  double pressure_measured_Pa{0.0};
  double pressure_setpoint_Pa{0.0};
  double stiffness_cmd_Pa_s_m3{0.0};
  bool output_limited{false};
  // the controller, made at the first step (it needs h)
  awdsim::ControllerParams params;
  std::optional<awdsim::PiController> pi;
  bool initialised{false};
};

void Log(Instance* c, fmi2Status status, const char* category, const std::string& message) {
  if (c->callbacks.logger != nullptr) {
    c->callbacks.logger(c->callbacks.componentEnvironment, c->name.c_str(), status, category, "%s",
                        message.c_str());
  }
}

fmi2Status Error(Instance* c, const std::string& message) {
  Log(c, fmi2Error, "logStatusError", message);
  return fmi2Error;
}

std::string Text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// the parameters a PiController needs must be usable; else the error is logged
fmi2Status CheckParameters(Instance* c) {
  if (!(c->gain_s_m3 > 0.0)) return Error(c, "gain_s_m3 = " + Text(c->gain_s_m3) + " must be > 0");
  if (!(c->integral_time_s > 0.0)) {
    return Error(c, "integral_time_s = " + Text(c->integral_time_s) + " must be > 0");
  }
  if (!(c->tracking_time_s > 0.0)) {
    return Error(c, "tracking_time_s = " + Text(c->tracking_time_s) + " must be > 0");
  }
  if (!(c->stiffness_min_Pa_s_m3 > 0.0) || !(c->stiffness_max_Pa_s_m3 > c->stiffness_min_Pa_s_m3)) {
    return Error(c, "need 0 < stiffness_min_Pa_s_m3 < stiffness_max_Pa_s_m3, got " +
                        Text(c->stiffness_min_Pa_s_m3) + ", " + Text(c->stiffness_max_Pa_s_m3));
  }
  return fmi2OK;
}

double* RealAt(Instance* c, fmi2ValueReference vr) {
  switch (vr) {
    case kPressureMeasured:
      return &c->pressure_measured_Pa;
    case kPressureSetpoint:
      return &c->pressure_setpoint_Pa;
    case kStiffnessCmd:
      return &c->stiffness_cmd_Pa_s_m3;
    case kGain:
      return &c->gain_s_m3;
    case kIntegralTime:
      return &c->integral_time_s;
    case kTrackingTime:
      return &c->tracking_time_s;
    case kStiffnessMin:
      return &c->stiffness_min_Pa_s_m3;
    case kStiffnessMax:
      return &c->stiffness_max_Pa_s_m3;
    case kInitialStiffness:
      return &c->initial_stiffness_Pa_s_m3;
#ifdef AWDSIM_PI_FMU_TEST_FAULTS
    case kFaultTime:
      return &c->fault_time_s;
#endif
    default:
      return nullptr;
  }
}

bool IsParameter(fmi2ValueReference vr) { return vr >= kGain; }

void ResetToStart(Instance* c) {
  const fmi2CallbackFunctions callbacks = c->callbacks;
  const std::string name = c->name;
  c->~Instance();
  new (c) Instance();
  c->callbacks = callbacks;
  c->name = name;
}

}  // namespace

// the exported functions must have exactly the standard's types
#define AWDSIM_FMI2_EXPORT extern "C" __attribute__((visibility("default")))

AWDSIM_FMI2_EXPORT const char* fmi2GetTypesPlatform(void) { return AWDSIM_FMI2_TYPES_PLATFORM; }
AWDSIM_FMI2_EXPORT const char* fmi2GetVersion(void) { return AWDSIM_FMI2_VERSION; }

AWDSIM_FMI2_EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component, fmi2Boolean, size_t,
                                                  const fmi2String[]) {
  return fmi2OK;
}

AWDSIM_FMI2_EXPORT fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType,
                                                 fmi2String fmuGUID, fmi2String,
                                                 const fmi2CallbackFunctions* functions,
                                                 fmi2Boolean, fmi2Boolean) {
  if (functions == nullptr) return nullptr;
  Instance probe;
  probe.callbacks = *functions;
  probe.name = instanceName != nullptr ? instanceName : "";
  if (fmuType != fmi2CoSimulation) {
    Log(&probe, fmi2Error, "logStatusError", "this FMU supports Co-Simulation only");
    return nullptr;
  }
  if (fmuGUID == nullptr || std::strcmp(fmuGUID, AWDSIM_PI_FMU_GUID) != 0) {
    Log(&probe, fmi2Error, "logStatusError",
        std::string("GUID mismatch: modelDescription.xml says ") + (fmuGUID ? fmuGUID : "(null)") +
            ", this binary is " AWDSIM_PI_FMU_GUID);
    return nullptr;
  }
  Instance* c = new (std::nothrow) Instance(std::move(probe));
  return c;
}

AWDSIM_FMI2_EXPORT void fmi2FreeInstance(fmi2Component c) { delete static_cast<Instance*>(c); }

AWDSIM_FMI2_EXPORT fmi2Status fmi2SetupExperiment(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real,
                                                  fmi2Boolean, fmi2Real) {
  return fmi2OK;
}

AWDSIM_FMI2_EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component) { return fmi2OK; }

AWDSIM_FMI2_EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component component) {
  Instance* c = static_cast<Instance*>(component);
  const fmi2Status status = CheckParameters(c);
  if (status != fmi2OK) return status;
  // the controller's parameters; the schedules it does not use stay empty (no allocation
  // when it is made at the first step)
  awdsim::ControllerParams& p = c->params;
  p.type = "pi";
  p.gain_s_m3 = c->gain_s_m3;
  p.integral_time_s = c->integral_time_s;
  p.tracking_time_s = c->tracking_time_s;
  p.stiffness_min_Pa_s_m3 = c->stiffness_min_Pa_s_m3;
  p.stiffness_max_Pa_s_m3 = c->stiffness_max_Pa_s_m3;
  p.initial_stiffness_Pa_s_m3 = c->initial_stiffness_Pa_s_m3;
  p.schedule_slip_speeds_rad_s.clear();
  p.schedule_stiffnesses_Pa_s_m3.clear();
  p.sample_time_s = NAN;
  c->pi.reset();
  c->initialised = true;
  return fmi2OK;
}

AWDSIM_FMI2_EXPORT fmi2Status fmi2Terminate(fmi2Component) { return fmi2OK; }

AWDSIM_FMI2_EXPORT fmi2Status fmi2Reset(fmi2Component component) {
  ResetToStart(static_cast<Instance*>(component));
  return fmi2OK;
}

AWDSIM_FMI2_EXPORT fmi2Status fmi2GetReal(fmi2Component component, const fmi2ValueReference vr[],
                                          size_t nvr, fmi2Real value[]) {
  Instance* c = static_cast<Instance*>(component);
  for (size_t i = 0; i < nvr; ++i) {
    const double* v = RealAt(c, vr[i]);
    if (v == nullptr) return Error(c, "fmi2GetReal: no Real variable " + std::to_string(vr[i]));
    value[i] = *v;
  }
  return fmi2OK;
}

AWDSIM_FMI2_EXPORT fmi2Status fmi2SetReal(fmi2Component component, const fmi2ValueReference vr[],
                                          size_t nvr, const fmi2Real value[]) {
  Instance* c = static_cast<Instance*>(component);
  for (size_t i = 0; i < nvr; ++i) {
    double* v = RealAt(c, vr[i]);
    if (v == nullptr || vr[i] == kStiffnessCmd) {
      return Error(c, "fmi2SetReal: no settable Real variable " + std::to_string(vr[i]));
    }
    if (IsParameter(vr[i]) && c->initialised) {
      return Error(
          c, "fmi2SetReal: parameter " + std::to_string(vr[i]) + " is fixed after initialisation");
    }
    *v = value[i];
  }
  return fmi2OK;
}

AWDSIM_FMI2_EXPORT fmi2Status fmi2GetInteger(fmi2Component component, const fmi2ValueReference vr[],
                                             size_t nvr, fmi2Integer value[]) {
  Instance* c = static_cast<Instance*>(component);
  for (size_t i = 0; i < nvr; ++i) {
#ifdef AWDSIM_PI_FMU_TEST_FAULTS
    if (vr[i] == kFaultMode) {
      value[i] = c->fault_mode;
      continue;
    }
#else
    (void)value;
#endif
    return Error(c, "fmi2GetInteger: no Integer variable " + std::to_string(vr[i]));
  }
  return fmi2OK;
}

AWDSIM_FMI2_EXPORT fmi2Status fmi2SetInteger(fmi2Component component, const fmi2ValueReference vr[],
                                             size_t nvr, const fmi2Integer value[]) {
  Instance* c = static_cast<Instance*>(component);
  for (size_t i = 0; i < nvr; ++i) {
#ifdef AWDSIM_PI_FMU_TEST_FAULTS
    if (vr[i] == kFaultMode && !c->initialised) {
      c->fault_mode = value[i];
      continue;
    }
#else
    (void)value;
#endif
    return Error(c, "fmi2SetInteger: no settable Integer variable " + std::to_string(vr[i]));
  }
  return fmi2OK;
}

AWDSIM_FMI2_EXPORT fmi2Status fmi2GetBoolean(fmi2Component component, const fmi2ValueReference vr[],
                                             size_t nvr, fmi2Boolean value[]) {
  Instance* c = static_cast<Instance*>(component);
  for (size_t i = 0; i < nvr; ++i) {
    if (vr[i] != kOutputLimited) {
      return Error(c, "fmi2GetBoolean: no Boolean variable " + std::to_string(vr[i]));
    }
    value[i] = c->output_limited ? fmi2True : fmi2False;
  }
  return fmi2OK;
}

AWDSIM_FMI2_EXPORT fmi2Status fmi2SetBoolean(fmi2Component component, const fmi2ValueReference vr[],
                                             size_t nvr, const fmi2Boolean[]) {
  Instance* c = static_cast<Instance*>(component);
  if (nvr == 0) return fmi2OK;
  return Error(c, "fmi2SetBoolean: no settable Boolean variable " + std::to_string(vr[0]));
}

#ifndef AWDSIM_PI_FMU_OMIT_DO_STEP
AWDSIM_FMI2_EXPORT fmi2Status fmi2DoStep(fmi2Component component,
                                         fmi2Real currentCommunicationPoint,
                                         fmi2Real communicationStepSize, fmi2Boolean) {
  Instance* c = static_cast<Instance*>(component);
  if (!c->initialised) return Error(c, "fmi2DoStep before initialisation");
  if (!(communicationStepSize > 0.0)) {
    return Error(c, "communication step " + Text(communicationStepSize) + " must be > 0");
  }
  if (!c->pi) {
    c->params.sample_time_s = communicationStepSize;
    c->pi.emplace(c->params);
  } else if (communicationStepSize != c->params.sample_time_s) {
    return Error(c, "communication step changed from " + Text(c->params.sample_time_s) + " to " +
                        Text(communicationStepSize) + " s; this FMU runs at a fixed step");
  }
#ifdef AWDSIM_PI_FMU_TEST_FAULTS
  if (c->fault_mode == 1 && currentCommunicationPoint >= c->fault_time_s) {
    return Error(c, "test fault: step refused at t = " + Text(currentCommunicationPoint));
  }
#endif
  awdsim::EcuInputs in;
  in.time_s = currentCommunicationPoint;
  in.pressure_measured_Pa = c->pressure_measured_Pa;
  const awdsim::ValveCommand out = c->pi->StepOnSetpoint(c->pressure_setpoint_Pa, in);
  c->stiffness_cmd_Pa_s_m3 = out.stiffness_cmd_Pa_s_m3;
  c->output_limited = out.output_limited;
#ifdef AWDSIM_PI_FMU_TEST_FAULTS
  if (c->fault_mode == 2 && currentCommunicationPoint >= c->fault_time_s) {
    c->stiffness_cmd_Pa_s_m3 = NAN;
  }
#endif
  return fmi2OK;
}
static_assert(std::is_same_v<decltype(&fmi2DoStep), fmi2DoStepTYPE*>);
#endif

static_assert(std::is_same_v<decltype(&fmi2GetTypesPlatform), fmi2GetTypesPlatformTYPE*>);
static_assert(std::is_same_v<decltype(&fmi2GetVersion), fmi2GetVersionTYPE*>);
static_assert(std::is_same_v<decltype(&fmi2SetDebugLogging), fmi2SetDebugLoggingTYPE*>);
static_assert(std::is_same_v<decltype(&fmi2Instantiate), fmi2InstantiateTYPE*>);
static_assert(std::is_same_v<decltype(&fmi2FreeInstance), fmi2FreeInstanceTYPE*>);
static_assert(std::is_same_v<decltype(&fmi2SetupExperiment), fmi2SetupExperimentTYPE*>);
static_assert(
    std::is_same_v<decltype(&fmi2EnterInitializationMode), fmi2EnterInitializationModeTYPE*>);
static_assert(
    std::is_same_v<decltype(&fmi2ExitInitializationMode), fmi2ExitInitializationModeTYPE*>);
static_assert(std::is_same_v<decltype(&fmi2Terminate), fmi2TerminateTYPE*>);
static_assert(std::is_same_v<decltype(&fmi2Reset), fmi2ResetTYPE*>);
static_assert(std::is_same_v<decltype(&fmi2GetReal), fmi2GetRealTYPE*>);
static_assert(std::is_same_v<decltype(&fmi2SetReal), fmi2SetRealTYPE*>);
static_assert(std::is_same_v<decltype(&fmi2GetInteger), fmi2GetIntegerTYPE*>);
static_assert(std::is_same_v<decltype(&fmi2SetInteger), fmi2SetIntegerTYPE*>);
static_assert(std::is_same_v<decltype(&fmi2GetBoolean), fmi2GetBooleanTYPE*>);
static_assert(std::is_same_v<decltype(&fmi2SetBoolean), fmi2SetBooleanTYPE*>);
