/*
 * plugin_pi: an awdsim controller plugin in plain C99 — the thesis's discrete PI pressure
 * controller with tracking anti-windup (ch. 5.2), the same equations, in the same order, as
 * the built-in controllers/pi_controller.cc, Euler-discretised at h = sample_time_s:
 *
 *   e(k) = r(k) - y(k)                                  r: set-point, y: measured pressure
 *   I(k) = I(k-1) + K*h/Ti*e(k) + h/Tt*(u(k-1) - v(k-1))
 *   v(k) = K*e(k) + I(k)                                 v: desired stiffness
 *   u(k) = clamp(v(k), delta_min, delta_max)             u: command sent to the valve
 *
 * I(-1) = initial_stiffness_Pa_s_m3 (delta_min if NaN). r(t) is the scenario's
 * controller.pressure_setpoint_schedule, which create receives, held from each breakpoint on.
 * Build it as a shared library against the one header controllers/awdsim_controller_abi.h;
 * see README.md beside this file.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "controllers/awdsim_controller_abi.h"

/* parameter indices: the order of kParameters, which is the order create receives them in */
enum { kGain, kIntegralTime, kTrackingTime, kMin, kMax, kInitial, kParameterCount };

static const awdsim_controller_parameter kParameters[] = {
    {"gain_s_m3", 0, 0.0, "K: stiffness per pressure error [s/m^3], > 0"},
    {"integral_time_s", 0, 0.0, "Ti: integral time [s], > 0"},
    {"tracking_time_s", 1, 0.03, "Tt: anti-windup tracking time [s], > 0 (thesis: 30 ms)"},
    {"stiffness_min_Pa_s_m3", 1, 2.0e11, "lower limit of the command [Pa s/m^3], > 0"},
    {"stiffness_max_Pa_s_m3", 1, 8.0e12, "upper limit of the command [Pa s/m^3], > min"},
    {"initial_stiffness_Pa_s_m3", 1, NAN, "I(-1) [Pa s/m^3]; NaN: stiffness_min"},
    {NULL, 0, 0.0, NULL},
};

/* everything of one run lives here: no globals, so instances may run in parallel threads */
typedef struct pi_instance {
  double h_s;          /* controller period */
  double gain;         /* K */
  double ti_s;         /* Ti */
  double tt_s;         /* Tt */
  double min, max;     /* command limits */
  double initial;      /* I(-1) */
  double integral;     /* I, in stiffness units */
  double last_v;       /* v(k-1) */
  double last_u;       /* u(k-1) */
  size_t points;       /* set-point breakpoints, >= 1 */
  double* time_s;      /* their times, strictly increasing (in the same allocation) */
  double* setpoint_Pa; /* the value held from each on */
} pi_instance;

/* r(t): the value of the last breakpoint with time <= t; before the first, the first value */
static double setpoint_at(const pi_instance* pi, double t_s) {
  size_t i = 0;
  while (i + 1 < pi->points && pi->time_s[i + 1] <= t_s) ++i;
  return pi->setpoint_Pa[i];
}

static void* pi_create(const awdsim_controller_config* config, char* error, size_t error_size) {
  double value[kParameterCount];
  size_t i;
  pi_instance* pi;
  if (config->parameter_count != kParameterCount) {
    snprintf(error, error_size, "expected %d parameters, got %zu", kParameterCount,
             config->parameter_count);
    return NULL;
  }
  /* the host passes them in the table's order */
  for (i = 0; i < kParameterCount; ++i) value[i] = config->parameter_values[i];
  if (!(value[kGain] > 0.0) || !isfinite(value[kGain])) {
    snprintf(error, error_size, "gain_s_m3 = %g must be a finite number > 0", value[kGain]);
    return NULL;
  }
  if (!(value[kIntegralTime] > 0.0) || !isfinite(value[kIntegralTime])) {
    snprintf(error, error_size, "integral_time_s = %g must be > 0", value[kIntegralTime]);
    return NULL;
  }
  if (!(value[kTrackingTime] > 0.0) || !isfinite(value[kTrackingTime])) {
    snprintf(error, error_size, "tracking_time_s = %g must be > 0", value[kTrackingTime]);
    return NULL;
  }
  if (!(value[kMin] > 0.0) || !(value[kMax] > value[kMin]) || !isfinite(value[kMax])) {
    snprintf(error, error_size,
             "need 0 < stiffness_min_Pa_s_m3 (%g) < stiffness_max_Pa_s_m3 (%g), finite",
             value[kMin], value[kMax]);
    return NULL;
  }
  if (config->setpoint_point_count == 0) {
    snprintf(error, error_size, "needs a set-point: give controller.pressure_setpoint_schedule");
    return NULL;
  }
  /* one allocation: the instance, then the breakpoint times and values */
  pi = (pi_instance*)calloc(1, sizeof *pi + 2 * config->setpoint_point_count * sizeof(double));
  if (pi == NULL) {
    snprintf(error, error_size, "out of memory");
    return NULL;
  }
  pi->h_s = config->sample_time_s;
  pi->gain = value[kGain];
  pi->ti_s = value[kIntegralTime];
  pi->tt_s = value[kTrackingTime];
  pi->min = value[kMin];
  pi->max = value[kMax];
  pi->initial = isnan(value[kInitial]) ? value[kMin] : value[kInitial];
  pi->points = config->setpoint_point_count;
  pi->time_s = (double*)(pi + 1);
  pi->setpoint_Pa = pi->time_s + pi->points;
  for (i = 0; i < pi->points; ++i) {
    pi->time_s[i] = config->setpoint_time_s[i];
    pi->setpoint_Pa[i] = config->setpoint_Pa[i];
  }
  return pi;
}

static int pi_reset(void* instance, char* error, size_t error_size) {
  pi_instance* pi = (pi_instance*)instance;
  (void)error;
  (void)error_size;
  pi->integral = pi->initial;
  /* no tracking correction before the first sample */
  pi->last_v = 0.0;
  pi->last_u = 0.0;
  return AWDSIM_CONTROLLER_OK;
}

static int pi_step(void* instance, const awdsim_ecu_inputs* in, awdsim_valve_command* out,
                   char* error, size_t error_size) {
  pi_instance* pi = (pi_instance*)instance;
  const double h = pi->h_s;
  const double r = setpoint_at(pi, in->time_s);
  double e, v, u;
  (void)error;
  (void)error_size;
  e = r - in->pressure_measured_Pa;
  /* integral with the current error (thesis: the sum runs to i = k) and tracking to k - 1 */
  pi->integral += pi->gain * h / pi->ti_s * e + h / pi->tt_s * (pi->last_u - pi->last_v);
  v = pi->gain * e + pi->integral;
  u = v < pi->min ? pi->min : (pi->max < v ? pi->max : v);
  pi->last_v = v;
  pi->last_u = u;
  out->stiffness_cmd_Pa_s_m3 = u;
  out->pressure_setpoint_Pa = r;
  out->valve_powered = 1;
  out->output_limited = u != v;
  return AWDSIM_CONTROLLER_OK;
}

static void pi_destroy(void* instance) { free(instance); }

static const awdsim_controller_plugin kPlugin = {
    AWDSIM_CONTROLLER_ABI_VERSION,
    "plugin_pi",
    kParameters,
    pi_create,
    pi_reset,
    pi_step,
    pi_destroy,
};

AWDSIM_CONTROLLER_EXPORT const awdsim_controller_plugin* awdsim_controller_plugin_v1(void) {
  return &kPlugin;
}
