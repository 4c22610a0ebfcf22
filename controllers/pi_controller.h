#pragma once
/// @file
/// PiController: the thesis's discrete PI pressure controller with tracking anti-windup
/// (ch. 5.2, eq. for v(k)), Euler-discretised at h = sample_time_s:
///
///   e(k) = r(k) − y(k)                                  r: set-point, y: measured pressure
///   I(k) = I(k−1) + K·h/Ti·e(k) + h/Tt·(u(k−1) − v(k−1))
///   v(k) = K·e(k) + I(k)                                 v: desired stiffness
///   u(k) = clamp(v(k), δ_min, δ_max)                     u: command sent to the valve
///
/// The tracking signal uses the desired continuous command u (not the quantised stepper
/// position), as the thesis chose (ch. 5.2.1). I(−1) = initial_stiffness (δ_min if NaN).
/// Reads: time, pressure_measured_Pa. Writes: δ_cmd = u, the set-point r.

#include "controllers/controller.h"

namespace awdsim {

class PiController final : public Controller {
 public:
  explicit PiController(const ControllerParams& params);
  void Reset() override;
  ValveCommand Step(const EcuInputs& in) override;
  /// One period on the set-point r = setpoint_Pa given by the caller instead of its own,
  /// the same equations (Step calls it with PressureSetpoint_Pa; the PI packaged as an FMU,
  /// examples/fmu_pi/, gets r as an input).
  ValveCommand StepOnSetpoint(double setpoint_Pa, const EcuInputs& in);

  double integral_Pa_s_m3() const { return integral_; }

 private:
  ControllerParams params_;
  double integral_{0.0};  // I, in stiffness units (K is inside)
  double last_v_{0.0};    // v(k−1)
  double last_u_{0.0};    // u(k−1)
};

}  // namespace awdsim
