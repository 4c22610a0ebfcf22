#include "controllers/pi_controller.h"

#include <algorithm>
#include <cmath>

#include "controllers/setpoint.h"

namespace awdsim {

PiController::PiController(const ControllerParams& params) : params_(params) { Reset(); }

void PiController::Reset() {
  integral_ = std::isnan(params_.initial_stiffness_Pa_s_m3) ? params_.stiffness_min_Pa_s_m3
                                                            : params_.initial_stiffness_Pa_s_m3;
  // no tracking correction before the first sample
  last_v_ = 0.0;
  last_u_ = 0.0;
}

ValveCommand PiController::Step(const EcuInputs& in) {
  return StepOnSetpoint(PressureSetpoint_Pa(params_, in), in);
}

ValveCommand PiController::StepOnSetpoint(double setpoint_Pa, const EcuInputs& in) {
  const double h = params_.sample_time_s;
  const double r = setpoint_Pa;
  const double e = r - in.pressure_measured_Pa;
  // integral with the current error (thesis: the sum runs to i = k) and tracking to k − 1
  integral_ += params_.gain_s_m3 * h / params_.integral_time_s * e +
               h / params_.tracking_time_s * (last_u_ - last_v_);
  const double v = params_.gain_s_m3 * e + integral_;
  const double u = std::clamp(v, params_.stiffness_min_Pa_s_m3, params_.stiffness_max_Pa_s_m3);
  last_v_ = v;
  last_u_ = u;
  ValveCommand out;
  out.stiffness_cmd_Pa_s_m3 = u;
  out.pressure_setpoint_Pa = r;
  out.output_limited = u != v;
  return out;
}

}  // namespace awdsim
