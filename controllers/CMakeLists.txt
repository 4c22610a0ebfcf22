awdsim_library(awdsim_controllers
  SOURCES controller_factory.cc open_loop_controller.cc pi_controller.cc
  DEPS awdsim_common)

if(AWDSIM_BUILD_TESTS)
  awdsim_test(controllers_test SOURCES test/pi_controller_test.cc DEPS awdsim_controllers)
endif()
