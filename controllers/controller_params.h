#pragma once
/// @file
/// Parameters of the ECU-side valve controllers (thesis ch. 5). Plain data, fixed after load.

#include <cmath>
#include <string>

#include "common/schedule.h"

namespace awdsim {

struct ControllerParams {
  std::string type{"open_loop"};  ///< open_loop | pi
  double sample_time_s{0.01};     ///< h: controller period (thesis: 10 ms), > 0
  /// open loop: commanded stiffness over time, [time_s, stiffness_Pa_s_m3]
  Schedule stiffness_schedule;
  /// closed loop: pressure set-point over time, [time_s, pressure_Pa]
  Schedule pressure_setpoint_schedule;
  double gain_s_m3{NAN};                 ///< K: PI gain, stiffness per pressure error, > 0
  double integral_time_s{NAN};           ///< Ti: PI integral time, > 0
  double tracking_time_s{0.03};          ///< Tt: anti-windup tracking time (thesis: 30 ms), > 0
  double stiffness_min_Pa_s_m3{2.0e11};  ///< software lower limit of the command, > 0
  double stiffness_max_Pa_s_m3{8.0e12};  ///< software upper limit of the command, > min
  /// PI integrator's initial value (the first command at zero error); NaN: stiffness_min
  double initial_stiffness_Pa_s_m3{NAN};
};

}  // namespace awdsim
