#pragma once
/// @file
/// OpenLoopController: the bench's open-loop stiffness steps (thesis ch. 6.3.2, appendix B):
/// δ_cmd(t) = stiffness_schedule(t), zero-order hold. Reads: time. Writes: δ_cmd. It has no
/// pressure set-point of its own; if pressure_setpoint_schedule is given it is passed through
/// for the log.

#include "controllers/controller.h"

namespace awdsim {

class OpenLoopController final : public Controller {
 public:
  explicit OpenLoopController(const ControllerParams& params);
  void Reset() override {}
  ValveCommand Step(const EcuInputs& in) override;

 private:
  ControllerParams params_;
};

}  // namespace awdsim
