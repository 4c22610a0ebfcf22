#pragma once
/// @file
/// The gain schedule of the scheduled PI pressure controller (thesis ch. 5.2.2). The linearised
/// plant at slip speed ω* and stiffness δ* (thesis ch. 3.2.2) is
///
///   G_p(s) = β/(s + α),   α = c/δ*,   β = c·k·ω*/δ*       (p* − p_f = k·ω*·δ*)
///
/// and the PI K·(1 + s·Ti)/(s·Ti) with the closed loop s² + (α + Kβ)s + Kβ/Ti placed at
/// s² + 2ζω_cl·s + ω_cl², ω_cl = d·α, gives
///
///   K  = (2ζd − 1)/(k·ω*)            (depends on ω* only)
///   Ti = (2ζd − 1)·δ*/(d²·c)         (depends on δ* only)
///
/// so K is scheduled over ω intervals and Ti over δ intervals. Each interval is designed for
/// its worst case: K at the ω with the highest process gain (β and the static gain β/α = k·ω
/// grow with ω: the interval's largest ω, the smallest K), Ti at the δ with the highest time
/// constant (1/α = δ/c: the interval's largest δ, the largest Ti). Elsewhere in the interval
/// the loop is then slower and better damped than designed, never faster (thesis: "as the
/// schedules are designed for worst case, we will have well damped behaviour").

#include <cstddef>
#include <vector>

#include "controllers/controller_params.h"

namespace awdsim {

struct GainSchedule {
  std::vector<double> slip_speed_bounds_rad_s;   ///< n + 1 boundaries of the n K intervals
  std::vector<double> design_slip_speed_rad_s;   ///< ω* of each K interval (its upper bound)
  std::vector<double> gain_s_m3;                 ///< K of each ω interval
  std::vector<double> stiffness_bounds_Pa_s_m3;  ///< m + 1 boundaries of the m Ti intervals
  std::vector<double> design_stiffness_Pa_s_m3;  ///< δ* of each Ti interval (its upper bound)
  std::vector<double> integral_time_s;           ///< Ti of each δ interval

  /// The K interval of slip speed |ω|: i with bound[i] < |ω| <= bound[i + 1]; below the
  /// first boundary the first interval, above the last the last. No allocation.
  std::size_t SlipInterval(double slip_speed_rad_s) const;
  /// The Ti interval of stiffness δ, same convention.
  std::size_t StiffnessInterval(double stiffness_Pa_s_m3) const;
  /// With hysteresis: from interval `current`, move to a neighbour only when x passes the
  /// shared boundary b by more than band·b (x > b·(1 + band) up, x <= b·(1 − band) down).
  /// Without it a scheduling variable that ripples across a boundary (the pump ripple moves
  /// the PI's own command by ±20 %) switches Ti at the ripple frequency, and integrating the
  /// two halves of each ripple with different gains biases the mean pressure.
  static std::size_t Hysteretic(const std::vector<double>& bounds, std::size_t current, double x,
                                double band);
};

/// α and β of the linearised plant G_p(s) = β/(s + α) at (ω*, δ*), from the design constants.
struct DesignPlant {
  double alpha_1_s;    ///< α = c/δ*, the open loop's pole [1/s]
  double beta;         ///< β = c·k·ω*/δ*, [Pa/s per Pa·s/m³]
  double pressure_Pa;  ///< p* = p_f + k·ω*·δ*, the operating pressure
};
DesignPlant LinearisedDesignPlant(const ControllerParams& params, double slip_speed_rad_s,
                                  double stiffness_Pa_s_m3);

/// The schedule designed from params.design_* and the interval boundaries (validated: see
/// CheckControllerParams). Pure: a design tool can print it.
GainSchedule DesignSchedule(const ControllerParams& params);

}  // namespace awdsim
