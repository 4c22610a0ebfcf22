awdsim_library(awdsim_controllers
  SOURCES controller_factory.cc ecu_signals.cc existing_controller.cc gain_schedule.cc
          open_loop_controller.cc p_controller.cc pi_controller.cc pi_scheduled_controller.cc
          setpoint.cc setpoint_handover.cc three_point_controller.cc
  DEPS awdsim_common)

if(AWDSIM_BUILD_TESTS)
  awdsim_test(controllers_test
    SOURCES test/pi_controller_test.cc test/gain_schedule_test.cc
            test/pi_scheduled_controller_test.cc test/three_point_controller_test.cc
            test/p_controller_test.cc test/ecu_signals_test.cc test/existing_controller_test.cc
            test/setpoint_test.cc test/no_allocation_test.cc
    DEPS awdsim_controllers Eigen3::Eigen)
endif()
