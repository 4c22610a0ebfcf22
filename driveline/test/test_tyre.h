#pragma once
// A simple tyre for the driveline tests, so they do not depend on the Magic Formula tyre:
// F_x = μ·F_z·sin(C·atan(B·κ)), F_y = μ·F_z·sin(C·atan(B·α)) (no combined slip), constant
// rolling radius and relaxation lengths. Slip stiffness B·C·μ·F_z (16·F_z, 64 kN at 4 kN).

#include <cmath>

#include "tyres/tyre_model.h"

namespace awdsim::test {

class SaturatingTyre final : public TyreModel {
 public:
  static constexpr double kB = 10.0;            // stiffness factor
  static constexpr double kC = 1.6;             // shape factor
  static constexpr double kRadius_m = 0.31;     // R_e
  static constexpr double kSigmaKappa_m = 0.2;  // σ_κ
  static constexpr double kSigmaAlpha_m = 0.4;  // σ_α

  TyreForces Forces(const TyreInput& in) const override {
    const double d_N = in.mu_road * in.fz_N;
    TyreForces f;
    f.fx_N = d_N * std::sin(kC * std::atan(kB * in.kappa));
    f.fy_N = d_N * std::sin(kC * std::atan(kB * in.alpha_rad));
    return f;
  }
  double EffectiveRollingRadius_m(double /*fz_N*/) const override { return kRadius_m; }
  double LongitudinalRelaxationLength_m(double /*fz_N*/) const override { return kSigmaKappa_m; }
  double LateralRelaxationLength_m(double /*fz_N*/) const override { return kSigmaAlpha_m; }
};

}  // namespace awdsim::test
