// CONVENTIONS: step functions do not allocate. The existing control and the torque-share
// hand-over around pi_scheduled, over all their modes (normal, slip, brake, ABS; pressure
// control and handed over).

#include "common/test/allocation_counter.h"

#include <gtest/gtest.h>

#include <memory>

#include "controllers/controller.h"

namespace awdsim {
namespace {

TEST(ControllersNoAllocation, ExistingAndHandoverSteps) {
  ControllerParams p;
  p.type = "pi_scheduled";
  p.setpoint_source = "torque_share";
  p.ecu_torque_ratio = 2.781;
  p.design_pump_capacity_m3_rad = 0.7e-6;
  std::unique_ptr<Controller> handover = MakeController(p);
  p.type = "existing";
  std::unique_ptr<Controller> existing = MakeController(p);
  EcuInputs in;
  in.vehicle_speed_m_s = 10.0;
  in.engine_torque_Nm = 200.0;
  in.accelerator = 0.5;
  in.pressure_measured_Pa = 1.0e6;
  const long before = test::AllocationCount();
  for (int k = 0; k < 400; ++k) {
    const double front_slip = (k / 50) % 2 == 0 ? 0.0 : 0.3;  // hand-over on front slip
    const double front = 10.0 * (1.0 + front_slip) / p.ecu_wheel_radius_m;
    in.wheel_speed_rad_s = {front, front, 10.0 / p.ecu_wheel_radius_m, 10.0 / p.ecu_wheel_radius_m};
    in.time_s = 0.01 * k;
    in.slip_speed_rad_s = (k / 100) % 2 == 0 ? 0.4 : 8.0;  // existing's slip mode
    in.brake_light = k >= 300 && k < 350;
    in.abs_active = k >= 350;
    handover->Step(in);
    existing->Step(in);
  }
  EXPECT_EQ(test::AllocationCount(), before);
}

}  // namespace
}  // namespace awdsim
