// Transient slip: the relaxation ODE reaches the steady slip with time constant σ/|V_x|
// (integrated here and compared with the closed form), stays finite at standstill, and its
// Jacobian agrees with finite differences.

#include "tyres/transient_slip.h"

#include <cmath>

#include <gtest/gtest.h>

namespace awdsim {
namespace {

constexpr double kSigmaKappa_m = 0.2272;  // σ_κ of the TNO file at 4 kN
constexpr double kSigmaAlpha_m = 0.3382;  // σ_α of the TNO file at 4 kN
constexpr double kRe_m = 0.3041;          // R_e of the TNO file at 4 kN

TEST(TransientSlip, ApproachesSteadySlipWithTimeConstantSigmaOverSpeed) {
  const double vx = 10.0, vy = -0.4;
  const double omega = vx * 1.05 / kRe_m;  // steady κ = 0.05
  const double kappa_ss = SteadySlipRatio(omega, kRe_m, vx);
  const double alpha_ss = -vy / vx;  // α' is tan α'
  ASSERT_NEAR(kappa_ss, 0.05, 1e-15);
  const double tau_k = kSigmaKappa_m / vx, tau_a = kSigmaAlpha_m / vx;
  // classical RK4 with h = τ_κ/200: global error ~ (h/τ)^4 ≈ 6e-10 relative
  const double h = tau_k / 200.0;
  double k = 0.0, a = 0.0, t = 0.0;
  const auto rates = [&](double kk, double aa) {
    return TransientSlipRates(kk, aa, vx, vy, omega, kRe_m, kSigmaKappa_m, kSigmaAlpha_m);
  };
  for (int i = 0; i < 1000; ++i) {  // 5 τ_κ
    const SlipRates r1 = rates(k, a);
    const SlipRates r2 = rates(k + 0.5 * h * r1.dkappa_dt, a + 0.5 * h * r1.dalpha_dt);
    const SlipRates r3 = rates(k + 0.5 * h * r2.dkappa_dt, a + 0.5 * h * r2.dalpha_dt);
    const SlipRates r4 = rates(k + h * r3.dkappa_dt, a + h * r3.dalpha_dt);
    k += h / 6.0 * (r1.dkappa_dt + 2.0 * r2.dkappa_dt + 2.0 * r3.dkappa_dt + r4.dkappa_dt);
    a += h / 6.0 * (r1.dalpha_dt + 2.0 * r2.dalpha_dt + 2.0 * r3.dalpha_dt + r4.dalpha_dt);
    t += h;
    if (i == 199) {  // t = τ_κ: 1 − 1/e of the way
      EXPECT_NEAR(k, kappa_ss * (1.0 - std::exp(-1.0)), 1e-9 * kappa_ss);
    }
  }
  EXPECT_NEAR(k, kappa_ss * (1.0 - std::exp(-t / tau_k)), 1e-9 * kappa_ss);
  EXPECT_NEAR(a, alpha_ss * (1.0 - std::exp(-t / tau_a)), 1e-9 * alpha_ss);
}

TEST(TransientSlip, FiniteAndDecayingAtStandstill) {
  // V_x = 0, wheel locked: no slip velocity, the slip decays at rate V_r(0)/σ = v_low/(2σ)
  const SlipRates r =
      TransientSlipRates(0.3, -0.2, 0.0, 0.0, 0.0, kRe_m, kSigmaKappa_m, kSigmaAlpha_m);
  EXPECT_TRUE(std::isfinite(r.dkappa_dt) && std::isfinite(r.dalpha_dt));
  EXPECT_DOUBLE_EQ(r.dkappa_dt, -0.5 * 0.3 / kSigmaKappa_m);
  EXPECT_DOUBLE_EQ(r.dalpha_dt, 0.5 * 0.2 / kSigmaAlpha_m);
  // spinning wheel at standstill: the slip grows towards V_sx/V_r(0), bounded
  EXPECT_DOUBLE_EQ(SteadySlipRatio(5.0, kRe_m, 0.0), 5.0 * kRe_m / 0.5);
  EXPECT_DOUBLE_EQ(SteadySlipAngle_rad(0.0, 0.0), 0.0);
}

TEST(TransientSlip, SteadySlipIsExactAboveTheLowSpeed) {
  EXPECT_DOUBLE_EQ(SteadySlipRatio(40.0, kRe_m, 12.0), (40.0 * kRe_m - 12.0) / 12.0);
  EXPECT_DOUBLE_EQ(SteadySlipRatio(-40.0, kRe_m, -12.0), (-40.0 * kRe_m + 12.0) / 12.0);
  EXPECT_DOUBLE_EQ(SteadySlipAngle_rad(12.0, -1.0), std::atan(1.0 / 12.0));
}

TEST(TransientSlip, SpeedFloorIsContinuouslyDifferentiable) {
  const double v_low = 1.0;
  for (double edge : {-v_low, v_low}) {
    const double below = edge * (1.0 - 1e-12), above = edge * (1.0 + 1e-12);
    EXPECT_NEAR(RegularisedSpeed_m_s(below, v_low), RegularisedSpeed_m_s(above, v_low), 1e-11);
    EXPECT_NEAR(RegularisedSpeedSlope(below, v_low), RegularisedSpeedSlope(above, v_low), 1e-11);
  }
  EXPECT_DOUBLE_EQ(RegularisedSpeed_m_s(0.0, v_low), 0.5 * v_low);
  EXPECT_DOUBLE_EQ(RegularisedSpeedSlope(0.0, v_low), 0.0);
}

TEST(TransientSlip, JacobianMatchesFiniteDifferences) {
  // the rates are affine in κ', α', ω, V_y and at most quadratic in V_x on each side of
  // ±v_low, so central differences are exact up to round-off (~ eps·|rate|/h)
  const double h = 1e-6;
  for (double vx : {-7.0, -0.3, 0.0, 0.4, 5.0}) {
    const double k = 0.07, a = -0.03, vy = 0.2, w = 20.0;
    const auto rates = [&](double kk, double aa, double vxx, double vyy, double ww) {
      return TransientSlipRates(kk, aa, vxx, vyy, ww, kRe_m, kSigmaKappa_m, kSigmaAlpha_m);
    };
    const SlipRateJacobian j =
        TransientSlipJacobian(k, a, vx, vy, w, kRe_m, kSigmaKappa_m, kSigmaAlpha_m);
    const double tol = 1e-6;
    EXPECT_NEAR(
        j.dkappa_dkappa,
        (rates(k + h, a, vx, vy, w).dkappa_dt - rates(k - h, a, vx, vy, w).dkappa_dt) / (2 * h),
        tol);
    EXPECT_NEAR(
        j.dkappa_domega,
        (rates(k, a, vx, vy, w + h).dkappa_dt - rates(k, a, vx, vy, w - h).dkappa_dt) / (2 * h),
        tol);
    EXPECT_NEAR(
        j.dkappa_dvx,
        (rates(k, a, vx + h, vy, w).dkappa_dt - rates(k, a, vx - h, vy, w).dkappa_dt) / (2 * h),
        tol);
    EXPECT_NEAR(
        j.dalpha_dalpha,
        (rates(k, a + h, vx, vy, w).dalpha_dt - rates(k, a - h, vx, vy, w).dalpha_dt) / (2 * h),
        tol);
    EXPECT_NEAR(
        j.dalpha_dvy,
        (rates(k, a, vx, vy + h, w).dalpha_dt - rates(k, a, vx, vy - h, w).dalpha_dt) / (2 * h),
        tol);
    EXPECT_NEAR(
        j.dalpha_dvx,
        (rates(k, a, vx + h, vy, w).dalpha_dt - rates(k, a, vx - h, vy, w).dalpha_dt) / (2 * h),
        tol);
  }
}

TEST(TransientSlip, LowSpeedDampingFadesOutAtTheLowSpeed) {
  // k0 = 1000 N·s/m at standstill adds k0·V_s/K to the slip; nothing at and above v_low
  EXPECT_DOUBLE_EQ(LowSpeedDampedSlip(0.01, 0.2, 0.0, 86760.0, 1000.0),
                   0.01 + 1000.0 * 0.2 / 86760.0);
  EXPECT_DOUBLE_EQ(LowSpeedDampedSlip(0.01, 0.2, 1.0, 86760.0, 1000.0), 0.01);
  EXPECT_DOUBLE_EQ(LowSpeedDampedSlip(0.01, 0.2, 0.3, 86760.0, 0.0), 0.01);
}

}  // namespace
}  // namespace awdsim
