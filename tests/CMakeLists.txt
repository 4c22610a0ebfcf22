# Tests that cross subsystems: whole bench scenarios against closed forms, convergence, and the
# command line.
awdsim_test(scenario_tests
  SOURCES bench_closed_form_test.cc bench_controllers_test.cc bench_pi_test.cc convergence_test.cc
  DEPS awdsim_sim)

awdsim_test(car_tests SOURCES car_test.cc car_controllers_test.cc DEPS awdsim_sim)

awdsim_test(design_test SOURCES design_command_test.cc DEPS awdsim_design)

awdsim_test(cli_test SOURCES cli_test.cc DEPS awdsim_common)
target_compile_definitions(cli_test PRIVATE AWDSIM_EXE="$<TARGET_FILE:awdsim>")
add_dependencies(cli_test awdsim)
