#pragma once
/// @file
/// CouplingEcu: the coupling's ECU side as both co-simulation masters run it (stages 1 and 2
/// of a macro step): the pressure A/D chain every adc_period_s, the controller every
/// sample_time_s on what the ECU sees, and the valve actuator whose stepper moves every
/// stepper_step_period_s — all on integer macro-step counters (the loader checks that the
/// periods are multiples of step_s).

#include <memory>

#include "controllers/controller.h"
#include "coupling/pressure_sensor_chain.h"
#include "coupling/valve_actuator.h"
#include "scenarios/scenario.h"

namespace awdsim {

class CouplingEcu {
 public:
  explicit CouplingEcu(const Scenario& scenario);

  /// Needle open, controller and filter reset, the filter starting at pressure_Pa.
  void Reset(double pressure_Pa);

  /// Macro step k (t = k·step_s): 1. the A/D samples pressure_Pa; the controller steps on
  /// `bus` (its time, pressure reading and stepper position are filled in here) and commands
  /// the valve; 2. the stepper moves the needle. Allocates nothing.
  void Step(long k, double pressure_Pa, EcuInputs bus);

  /// The valve's actual stiffness δ now, at the oil temperature.
  double ValveStiffness_Pa_s_m3() const;
  const ValveCommand& command() const { return command_; }
  /// The last command was clipped by a controller or table limit.
  bool saturated() const { return saturated_; }
  long saturated_samples() const { return saturated_samples_; }
  double measured_Pa() const { return sensor_.Measured_Pa(); }
  const ValveActuator& valve() const { return valve_; }

 private:
  double step_s_;
  double oil_temperature_degC_;
  long adc_every_, controller_every_, stepper_every_;
  PressureSensorChain sensor_;
  ValveActuator valve_;
  std::unique_ptr<Controller> controller_;
  ValveCommand command_;
  bool saturated_{false};
  long saturated_samples_{0};
};

}  // namespace awdsim
