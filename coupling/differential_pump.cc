#include "coupling/differential_pump.h"

#include <cmath>

namespace awdsim {

DifferentialPump::DifferentialPump(const CouplingParams& p)
    : capacity_m3_rad_(p.pump_capacity_m3_rad),
      ripple_amplitude_(p.RippleOn() ? p.pump_ripple_amplitude : 0.0),
      ripple_per_rev_(p.pump_ripple_per_rev) {}

double DifferentialPump::Flow_m3_s(double slip_speed_rad_s, double slip_angle_rad) const {
  const double mean_flow_m3_s = capacity_m3_rad_ * std::abs(slip_speed_rad_s);
  if (ripple_amplitude_ == 0.0) return mean_flow_m3_s;
  return mean_flow_m3_s * (1.0 + ripple_amplitude_ * std::cos(ripple_per_rev_ * slip_angle_rad));
}

}  // namespace awdsim
