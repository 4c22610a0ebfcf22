// The coupling's components allocate nothing after construction (CONVENTIONS: "the stepping
// loop allocates nothing; a test can count that"). common/test/allocation_counter.h counts
// the allocations for the whole test binary.

#include <cmath>
#include <cstdlib>

#include <gtest/gtest.h>

#include "common/test/allocation_counter.h"

#include "coupling/clutch_pack.h"
#include "coupling/differential_pump.h"
#include "coupling/hydraulic_circuit.h"
#include "coupling/pressure_sensor_chain.h"
#include "coupling/valve_actuator.h"

namespace awdsim {
namespace {

TEST(CouplingComponents, SteppingAllocatesNothing) {
  const CouplingParams p;
  const DifferentialPump pump(p);
  const HydraulicCircuit circuit(p);
  const ClutchPack clutch(p);
  ValveActuator actuator(p);
  PressureSensorChain sensor(p);
  sensor.Reset(p.initial_pressure_Pa);

  const long before = test::AllocationCount();
  // 1 s of a crude master loop at the stepper period: command, tick, integrate, measure
  const double h_s = p.stepper_step_period_s;
  double pressure_Pa = p.initial_pressure_Pa;
  double angle_rad = 0.0;
  double torque_sum_Nm = 0.0;
  for (int i = 0; i < 1000; ++i) {
    const double omega_rad_s = 3.0 + std::sin(0.01 * i);
    if (i % 10 == 0) actuator.Command(1.0e12 + 1.0e9 * i, 45.0, i < 800);
    actuator.Tick();
    const double delta = actuator.Stiffness_Pa_s_m3(p.oil_temperature_degC);
    const double q = pump.Flow_m3_s(omega_rad_s, angle_rad);
    // implicit Euler in p (the rate is stiff at high δ⁻¹), one Newton step: the rate is linear
    const double rate = circuit.PressureRate_Pa_s(pressure_Pa, q, delta);
    const double jac = circuit.PressureRateDerivative_1_s(pressure_Pa, delta);
    pressure_Pa += h_s * rate / (1.0 - h_s * jac);
    angle_rad += h_s * omega_rad_s;
    torque_sum_Nm += clutch.Torque_Nm(pressure_Pa, omega_rad_s) +
                     clutch.TorqueDerivative_Nm_s_rad(pressure_Pa, omega_rad_s);
    if (i % 2 == 0) sensor.Sample(pressure_Pa);
  }
  const long after = test::AllocationCount();
  EXPECT_EQ(after - before, 0);
  EXPECT_TRUE(std::isfinite(torque_sum_Nm + sensor.Measured_Pa()));
}

}  // namespace
}  // namespace awdsim
