#pragma once
/// @file
/// Transient slip: the first-order relaxation of the MF 6.1/6.2 non-lagging transient model,
/// in the deflection (slip-velocity) form that the driveline integrates per wheel, and the
/// steady slips with the same low-speed treatment. Pure functions, no allocation; knows
/// nothing of ODE or SUNDIALS.
///
/// Equations (σ_κ, σ_α from TyreModel at the current load):
///   σ_κ·dκ'/dt + V_r·κ' = V_sx,  V_sx = ω·R_e − V_x   (longitudinal slip velocity)
///   σ_α·dα'/dt + V_r·α' = V_sy,  V_sy = −V_y          (lateral slip velocity)
/// Steady state: κ' = V_sx/V_r and α' = −V_y/V_r, i.e. κ = (ω·R_e − V_x)/|V_x| and
/// tan α = −V_y/|V_x| (tyre_model.h signs) wherever |V_x| >= v_low. α' is therefore the lateral
/// slip tan α': pass it as TyreInput::tan_alpha (or atan(α') as alpha_rad), κ' as kappa. At
/// constant speed the slips approach their steady values with time constants σ/|V_x|.
///
/// Low-speed treatment, "C¹ speed floor": V_r is |V_x| floored smoothly below v_low,
///   V_r(V_x) = |V_x|                       for |V_x| >= v_low
///   V_r(V_x) = (V_x² + v_low²)/(2·v_low)   for |V_x| <  v_low   (V_r >= v_low/2)
/// Why: (1) above v_low the equations are exactly MF's; (2) at standstill the slips neither
/// divide by zero nor integrate without bound: they decay with time constant 2·σ/v_low
/// (≈ 0.45 s for σ_κ = 0.23 m, v_low = 1 m/s), the extra decay (V_r − |V_x|)·κ' acting as the
/// low-speed damping, and the steady slips are bounded by |V_s|·2/v_low; (3) V_r is C¹ in V_x
/// (value and slope match at ±v_low, no kink at 0), so CVODE's Newton iteration sees a
/// continuous Jacobian. The tyre is then a damper (force ∝ slip velocity, K/V_r) at standstill:
/// a braked car on a slope creeps at V_sx = F·V_r/K (0.6 mm/s per 100 N at 4 kN for the TNO file).
/// Default v_low = 1 m/s (the TNO file's VXLOW). Optionally, LowSpeedDampedSlip adds Pacejka's
/// force-level damping of the wheel's torsional mode below v_low.

namespace awdsim {

/// Default low-speed threshold v_low [m/s] (VXLOW of the TNO file).
inline constexpr double kDefaultLowSpeed_m_s = 1.0;

/// C¹ speed floor V_r(V_x) [m/s], see the file comment; v_low > 0.
double RegularisedSpeed_m_s(double vx_m_s, double v_low_m_s = kDefaultLowSpeed_m_s);
/// dV_r/dV_x [-]: sgn(V_x) above v_low, V_x/v_low below.
double RegularisedSpeedSlope(double vx_m_s, double v_low_m_s = kDefaultLowSpeed_m_s);

/// Time derivatives of the transient slips κ' [1/s] and α' (= tan α') [1/s].
struct SlipRates {
  double dkappa_dt;  ///< dκ'/dt [1/s]
  double dalpha_dt;  ///< dα'/dt [1/s]
};

/// Partial derivatives of SlipRates for the driveline Jacobian.
struct SlipRateJacobian {
  double dkappa_dkappa;  ///< ∂(dκ'/dt)/∂κ' = −V_r/σ_κ [1/s]
  double dkappa_domega;  ///< ∂(dκ'/dt)/∂ω = R_e/σ_κ [1/rad]
  double dkappa_dvx;     ///< ∂(dκ'/dt)/∂V_x = −(1 + V_r'·κ')/σ_κ [1/m]
  double dalpha_dalpha;  ///< ∂(dα'/dt)/∂α' = −V_r/σ_α [1/s]
  double dalpha_dvy;     ///< ∂(dα'/dt)/∂V_y = −1/σ_α [1/m]
  double dalpha_dvx;     ///< ∂(dα'/dt)/∂V_x = −V_r'·α'/σ_α [1/m]
};

/// dκ'/dt, dα'/dt at transient slips (κ', α'), wheel-centre velocities V_x, V_y [m/s] (wheel
/// frame), wheel spin ω [rad/s], rolling radius R_e [m], relaxation lengths σ_κ, σ_α [m] (> 0).
SlipRates TransientSlipRates(double kappa_t, double alpha_t, double vx_m_s, double vy_m_s,
                             double omega_rad_s, double re_m, double sigma_kappa_m,
                             double sigma_alpha_m, double v_low_m_s = kDefaultLowSpeed_m_s);

/// The partial derivatives of TransientSlipRates at the same arguments.
SlipRateJacobian TransientSlipJacobian(double kappa_t, double alpha_t, double vx_m_s, double vy_m_s,
                                       double omega_rad_s, double re_m, double sigma_kappa_m,
                                       double sigma_alpha_m,
                                       double v_low_m_s = kDefaultLowSpeed_m_s);

/// Steady slip ratio κ = (ω·R_e − V_x)/V_r(V_x) [-] (the fixed point of the κ' equation).
double SteadySlipRatio(double omega_rad_s, double re_m, double vx_m_s,
                       double v_low_m_s = kDefaultLowSpeed_m_s);

/// Steady slip angle α = atan(−V_y/V_r(V_x)) [rad] (tyre_model.h sign).
double SteadySlipAngle_rad(double vx_m_s, double vy_m_s, double v_low_m_s = kDefaultLowSpeed_m_s);

/// Pacejka's low-speed damping (Tire and Vehicle Dynamics, 3rd ed., ch. 7, "low speed"): the
/// slip fed to the Magic Formula becomes s'' = s' + k(V_x)·V_s/K, with
/// k(V_x) = ½·k0·(1 + cos(π·|V_x|/v_low)) below v_low and 0 above, so that the force gains a
/// damping term k·V_s that vanishes smoothly at v_low. slip_velocity_m_s is V_sx (or V_sy),
/// slip_stiffness_N is K_xκ (or the cornering stiffness), damping_N_s_m is k0 >= 0 (0: off).
double LowSpeedDampedSlip(double slip_t, double slip_velocity_m_s, double vx_m_s,
                          double slip_stiffness_N, double damping_N_s_m,
                          double v_low_m_s = kDefaultLowSpeed_m_s);

}  // namespace awdsim
