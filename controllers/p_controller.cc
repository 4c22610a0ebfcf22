#include "controllers/p_controller.h"

#include <algorithm>

#include "controllers/setpoint.h"

namespace awdsim {

ValveCommand PController::Step(const EcuInputs& in) {
  const double r = PressureSetpoint_Pa(params_, in);
  const double e = r - in.pressure_measured_Pa;
  const double v = params_.p_bias_Pa_s_m3 + params_.gain_s_m3 * e;  // δ0 + K·e
  const double u = std::clamp(v, params_.stiffness_min_Pa_s_m3, params_.stiffness_max_Pa_s_m3);
  ValveCommand out;
  out.stiffness_cmd_Pa_s_m3 = u;
  out.pressure_setpoint_Pa = r;
  out.output_limited = u != v;
  return out;
}

}  // namespace awdsim
