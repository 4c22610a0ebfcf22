#include "coupling/valve_actuator.h"

namespace awdsim {

ValveActuator::ValveActuator(const CouplingParams& p)
    : table_(p),
      stepper_(p),
      valve_(p),
      ideal_(p.ideal),
      open_stiffness_Pa_s_m3_(p.valve_stiffness_open_Pa_s_m3) {
  Reset();
}

void ValveActuator::Reset() {
  stepper_.Reset();
  has_command_ = false;
  command_Pa_s_m3_ = open_stiffness_Pa_s_m3_;
  limited_command_Pa_s_m3_ = open_stiffness_Pa_s_m3_;
}

void ValveActuator::Command(double stiffness_cmd_Pa_s_m3, double oil_temperature_measured_degC,
                            bool powered) {
  command_Pa_s_m3_ = stiffness_cmd_Pa_s_m3;
  limited_command_Pa_s_m3_ = table_.Limit(stiffness_cmd_Pa_s_m3);
  has_command_ = powered;
  stepper_.SetTarget(table_.TargetClosure(stiffness_cmd_Pa_s_m3, oil_temperature_measured_degC),
                     powered);
}

void ValveActuator::Tick() { stepper_.Tick(); }

double ValveActuator::Stiffness_Pa_s_m3(double oil_temperature_degC) const {
  if (ideal_) {
    return has_command_ ? command_Pa_s_m3_ : valve_.Stiffness_Pa_s_m3(0.0, oil_temperature_degC);
  }
  return valve_.Stiffness_Pa_s_m3(stepper_.Closure(), oil_temperature_degC);
}

}  // namespace awdsim
