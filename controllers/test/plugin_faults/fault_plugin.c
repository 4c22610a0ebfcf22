/*
 * Test plugins, one per fault the host must refuse or catch. Built several times, each with
 * one FAULT_* macro (controllers/CMakeLists.txt): a constant-command controller that fails in
 * exactly one way. Without a FAULT_* macro it is healthy (the control case).
 *
 *   FAULT_NO_SYMBOL      exports a differently named entry, not awdsim_controller_plugin_v1
 *   FAULT_NULL_TABLE     the entry returns NULL
 *   FAULT_WRONG_ABI      abi_version = 99
 *   FAULT_NO_STEP        step is NULL
 *   FAULT_CREATE_NULL    create refuses: returns NULL with a message
 *   FAULT_STEP_STATUS    step returns status 7 from t >= kFaultTime_s on
 *   FAULT_STEP_NAN       step commands NaN from t >= kFaultTime_s on
 *   FAULT_STEP_INF       step commands +infinity from t >= kFaultTime_s on
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "controllers/awdsim_controller_abi.h"

/* when the step faults hit, s: a controller sample (a multiple of 10 ms) within every test run */
static const double kFaultTime_s = 0.5;

static const awdsim_controller_parameter kParameters[] = {
    {"stiffness_Pa_s_m3", 1, 1.0e12, "the constant command [Pa s/m^3], > 0"},
    {NULL, 0, 0.0, NULL},
};

typedef struct constant_instance {
  double stiffness_Pa_s_m3;
} constant_instance;

static void* fault_create(const awdsim_controller_config* config, char* error, size_t size) {
  constant_instance* c;
#ifdef FAULT_CREATE_NULL
  (void)config;
  snprintf(error, size, "stiffness_Pa_s_m3 is not to my liking (test plugin refuses)");
  return NULL;
#endif
  if (!(config->parameter_values[0] > 0.0)) {
    snprintf(error, size, "stiffness_Pa_s_m3 = %g must be > 0", config->parameter_values[0]);
    return NULL;
  }
  c = (constant_instance*)malloc(sizeof *c);
  if (c == NULL) return NULL;
  c->stiffness_Pa_s_m3 = config->parameter_values[0];
  return c;
}

static int fault_reset(void* instance, char* error, size_t size) {
  (void)instance;
  (void)error;
  (void)size;
  return AWDSIM_CONTROLLER_OK;
}

static int fault_step(void* instance, const awdsim_ecu_inputs* in, awdsim_valve_command* out,
                      char* error, size_t size) {
  const constant_instance* c = (const constant_instance*)instance;
  (void)error;
  (void)size;
  out->stiffness_cmd_Pa_s_m3 = c->stiffness_Pa_s_m3;
  out->pressure_setpoint_Pa = NAN;
  out->valve_powered = 1;
  out->output_limited = 0;
  if (in->time_s < kFaultTime_s) return AWDSIM_CONTROLLER_OK;
#if defined(FAULT_STEP_STATUS)
  snprintf(error, size, "integrator overflow (test plugin)");
  return 7;
#elif defined(FAULT_STEP_NAN)
  out->stiffness_cmd_Pa_s_m3 = NAN;
#elif defined(FAULT_STEP_INF)
  out->stiffness_cmd_Pa_s_m3 = INFINITY;
#endif
  return AWDSIM_CONTROLLER_OK;
}

static void fault_destroy(void* instance) { free(instance); }

static const awdsim_controller_plugin kPlugin = {
#ifdef FAULT_WRONG_ABI
    99u,
#else
    AWDSIM_CONTROLLER_ABI_VERSION,
#endif
    "constant",    kParameters, fault_create, fault_reset,
#ifdef FAULT_NO_STEP
    NULL,
#else
    fault_step,
#endif
    fault_destroy,
};

#ifdef FAULT_NO_SYMBOL
AWDSIM_CONTROLLER_EXPORT const awdsim_controller_plugin* some_other_entry(void);
AWDSIM_CONTROLLER_EXPORT const awdsim_controller_plugin* some_other_entry(void) { return &kPlugin; }
#else
AWDSIM_CONTROLLER_EXPORT const awdsim_controller_plugin* awdsim_controller_plugin_v1(void);
AWDSIM_CONTROLLER_EXPORT const awdsim_controller_plugin* awdsim_controller_plugin_v1(void) {
#ifdef FAULT_NULL_TABLE
  return NULL;
#else
  return &kPlugin;
#endif
}
#endif
