// The dense LU of numerics/dense_lu.h and its CVODE wrappers (numerics/cvode_dense_lu.h),
// against SUNDIALS' own dense LU, against the residual bound of partial pivoting, and in CVODE
// on a stiff linear system with a closed-form solution.
#include "numerics/dense_lu.h"

#include <gtest/gtest.h>
#include <sundials/sundials_dense.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "numerics/cvode_solver.h"

namespace awdsim {
namespace {

// an n×n matrix like a driveline Newton matrix I − γ·J: identity plus a sparse random part
// (about a fifth of the off-diagonal entries), seeded
Eigen::MatrixXd SparseNewtonLike(int n, unsigned seed, double gamma = 0.7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> value(-3.0, 3.0);
  std::uniform_int_distribution<int> pick(0, 4);
  Eigen::MatrixXd a = Eigen::MatrixXd::Identity(n, n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      if (i == j || pick(rng) == 0) a(i, j) -= gamma * value(rng);
    }
  }
  return a;
}

TEST(DenseLu, SolvesWithinThePartialPivotingBound) {
  // backward stability of LU with partial pivoting: ‖A·x − b‖ ≤ c·n·ε·‖A‖·‖x‖ with a modest
  // growth factor for these matrices; c = 10 leaves room for the growth factor (measured ≤ 4)
  const double eps = std::numeric_limits<double>::epsilon();
  for (int n : {1, 2, 3, 7, 23, 27, 40}) {
    for (unsigned seed = 1; seed <= 20; ++seed) {
      const Eigen::MatrixXd a = SparseNewtonLike(n, seed);
      const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
      Eigen::MatrixXd lu = a;
      std::vector<int> pivots(static_cast<std::size_t>(n));
      ASSERT_EQ(DenseLuFactor(lu.data(), n, pivots.data()), 0) << "n " << n << " seed " << seed;
      Eigen::VectorXd x = b;
      DenseLuSolve(lu.data(), n, pivots.data(), x.data());
      const double bound =
          10.0 * n * eps * a.lpNorm<Eigen::Infinity>() * x.lpNorm<Eigen::Infinity>();
      EXPECT_LE((a * x - b).lpNorm<Eigen::Infinity>(), bound) << "n " << n << " seed " << seed;
    }
  }
}

TEST(DenseLu, AgreesWithSundialsDenseLu) {
  // the same algorithm (pivot: first largest magnitude; multipliers by the pivot's inverse):
  // the same pivots, and factors and solutions equal to rounding (1e-13 relative allows for a
  // compiler contracting a multiply-add in one of the two builds)
  const int n = 27;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const Eigen::MatrixXd a = SparseNewtonLike(n, seed);
    Eigen::MatrixXd lu = a;
    std::vector<int> pivots(n);
    ASSERT_EQ(DenseLuFactor(lu.data(), n, pivots.data()), 0);

    realtype** s = SUNDlsMat_newDenseMat(n, n);  // column pointers over one column-major block
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) s[j][i] = a(i, j);
    std::vector<sunindextype> s_pivots(n);
    ASSERT_EQ(SUNDlsMat_denseGETRF(s, n, n, s_pivots.data()), 0);
    double worst = 0.0;
    for (int j = 0; j < n; ++j) {
      EXPECT_EQ(pivots[static_cast<std::size_t>(j)], s_pivots[static_cast<std::size_t>(j)]);
      for (int i = 0; i < n; ++i) {
        worst = std::max(worst, std::abs(lu(i, j) - s[j][i]) / std::max(1.0, std::abs(s[j][i])));
      }
    }
    EXPECT_LE(worst, 1e-13) << "seed " << seed;

    Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(n, 1.0, -1.0);
    std::vector<realtype> sx(x.data(), x.data() + n);
    DenseLuSolve(lu.data(), n, pivots.data(), x.data());
    SUNDlsMat_denseGETRS(s, n, s_pivots.data(), sx.data());
    for (int i = 0; i < n; ++i)
      EXPECT_NEAR(x[i], sx[static_cast<std::size_t>(i)], 1e-13 * std::max(1.0, std::abs(x[i])));
    SUNDlsMat_destroyMat(s);
  }
}

