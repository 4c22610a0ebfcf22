#pragma once
/// @file
/// ThreePointController: the relay-with-dead-zone pressure controller the thesis tried first
/// (ch. 8). At each sample, with e(k) = r(k) − y(k) and R = three_point_rate_Pa_s_m3_s:
///
///   u(k) = clamp(u(k−1) + R·h, δ_min, δ_max)   if e(k) >  dead band   (pressure low: stiffer)
///   u(k) = clamp(u(k−1) − R·h, δ_min, δ_max)   if e(k) < −dead band
///   u(k) = u(k−1)                               otherwise
///
/// u(−1) = initial_stiffness (δ_min if NaN). With the plant's lag δ/c the command keeps ramping
/// for about δ/c after the pressure enters the band, so the loop settles inside it only if the
/// pressure ramp R·k·ω times δ/c is below twice the dead band; faster rates limit-cycle.
/// Reads: time, pressure_measured_Pa. Writes: δ_cmd = u, the set-point r.

#include "controllers/controller.h"

namespace awdsim {

class ThreePointController final : public Controller {
 public:
  explicit ThreePointController(const ControllerParams& params);
  void Reset() override;
  ValveCommand Step(const EcuInputs& in) override;

 private:
  ControllerParams params_;
  double command_{0.0};  // u(k−1)
};

}  // namespace awdsim
