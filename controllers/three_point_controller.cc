#include "controllers/three_point_controller.h"

#include <algorithm>
#include <cmath>

#include "controllers/setpoint.h"

namespace awdsim {

ThreePointController::ThreePointController(const ControllerParams& params) : params_(params) {
  Reset();
}

void ThreePointController::Reset() {
  command_ = std::isnan(params_.initial_stiffness_Pa_s_m3) ? params_.stiffness_min_Pa_s_m3
                                                           : params_.initial_stiffness_Pa_s_m3;
}

ValveCommand ThreePointController::Step(const EcuInputs& in) {
  const double r = PressureSetpoint_Pa(params_, in);
  const double e = r - in.pressure_measured_Pa;
  const double step = params_.three_point_rate_Pa_s_m3_s * params_.sample_time_s;
  // outside the band move one step toward the set-point, inside hold
  double v = command_;
  if (e > params_.three_point_dead_band_Pa) v += step;
  if (e < -params_.three_point_dead_band_Pa) v -= step;
  const double u = std::clamp(v, params_.stiffness_min_Pa_s_m3, params_.stiffness_max_Pa_s_m3);
  command_ = u;
  ValveCommand out;
  out.stiffness_cmd_Pa_s_m3 = u;
  out.pressure_setpoint_Pa = r;
  out.output_limited = u != v;
  return out;
}

}  // namespace awdsim