TEST(DenseLu, ReportsASingularColumnAndNonFiniteEntries) {
  Eigen::MatrixXd a = SparseNewtonLike(5, 3);
  a.col(2) = 2.0 * a.col(0) - a.col(1);  // rank 4: column 2 eliminates to zero
  std::vector<int> pivots(5);
  Eigen::MatrixXd lu = a;
  EXPECT_EQ(DenseLuFactor(lu.data(), 5, pivots.data()), 3);

  lu = Eigen::MatrixXd::Zero(4, 4);
  EXPECT_EQ(DenseLuFactor(lu.data(), 4, pivots.data()), 1);

  for (double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    lu = SparseNewtonLike(5, 4);
    lu(3, 1) = bad;
    EXPECT_EQ(DenseLuFactor(lu.data(), 5, pivots.data()), -1);
  }
}

// y' = A·y with A = V·diag(λ)·V⁻¹, eigenvalues from −1 to −1e5 (stiff), so
// y(t) = V·diag(e^{λt})·V⁻¹·y0 in closed form
class StiffLinear final : public OdeSystem {
 public:
  StiffLinear() {
    const int n = 6;
    Eigen::MatrixXd v = SparseNewtonLike(n, 11, 0.3);
    lambda_.resize(n);
    lambda_ << -1.0, -10.0, -100.0, -1e3, -1e4, -1e5;
    v_ = v;
    v_inv_ = v.inverse();
    a_ = v_ * lambda_.asDiagonal() * v_inv_;
  }
  int Size() const override { return static_cast<int>(a_.rows()); }
  void Rhs(double, const Eigen::Ref<const Eigen::VectorXd>& y,
           Eigen::Ref<Eigen::VectorXd> ydot) override {
    ydot.noalias() = a_ * y;
  }
  void Jacobian(double, const Eigen::Ref<const Eigen::VectorXd>&,
                Eigen::Ref<Eigen::MatrixXd> jac) override {
    jac = a_;
  }
  Eigen::VectorXd Exact(double t, const Eigen::VectorXd& y0) const {
    return v_ * (lambda_ * t).array().exp().matrix().asDiagonal() * v_inv_ * y0;
  }

 private:
  Eigen::MatrixXd a_, v_, v_inv_;
  Eigen::VectorXd lambda_;
};

TEST(CvodeDenseLu, IntegratesAStiffLinearSystemLikeSundialsDense) {
  StiffLinear system;
  const Eigen::VectorXd y0 = Eigen::VectorXd::LinSpaced(6, 1.0, 2.0);
  CvodeStats stats[2];
  Eigen::VectorXd y_end[2];
  const CvodeLinearSolver kinds[2] = {CvodeLinearSolver::kDenseLu,
                                      CvodeLinearSolver::kSundialsDense};
  for (int k = 0; k < 2; ++k) {
    CvodeOptions options;
    options.relative_tolerance = 1e-9;
    options.absolute_tolerance = Eigen::VectorXd::Constant(6, 1e-12);
    options.linear_solver = kinds[k];
    CvodeSolver solver(&system, 0.0, y0, options);
    double worst = 0.0;
    for (int i = 1; i <= 200; ++i) {
      const double t = 0.01 * i;
      solver.AdvanceTo(t);
      const Eigen::VectorXd exact = system.Exact(t, y0);
      worst = std::max(worst, (solver.state() - exact).lpNorm<Eigen::Infinity>() /
                                  exact.lpNorm<Eigen::Infinity>());
    }
    // rtol 1e-9: the global error stays within a few hundred rtol over 2 s
    EXPECT_LT(worst, 1e-6) << "solver " << k;
    stats[k] = solver.Stats();
    y_end[k] = solver.state();
  }
  // the same pivots and the same operations: the same steps, and states equal to rounding
  EXPECT_EQ(stats[0].steps, stats[1].steps);
  EXPECT_EQ(stats[0].linear_solver_setups, stats[1].linear_solver_setups);
  EXPECT_EQ(stats[0].nonlinear_iterations, stats[1].nonlinear_iterations);
  EXPECT_GT(stats[0].linear_solver_setups, 0);
  EXPECT_LT((y_end[0] - y_end[1]).lpNorm<Eigen::Infinity>(),
            1e-12 * y_end[1].lpNorm<Eigen::Infinity>());
}

}  // namespace
}  // namespace awdsim
