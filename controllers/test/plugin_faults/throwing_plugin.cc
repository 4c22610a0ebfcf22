// A test plugin written in C++ that breaks the ABI's one hard rule: its step lets a C++
// exception escape (from t >= 0.5 s). The host must catch it at the boundary and treat it as
// a fault, not crash.

#include <cmath>
#include <stdexcept>

#include "controllers/awdsim_controller_abi.h"

namespace {

int instance_token = 0;  // create needs a non-NULL instance; no state is kept

void* Create(const awdsim_controller_config*, char*, size_t) { return &instance_token; }
int Reset(void*, char*, size_t) { return AWDSIM_CONTROLLER_OK; }
int Step(void*, const awdsim_ecu_inputs* in, awdsim_valve_command* out, char*, size_t) {
  out->stiffness_cmd_Pa_s_m3 = 1.0e12;
  out->pressure_setpoint_Pa = NAN;
  out->valve_powered = 1;
  if (in->time_s >= 0.5) throw std::runtime_error("thrown across the C ABI (test plugin)");
  return AWDSIM_CONTROLLER_OK;
}
void Destroy(void*) {}

const awdsim_controller_parameter kParameters[] = {{nullptr, 0, 0.0, nullptr}};
const awdsim_controller_plugin kPlugin = {
    AWDSIM_CONTROLLER_ABI_VERSION, "throwing", kParameters, &Create, &Reset, &Step, &Destroy};

}  // namespace

extern "C" AWDSIM_CONTROLLER_EXPORT const awdsim_controller_plugin* awdsim_controller_plugin_v1(
    void) {
  return &kPlugin;
}
