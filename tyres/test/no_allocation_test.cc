// Forces(), the radii, relaxation lengths and slip rates allocate nothing (CONVENTIONS: the
// stepping loop allocates nothing; a test can count that). The count comes from
// common/test/allocation_counter.h, which replaces operator new for this test binary.

#include <cstdlib>

#include <gtest/gtest.h>

#include "common/test/allocation_counter.h"

#include "tyres/magic_formula_tyre.h"
#include "tyres/test/tyre_test_util.h"
#include "tyres/transient_slip.h"

namespace awdsim {
namespace {

TEST(TyreNoAllocation, ForcesAndSlipRatesAllocateNothing) {
  const MagicFormulaTyre tyre(LoadTirFile(test::ShippedTirPath()));
  const long before = test::AllocationCount();
  double sum = 0.0;
  for (int i = 0; i < 1000; ++i) {
    TyreInput in;
    in.fz_N = 3000.0 + i;
    in.kappa = -0.5 + 0.001 * i;
    in.alpha_rad = 0.2 - 0.0004 * i;
    in.gamma_rad = 0.01;
    in.vx_m_s = 0.02 * i;
    in.mu_road = i % 2 == 0 ? 1.0 : 0.6;
    const TyreForces f = tyre.Forces(in);
    const double re = tyre.EffectiveRollingRadius_m(in.fz_N);
    const SlipRates r = TransientSlipRates(in.kappa, in.alpha_rad, in.vx_m_s, 0.1, 30.0, re,
                                           tyre.LongitudinalRelaxationLength_m(in.fz_N),
                                           tyre.LateralRelaxationLength_m(in.fz_N));
    sum += f.fx_N + f.fy_N + f.mz_Nm + r.dkappa_dt + r.dalpha_dt + tyre.LoadedRadius_m(in.fz_N) +
           tyre.RollingResistanceMoment_Nm(in, f.fx_N) + tyre.LongitudinalForce_N(in);
  }
  EXPECT_EQ(test::AllocationCount() - before, 0);
  EXPECT_TRUE(std::isfinite(sum));
}

}  // namespace
}  // namespace awdsim
