#include "controllers/open_loop_controller.h"

#include <cmath>

namespace awdsim {

OpenLoopController::OpenLoopController(const ControllerParams& params) : params_(params) {}

ValveCommand OpenLoopController::Step(const EcuInputs& in) {
  ValveCommand out;
  out.stiffness_cmd_Pa_s_m3 = params_.stiffness_schedule.ValueAt(in.time_s);
  out.pressure_setpoint_Pa = params_.pressure_setpoint_schedule.empty()
                                 ? NAN
                                 : params_.pressure_setpoint_schedule.ValueAt(in.time_s);
  return out;
}

}  // namespace awdsim
