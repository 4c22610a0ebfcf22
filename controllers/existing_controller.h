#pragma once
/// @file
/// ExistingController: a documented model of the coupling's control of today (thesis ch. 1.2),
/// open loop on the valve table; it never reads the pressure, which is why it has a
/// stationary error (thesis ch. 7.1–7.2). Four modes, highest priority first:
///
/// 1. safe (ABS or ESP active, or oil above existing_cutoff_degC): valve unpowered, the
///    spring opens the needle fully ("whenever ABS or ESP is active the valve is fully
///    opened"; PARAMETERS.md: the coupling switches off above ~97–100 °C).
/// 2. brake (brake light): δ = δ_min + (δ_brake − δ_min)·max(0, 1 − v/v_open), the valve
///    "increasingly opened depending on the vehicle speed": a little lock at walking pace,
///    fully open (δ_min) from v_open on, so that ABS has the wheels to itself (ch. 4).
/// 3. slip (|ω| > f·ω_sup + ω_margin, left below half of that): the stiffness is computed from
///    the measured differential speed instead of the supposed one, δ = (p_w − p_f)/(k·|ω|).
///    Our reading of "whenever the slip becomes too great, the valve is opened until the slip
///    decreases" together with "different tires and tight curves result in a slip ... the
///    throttle valve is then set differently to give the desired pressure": the larger the
///    slip, the more open the valve, so that the pump's extra flow k·|ω| does not drive the
///    pressure (and the torque) far above the wanted one; as the slip falls, δ rises again
///    until normal mode resumes.
/// 4. normal: the wanted coupling torque T_w = s·max(T_e, a·T_fl, 0)·i·η(T_oil) (engine torque,
///    accelerator a anticipating the engine's build-up, the derate η falling from 1 to 0
///    between existing_derate_start_degC and existing_cutoff_degC), its pressure
///    p_w = p_ret + T_w/K_T, and the stiffness that gives p_w in equilibrium at the supposed
///    differential speed, δ = (p_w − p_f)/(k·ω_sup), ω_sup = existing_supposed_slip_rad_m·v
///    ("the supposed differential speed is calculated based on the vehicle speed", ch. 1.2).
///
/// δ is clamped to [stiffness_min, stiffness_max]. s, i, K_T, p_ret are the set-point's
/// constants (controllers/setpoint.h), k and p_f the design constants of pi_scheduled (the
/// ECU's designer's numbers, not the coupling's). The oil's viscosity is compensated by the
/// valve table downstream (coupling/valve_table.h), as in the car. The wanted pressure p_w is
/// reported as the set-point (NaN in the brake and safe modes); on tarmac the real slip is
/// smaller than ω_sup and the pressure stays below p_w, on gravel it is larger.
///
/// Reads: time, slip_speed, vehicle speed, engine torque, accelerator, brake light, ABS, ESP,
/// oil temperature. Writes: δ_cmd, valve_powered, the wanted pressure.

#include "controllers/controller.h"

namespace awdsim {

class ExistingController final : public Controller {
 public:
  enum class Mode { kNormal, kSlip, kBrake, kSafe };

  explicit ExistingController(const ControllerParams& params);
  void Reset() override;
  ValveCommand Step(const EcuInputs& in) override;

  Mode mode() const { return mode_; }  ///< the mode of the last step
  /// ω_sup at vehicle speed v [rad/s].
  double SupposedSlipSpeed_rad_s(double vehicle_speed_m_s) const;
  /// The wanted coupling torque T_w of the normal and slip modes [Nm].
  double WantedTorque_Nm(const EcuInputs& in) const;

 private:
  ControllerParams params_;
  Mode mode_{Mode::kNormal};
  bool in_slip_mode_{false};
};

}  // namespace awdsim
