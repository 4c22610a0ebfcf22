#include "coupling/hydraulic_circuit.h"

#include <algorithm>
#include <cmath>

namespace awdsim {

HydraulicCircuit::HydraulicCircuit(const CouplingParams& p)
    : elasticity_Pa_m3_(p.elasticity_Pa_m3),
      feed_pressure_Pa_(p.feed_pressure_Pa),
      relief_pressure_Pa_(p.relief_pressure_Pa),
      relief_stiffness_Pa_s_m3_(p.relief_stiffness_Pa_s_m3),
      feed_check_stiffness_Pa_s_m3_(p.feed_check_stiffness_Pa_s_m3) {}

double HydraulicCircuit::PressureRate_Pa_s(double pressure_Pa, double pump_flow_m3_s,
                                           double stiffness_Pa_s_m3) const {
  // throttle flow φ2 back to the feed side; a shut valve passes nothing
  const double throttle_flow_m3_s =
      std::isinf(stiffness_Pa_s_m3) ? 0.0 : (pressure_Pa - feed_pressure_Pa_) / stiffness_Pa_s_m3;
  // feed pump refills through its check valve when p drops below p_f
  const double feed_flow_m3_s =
      std::max(feed_pressure_Pa_ - pressure_Pa, 0.0) / feed_check_stiffness_Pa_s_m3_;
  // relief valve opens above its cracking pressure
  const double relief_flow_m3_s =
      std::max(pressure_Pa - relief_pressure_Pa_, 0.0) / relief_stiffness_Pa_s_m3_;
  return elasticity_Pa_m3_ *
         (pump_flow_m3_s - throttle_flow_m3_s + feed_flow_m3_s - relief_flow_m3_s);
}

double HydraulicCircuit::PressureRateDerivative_1_s(double pressure_Pa,
                                                    double stiffness_Pa_s_m3) const {
  // throttle: -c/δ, which is -0 for a shut valve (δ = +infinity) in IEEE arithmetic
  double derivative_1_s = -elasticity_Pa_m3_ / stiffness_Pa_s_m3;
  if (pressure_Pa < feed_pressure_Pa_) {
    derivative_1_s -= elasticity_Pa_m3_ / feed_check_stiffness_Pa_s_m3_;
  }
  if (pressure_Pa > relief_pressure_Pa_) {
    derivative_1_s -= elasticity_Pa_m3_ / relief_stiffness_Pa_s_m3_;
  }
  return derivative_1_s;
}

double HydraulicCircuit::EquilibriumPressure_Pa(double feed_pressure_Pa,
                                                double pump_capacity_m3_rad,
                                                double slip_speed_rad_s, double stiffness_Pa_s_m3) {
  return feed_pressure_Pa + pump_capacity_m3_rad * std::abs(slip_speed_rad_s) * stiffness_Pa_s_m3;
}

double HydraulicCircuit::TimeConstant_s(double stiffness_Pa_s_m3, double elasticity_Pa_m3) {
  return stiffness_Pa_s_m3 / elasticity_Pa_m3;
}

HydraulicCircuit::Linearisation HydraulicCircuit::Linearise(double elasticity_Pa_m3,
                                                            double pump_capacity_m3_rad,
                                                            double slip_speed_rad_s,
                                                            double stiffness_Pa_s_m3,
                                                            double feed_pressure_Pa) {
  const double equilibrium_Pa = EquilibriumPressure_Pa(feed_pressure_Pa, pump_capacity_m3_rad,
                                                       slip_speed_rad_s, stiffness_Pa_s_m3);
  Linearisation lin{};
  lin.alpha_1_s = elasticity_Pa_m3 / stiffness_Pa_s_m3;
  lin.beta = elasticity_Pa_m3 * (equilibrium_Pa - feed_pressure_Pa) /
             (stiffness_Pa_s_m3 * stiffness_Pa_s_m3);
  lin.gamma = elasticity_Pa_m3 * pump_capacity_m3_rad;
  return lin;
}

}  // namespace awdsim
