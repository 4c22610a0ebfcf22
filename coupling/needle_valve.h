#pragma once
/// @file
/// NeedleValve: the physical throttle valve law (thesis ch. 3.1: flow almost linear in the
/// pressure drop, highly nonlinear in needle position, proportional to 1/viscosity):
///
///   δ(x, T) = δ_open·(δ_closed/δ_open)^x · η(T)/η_ref,   η(T)/η_ref = exp(−b·(T − T_ref))
///
/// with x ∈ [0, 1] the needle closure (0 fully open) and δ = (p − p_f)/(−φ2) the stiffness
/// (thesis 3.2). The ECU's table (ValveTable) inverts this law with Closure().
/// Reads:  needle closure x [-], oil temperature T [°C]. Writes: stiffness δ [Pa·s/m³].
/// Stateless; evaluated wherever needed.

#include "coupling/coupling_params.h"

namespace awdsim {

class NeedleValve {
 public:
  /// Copies δ_open, δ_closed, T_ref and b.
  explicit NeedleValve(const CouplingParams& p);

  /// δ(x, T) [Pa·s/m³] for closure x ∈ [0, 1] (not clamped) at oil temperature T [°C].
  double Stiffness_Pa_s_m3(double closure, double oil_temperature_degC) const;

  /// Inverse of Stiffness_Pa_s_m3 in x, clamped to [0, 1]: the closure that gives stiffness
  /// δ at temperature T. δ <= 0 gives 0 (fully open), δ = +infinity gives 1 (fully closed).
  double Closure(double stiffness_Pa_s_m3, double oil_temperature_degC) const;

  /// η(T)/η_ref = exp(−b·(T − T_ref)) [-]: viscosity relative to the reference temperature.
  double ViscosityRatio(double oil_temperature_degC) const;

 private:
  double stiffness_open_Pa_s_m3_;      // δ_open at η_ref
  double log_closed_over_open_;        // ln(δ_closed/δ_open) > 0
  double reference_temperature_degC_;  // T_ref
  double viscosity_coeff_1_K_;         // b
};

}  // namespace awdsim
