#pragma once
/// @file
/// DifferentialPump: the cam-driven piston pump between the input and output shafts
/// (thesis ch. 3.1, fig. 3-2). Its flow is proportional to the slip speed, with a ripple from
/// the pistons changing direction (thesis ch. 3.3, figs. 3-5 and 3-6):
///
///   φ1 = k·|ω|·(1 + a·cos(n·θ))     (thesis eq. φ1 = k·ω, ripple added)
///
/// Reads:  slip speed ω [rad/s], integrated slip angle θ [rad] (a state of the master,
///         dθ/dt = ω).
/// Writes: pump flow φ1 [m³/s] into the clutch chamber, >= 0.
/// Continuous-time; evaluated wherever the integrator asks. With the ripple off (or
/// CouplingParams::ideal) a = 0.

#include "coupling/coupling_params.h"

namespace awdsim {

class DifferentialPump {
 public:
  /// Copies k, and the ripple amplitude a and count n if CouplingParams::RippleOn().
  explicit DifferentialPump(const CouplingParams& p);

  /// Pump flow φ1 = k·|ω|·(1 + a·cos(n·θ)) [m³/s]; even in ω (the check valves rectify).
  double Flow_m3_s(double slip_speed_rad_s, double slip_angle_rad) const;

  /// k: mean pump flow per rad of slip [m³/rad].
  double capacity_m3_rad() const { return capacity_m3_rad_; }

 private:
  double capacity_m3_rad_;   // k, thesis eq. φ1 = k·ω
  double ripple_amplitude_;  // a, relative; 0 when the ripple is off
  double ripple_per_rev_;    // n: ripple periods per revolution of slip
};

}  // namespace awdsim
