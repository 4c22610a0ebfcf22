# awdsim_coupling: the Haldex coupling's components (thesis ch. 3, 6.1) as small stateless or
# fixed-size classes; the co-simulation master composes them. No solver or ODE dependency.
awdsim_library(awdsim_coupling
  SOURCES
    clutch_pack.cc
    differential_pump.cc
    hydraulic_circuit.cc
    needle_valve.cc
    pressure_sensor_chain.cc
    stepper_motor.cc
    valve_actuator.cc
    valve_table.cc
  DEPS awdsim_common)

if(AWDSIM_BUILD_TESTS)
  awdsim_test(coupling_test
    SOURCES
      test/clutch_pack_test.cc
      test/differential_pump_test.cc
      test/hydraulic_circuit_test.cc
      test/needle_valve_test.cc
      test/no_allocation_test.cc
      test/pressure_sensor_chain_test.cc
      test/stepper_motor_test.cc
      test/valve_actuator_test.cc
      test/valve_table_test.cc
    DEPS awdsim_coupling)
endif()
