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

# controller.type: plugin from the command line (byte identity, load and run faults)
awdsim_test(plugin_cli_test SOURCES plugin_cli_test.cc DEPS awdsim_common)
target_compile_definitions(plugin_cli_test PRIVATE AWDSIM_EXE="$<TARGET_FILE:awdsim>"
  ${AWDSIM_FAULT_PLUGIN_DEFS}
  AWDSIM_PLUGIN_PI="$<TARGET_FILE:awdsim_plugin_pi>"
  AWDSIM_PLUGIN_BUILTIN_PI="$<TARGET_FILE:awdsim_plugin_builtin_pi>")
add_dependencies(plugin_cli_test awdsim awdsim_plugin_pi awdsim_plugin_builtin_pi
                 plugin_fault_healthy plugin_fault_no_symbol plugin_fault_wrong_abi
                 plugin_fault_create_null plugin_fault_step_status plugin_fault_step_nan
                 plugin_fault_step_inf plugin_fault_throwing)
awdsim_test(sweep_cli_test SOURCES sweep_cli_test.cc DEPS awdsim_common)
target_compile_definitions(sweep_cli_test PRIVATE AWDSIM_EXE="$<TARGET_FILE:awdsim>")
add_dependencies(sweep_cli_test awdsim)
