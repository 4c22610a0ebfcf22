#include "controllers/setpoint_handover.h"

#include <utility>

#include "controllers/setpoint.h"

namespace awdsim {
namespace {

// the front slip hands back to pressure control below this fraction of the threshold
constexpr double kHandBackFraction = 0.5;

}  // namespace

SetpointHandover::SetpointHandover(const ControllerParams& params,
                                   std::unique_ptr<Controller> pressure_control)
    : params_(params), pressure_control_(std::move(pressure_control)), existing_(params) {
  Reset();
}

void SetpointHandover::Reset() {
  pressure_control_->Reset();
  existing_.Reset();
  handed_over_ = false;
  slipping_ = false;
}

ValveCommand SetpointHandover::Step(const EcuInputs& in) {
  const double slip = FrontWheelSlip(params_, in);
  if (slip > params_.handover_front_slip) slipping_ = true;
  if (slip < kHandBackFraction * params_.handover_front_slip) slipping_ = false;
  handed_over_ = in.brake_light || in.abs_active || in.esp_active || slipping_;
  // existing runs every period (its slip-mode hysteresis stays current); the pressure
  // controller only while it is in charge
  const ValveCommand existing = existing_.Step(in);
  ValveCommand out = handed_over_ ? existing : pressure_control_->Step(in);
  out.pressure_setpoint_Pa = PressureSetpoint_Pa(params_, in);
  return out;
}

}  // namespace awdsim
