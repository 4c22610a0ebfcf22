// CvodeSolver's stepping allocates nothing through operator new once it is built (CONVENTIONS:
// "the stepping loop allocates nothing; a test can count that"): the right-hand-side and
// Jacobian callbacks, AdvanceTo, Reinit, and the linear solver's setup and solve, with either
// linear solver. Only operator new is counted (common/test/allocation_counter.h replaces it for
// this test binary): CVODE's own malloc calls and Eigen's heap storage (std::malloc) are not
// seen, so for the default linear solver this rests on Eigen's documented behaviour that
// PartialPivLU::compute and solve into storage of the same size do not reallocate.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>

#include "common/test/allocation_counter.h"
#include "numerics/cvode_solver.h"

namespace awdsim {
namespace {

// a damped two-mass chain with a stiff coupling (eigenvalues to ~ -1e4): enough Newton work
// that CVODE sets up and solves its linear systems many times
class Chain final : public OdeSystem {
 public:
  int Size() const override { return 4; }
  void Rhs(double, const Eigen::Ref<const Eigen::VectorXd>& y,
           Eigen::Ref<Eigen::VectorXd> ydot) override {
    const double spring = 1e6 * (y[0] - y[2]) + 50.0 * (y[1] - y[3]);
    ydot[0] = y[1];
    ydot[1] = -spring - 1.0 * y[0];
    ydot[2] = y[3];
    ydot[3] = spring / 10.0 - 0.1 * y[3];
  }
  void Jacobian(double, const Eigen::Ref<const Eigen::VectorXd>&,
                Eigen::Ref<Eigen::MatrixXd> jac) override {
    jac(0, 1) = 1.0;
    jac(1, 0) = -1e6 - 1.0;
    jac(1, 1) = -50.0;
    jac(1, 2) = 1e6;
    jac(1, 3) = 50.0;
    jac(2, 3) = 1.0;
    jac(3, 0) = 1e5;
    jac(3, 1) = 5.0;
    jac(3, 2) = -1e5;
    jac(3, 3) = -5.0 - 0.1;
  }
};

TEST(CvodeSolver, SteppingAllocatesNothing) {
  for (CvodeLinearSolver kind : {CvodeLinearSolver::kDenseLu, CvodeLinearSolver::kSundialsDense}) {
    Chain system;
    CvodeOptions options;
    options.relative_tolerance = 1e-6;
    options.absolute_tolerance = Eigen::VectorXd::Constant(4, 1e-9);
    options.linear_solver = kind;
    Eigen::VectorXd y0(4);
    y0 << 1e-3, 0.0, 0.0, 0.0;
    CvodeSolver solver(&system, 0.0, y0, options);
    solver.AdvanceTo(1e-3);  // CVODE's first step and first setup
    const long before = test::AllocationCount();
    for (int k = 2; k <= 500; ++k) {
      if (k % 50 == 0) solver.Reinit((k - 1) * 1e-3);  // a restart, as at a needle step
      solver.AdvanceTo((k - 0.5) * 1e-3, k * 1e-3);
      solver.AdvanceTo(k * 1e-3);
    }
    EXPECT_EQ(test::AllocationCount() - before, 0);
    EXPECT_TRUE(solver.state().allFinite());
    EXPECT_GT(solver.Stats().linear_solver_setups, 10);
  }
}

}  // namespace
}  // namespace awdsim
