#include "coupling/needle_valve.h"

#include <algorithm>
#include <cmath>

namespace awdsim {

NeedleValve::NeedleValve(const CouplingParams& p)
    : stiffness_open_Pa_s_m3_(p.valve_stiffness_open_Pa_s_m3),
      log_closed_over_open_(
          std::log(p.valve_stiffness_closed_Pa_s_m3 / p.valve_stiffness_open_Pa_s_m3)),
      reference_temperature_degC_(p.oil_reference_temperature_degC),
      viscosity_coeff_1_K_(p.oil_viscosity_coeff_1_K) {}

double NeedleValve::ViscosityRatio(double oil_temperature_degC) const {
  return std::exp(-viscosity_coeff_1_K_ * (oil_temperature_degC - reference_temperature_degC_));
}

double NeedleValve::Stiffness_Pa_s_m3(double closure, double oil_temperature_degC) const {
  return stiffness_open_Pa_s_m3_ * std::exp(log_closed_over_open_ * closure) *
         ViscosityRatio(oil_temperature_degC);
}

double NeedleValve::Closure(double stiffness_Pa_s_m3, double oil_temperature_degC) const {
  if (!(stiffness_Pa_s_m3 > 0.0)) return 0.0;
  // x = ln(δ / (δ_open·η/η_ref)) / ln(δ_closed/δ_open); the viscosity factor enters the log
  // as −b·(T − T_ref) directly, so no exp/log round trip
  const double log_ratio =
      std::log(stiffness_Pa_s_m3 / stiffness_open_Pa_s_m3_) +
      viscosity_coeff_1_K_ * (oil_temperature_degC - reference_temperature_degC_);
  return std::clamp(log_ratio / log_closed_over_open_, 0.0, 1.0);
}

}  // namespace awdsim
