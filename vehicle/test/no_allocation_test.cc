// Chassis::Step allocates nothing after the first step (CONVENTIONS: "the stepping loop
// allocates nothing; a test can count that"). ODE allocates with malloc, not operator new, so
// this file interposes malloc/calloc/realloc for the whole test binary (forwarding to glibc's
// __libc_* entry points) and counts the calls. ODE reserves its step arena in the first
// dWorldStep and reuses it.

#include <atomic>
#include <cmath>
#include <cstddef>

#include <gtest/gtest.h>

#include "vehicle/chassis.h"

// AddressSanitizer owns malloc itself: interposing it there crashes the binary, so the count
// runs in the ordinary builds only (CI runs both)
#if defined(__SANITIZE_ADDRESS__)
#define AWDSIM_COUNT_MALLOC 0
#else
#define AWDSIM_COUNT_MALLOC 1
#endif

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

#if AWDSIM_COUNT_MALLOC
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* ptr, std::size_t size);
}

extern "C" {
void* malloc(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(count, size);
}
void* realloc(void* ptr, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(ptr, size);
}
}
#endif

namespace awdsim {
namespace {

TEST(ChassisAllocation, SteppingAllocatesNothing) {
  if (!AWDSIM_COUNT_MALLOC) GTEST_SKIP() << "malloc is AddressSanitizer's in this build";
  const long at_start = g_allocations.load();
  Chassis car(VehicleParams{}, 1.0e-3);
  EXPECT_GT(g_allocations.load() - at_start, 0);  // the interposition sees ODE's mallocs
  car.SetInitialState(0.0, 0.0, 0.0, 20.0);
  std::array<TyreForces, 4> forces{};
  car.Step(forces);  // ODE sizes its step arena here

  const long before = g_allocations.load();
  double sum = 0.0;
  for (int i = 0; i < 2000; ++i) {
    car.SetSteeringWheelAngle(0.5 * std::sin(0.003 * i));
    const auto wheels = car.Wheels();
    for (int k = 0; k < 4; ++k) {
      forces[k].fx_N = 200.0;
      forces[k].fy_N = -3.0e4 * wheels[k].vy_m_s / wheels[k].vx_m_s;
    }
    car.Step(forces);
    sum += car.Speed_m_s() + car.YawRate_rad_s() + car.LongitudinalAccel_m_s2();
  }
  const long after = g_allocations.load();
  EXPECT_EQ(after - before, 0);
  EXPECT_TRUE(std::isfinite(sum));
}

}  // namespace
}  // namespace awdsim
