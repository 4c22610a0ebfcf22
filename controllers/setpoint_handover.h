#pragma once
/// @file
/// SetpointHandover: the car's pressure control of thesis ch. 6.4 around any closed-loop
/// controller (pi, p, three_point, pi_scheduled) whose set-point is the torque share
/// (controller.setpoint_source: torque_share, controllers/setpoint.h). "The pressure control is
/// only to be active during normal road conditions. Should the brakes be activated or the slip
/// of the front wheels become too great, the control algorithm of today's system is to take
/// over": the command is the `existing` controller's while
///
///   brake light, or ABS or ESP active (existing is then in its brake or safe mode), or
///   front-wheel slip > handover_front_slip (entered; left below half of it),
///
/// and the pressure controller's otherwise. No bumpless transfer, as in the thesis ("we chose
/// not to implement bumpless transfer in these cases"): the existing control starts from its
/// own command, and the pressure controller is not stepped while existing is in charge, so it
/// resumes from its state before the hand-over (its integrator neither winds up against a
/// command it does not apply nor tracks the existing command). Both are built from the same
/// parameters. Reads: everything the two read. Writes: the command in charge; the set-point
/// logged is the torque-share set-point in both modes (existing's wanted pressure differs only
/// by its accelerator anticipation and oil derate).

#include <memory>

#include "controllers/controller.h"
#include "controllers/existing_controller.h"

namespace awdsim {

class SetpointHandover final : public Controller {
 public:
  /// pressure_control: the closed loop built from params (its set-point from PressureSetpoint_Pa).
  SetpointHandover(const ControllerParams& params, std::unique_ptr<Controller> pressure_control);
  void Reset() override;
  ValveCommand Step(const EcuInputs& in) override;

  bool handed_over() const { return handed_over_; }  ///< existing had the last step
  const ExistingController& existing() const { return existing_; }

 private:
  ControllerParams params_;
  std::unique_ptr<Controller> pressure_control_;
  ExistingController existing_;
  bool handed_over_{false};
  bool slipping_{false};  // front slip above the threshold (with hysteresis)
};

}  // namespace awdsim
