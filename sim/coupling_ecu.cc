#include "sim/coupling_ecu.h"

#include <cmath>

namespace awdsim {
namespace {

long Ratio(double period_s, double step_s) { return std::lround(period_s / step_s); }

}  // namespace

CouplingEcu::CouplingEcu(const Scenario& s)
    : step_s_(s.step_s),
      oil_temperature_degC_(s.coupling.oil_temperature_degC),
      adc_every_(Ratio(s.coupling.adc_period_s, s.step_s)),
      controller_every_(Ratio(s.controller.sample_time_s, s.step_s)),
      stepper_every_(Ratio(s.coupling.stepper_step_period_s, s.step_s)),
      sensor_(s.coupling),
      valve_(s.coupling),
      controller_(MakeController(s.controller)) {}

void CouplingEcu::Reset(double pressure_Pa) {
  valve_.Reset();
  sensor_.Reset(pressure_Pa);
  controller_->Reset();
  command_ = ValveCommand{};
  saturated_ = false;
  saturated_samples_ = 0;
}

void CouplingEcu::Step(long k, double pressure_Pa, EcuInputs bus) {
  // 1. the A/D samples the pressure sensor (sample and hold until its next period); the
  // controller samples what the ECU sees and commands the valve (zero-order hold)
  if (k % adc_every_ == 0) sensor_.Sample(pressure_Pa);
  if (k % controller_every_ == 0) {
    bus.time_s = static_cast<double>(k) * step_s_;
    bus.pressure_measured_Pa = sensor_.Measured_Pa();
    bus.oil_temperature_degC = oil_temperature_degC_;
    bus.stepper_position_steps = valve_.stepper().PositionSteps();
    command_ = controller_->Step(bus);
    valve_.Command(command_.stiffness_cmd_Pa_s_m3, oil_temperature_degC_, command_.valve_powered);
    // saturated: the controller's limit or the table's clipped what was wanted
    saturated_ = command_.output_limited ||
                 valve_.LimitedCommand_Pa_s_m3() != command_.stiffness_cmd_Pa_s_m3;
    if (saturated_) ++saturated_samples_;
  }
  // 2. the stepper moves the needle toward the table's target
  if (k % stepper_every_ == 0) valve_.Tick();
}

double CouplingEcu::ValveStiffness_Pa_s_m3() const {
  return valve_.Stiffness_Pa_s_m3(oil_temperature_degC_);
}

}  // namespace awdsim
