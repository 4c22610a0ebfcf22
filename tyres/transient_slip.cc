#include "tyres/transient_slip.h"

#include <cassert>
#include <cmath>
#include <numbers>

namespace awdsim {

double RegularisedSpeed_m_s(double vx_m_s, double v_low_m_s) {
  assert(v_low_m_s > 0.0);
  const double speed = std::abs(vx_m_s);
  if (speed >= v_low_m_s) return speed;
  return (vx_m_s * vx_m_s + v_low_m_s * v_low_m_s) / (2.0 * v_low_m_s);
}

double RegularisedSpeedSlope(double vx_m_s, double v_low_m_s) {
  assert(v_low_m_s > 0.0);
  if (std::abs(vx_m_s) >= v_low_m_s) return vx_m_s < 0.0 ? -1.0 : 1.0;
  return vx_m_s / v_low_m_s;
}

SlipRates TransientSlipRates(double kappa_t, double alpha_t, double vx_m_s, double vy_m_s,
                             double omega_rad_s, double re_m, double sigma_kappa_m,
                             double sigma_alpha_m, double v_low_m_s) {
  assert(sigma_kappa_m > 0.0 && sigma_alpha_m > 0.0);
  const double vr = RegularisedSpeed_m_s(vx_m_s, v_low_m_s);
  // slip velocities of the contact point relative to the road
  const double vsx = omega_rad_s * re_m - vx_m_s;
  const double vsy = -vy_m_s;
  return SlipRates{(vsx - vr * kappa_t) / sigma_kappa_m, (vsy - vr * alpha_t) / sigma_alpha_m};
}

SlipRateJacobian TransientSlipJacobian(double kappa_t, double alpha_t, double vx_m_s,
                                       double /*vy_m_s*/, double /*omega_rad_s*/, double re_m,
                                       double sigma_kappa_m, double sigma_alpha_m,
                                       double v_low_m_s) {
  assert(sigma_kappa_m > 0.0 && sigma_alpha_m > 0.0);
  const double vr = RegularisedSpeed_m_s(vx_m_s, v_low_m_s);
  const double slope = RegularisedSpeedSlope(vx_m_s, v_low_m_s);
  SlipRateJacobian j{};
  j.dkappa_dkappa = -vr / sigma_kappa_m;
  j.dkappa_domega = re_m / sigma_kappa_m;
  j.dkappa_dvx = -(1.0 + slope * kappa_t) / sigma_kappa_m;
  j.dalpha_dalpha = -vr / sigma_alpha_m;
  j.dalpha_dvy = -1.0 / sigma_alpha_m;
  j.dalpha_dvx = -slope * alpha_t / sigma_alpha_m;
  return j;
}

double SteadySlipRatio(double omega_rad_s, double re_m, double vx_m_s, double v_low_m_s) {
  return (omega_rad_s * re_m - vx_m_s) / RegularisedSpeed_m_s(vx_m_s, v_low_m_s);
}

double SteadySlipAngle_rad(double vx_m_s, double vy_m_s, double v_low_m_s) {
  return std::atan(-vy_m_s / RegularisedSpeed_m_s(vx_m_s, v_low_m_s));
}

double LowSpeedDampedSlip(double slip_t, double slip_velocity_m_s, double vx_m_s,
                          double slip_stiffness_N, double damping_N_s_m, double v_low_m_s) {
  assert(v_low_m_s > 0.0 && damping_N_s_m >= 0.0);
  const double speed = std::abs(vx_m_s);
  if (speed >= v_low_m_s || damping_N_s_m == 0.0 || slip_stiffness_N == 0.0) return slip_t;
  const double k = 0.5 * damping_N_s_m * (1.0 + std::cos(std::numbers::pi * speed / v_low_m_s));
  return slip_t + k * slip_velocity_m_s / slip_stiffness_N;
}

}  // namespace awdsim
