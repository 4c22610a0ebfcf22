#include "controllers/gain_schedule.h"

#include <cmath>

namespace awdsim {
namespace {

// i with bounds[i] < x <= bounds[i + 1], clamped to the first and last interval
std::size_t IntervalOf(const std::vector<double>& bounds, double x) {
  const std::size_t n = bounds.size() - 1;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (x <= bounds[i + 1]) return i;
  }
  return n - 1;
}

}  // namespace

std::size_t GainSchedule::SlipInterval(double slip_speed_rad_s) const {
  return IntervalOf(slip_speed_bounds_rad_s, std::abs(slip_speed_rad_s));
}

std::size_t GainSchedule::StiffnessInterval(double stiffness_Pa_s_m3) const {
  return IntervalOf(stiffness_bounds_Pa_s_m3, stiffness_Pa_s_m3);
}

std::size_t GainSchedule::Hysteretic(const std::vector<double>& bounds, std::size_t current,
                                     double x, double band) {
  const std::size_t last = bounds.size() - 2;  // index of the last interval
  while (current < last && x > bounds[current + 1] * (1.0 + band)) ++current;
  while (current > 0 && x <= bounds[current] * (1.0 - band)) --current;
  return current;
}

DesignPlant LinearisedDesignPlant(const ControllerParams& params, double slip_speed_rad_s,
                                  double stiffness_Pa_s_m3) {
  const double c = params.design_elasticity_Pa_m3;
  const double k = params.design_pump_capacity_m3_rad;
  DesignPlant plant;
  plant.alpha_1_s = c / stiffness_Pa_s_m3;                    // α = c/δ*
  plant.beta = c * k * slip_speed_rad_s / stiffness_Pa_s_m3;  // β = c·k·ω*/δ*
  plant.pressure_Pa = params.design_feed_pressure_Pa + k * slip_speed_rad_s * stiffness_Pa_s_m3;
  return plant;
}

GainSchedule DesignSchedule(const ControllerParams& params) {
  const double zeta = params.design_zeta;
  const double d = params.design_d;
  const double k = params.design_pump_capacity_m3_rad;
  const double c = params.design_elasticity_Pa_m3;
  const double lead = 2.0 * zeta * d - 1.0;  // 2ζd − 1
  GainSchedule g;
  g.slip_speed_bounds_rad_s = params.schedule_slip_speeds_rad_s;
  g.stiffness_bounds_Pa_s_m3 = params.schedule_stiffnesses_Pa_s_m3;
  // K over ω: the interval's largest ω has the highest process gain, K = (2ζd − 1)/(k·ω*)
  for (std::size_t i = 1; i < g.slip_speed_bounds_rad_s.size(); ++i) {
    const double omega = g.slip_speed_bounds_rad_s[i];
    g.design_slip_speed_rad_s.push_back(omega);
    g.gain_s_m3.push_back(lead / (k * omega));
  }
  // Ti over δ: the interval's largest δ has the highest time constant, Ti = (2ζd − 1)·δ*/(d²c)
  for (std::size_t i = 1; i < g.stiffness_bounds_Pa_s_m3.size(); ++i) {
    const double delta = g.stiffness_bounds_Pa_s_m3[i];
    g.design_stiffness_Pa_s_m3.push_back(delta);
    g.integral_time_s.push_back(lead * delta / (d * d * c));
  }
  return g;
}

}  // namespace awdsim
