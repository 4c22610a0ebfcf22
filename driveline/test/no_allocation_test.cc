// The driveline's Rhs, Jacobian, Evaluate and SetInputs allocate nothing (CONVENTIONS: "the
// stepping loop allocates nothing; a test can count that"). This file replaces the global
// operator new for the whole test binary to count allocations.

#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "driveline/driveline_model.h"
#include "driveline/test/test_tyre.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* ptr = std::malloc(size == 0 ? 1 : size)) return ptr;
  throw std::bad_alloc();
}
// out of line: inlined into a caller, GCC pairs the caller's `new` with this `free` and warns
// (-Wmismatched-new-delete), though the pair is consistent
[[gnu::noinline]] void operator delete(void* ptr) noexcept { std::free(ptr); }
[[gnu::noinline]] void operator delete(void* ptr, std::size_t /*size*/) noexcept { std::free(ptr); }

namespace awdsim {
namespace {

TEST(DrivelineModel, RhsJacobianAndEvaluateAllocateNothing) {
  for (CouplingType type : {CouplingType::kHaldex, CouplingType::kLocked, CouplingType::kOpen,
                            CouplingType::kViscous}) {
    DrivelineParams p;
    p.coupling_type = type;
    const CouplingParams c;
    const test::SaturatingTyre tyre;
    DrivelineModel model(p, c, tyre, tyre);
    DrivelineInputs in;
    for (WheelGround& g : in.ground) {
      g.vx_m_s = 12.0;
      g.fz_N = 4000.0;
    }
    model.SetInputs(in);
    const Eigen::VectorXd y = model.SteadyRollingState(12.0, 1000.0);
    Eigen::VectorXd ydot = Eigen::VectorXd::Zero(model.Size());
    Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(model.Size(), model.Size());
    double sum = 0.0;
    const long before = g_allocations.load();
    for (int i = 0; i < 10; ++i) {
      in.throttle = 0.1 * i;
      model.SetInputs(in);
      model.Rhs(0.0, y, ydot);
      model.Jacobian(0.0, y, jac);
      sum += model.Evaluate(y).engine_torque_Nm + ydot[0] + jac(0, 0);
    }
    EXPECT_EQ(g_allocations.load() - before, 0);
    EXPECT_TRUE(std::isfinite(sum));
  }
}

}  // namespace
}  // namespace awdsim
