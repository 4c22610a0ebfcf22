# awdsim_bench: the bench scenarios (bench_scenarios.cc), the car's macro step split into its
# parts (bench_car.cc, which also builds a bare ODE world and so links ODE itself) and one
# controller step per built-in, through the plugin ABI and as an FMU (bench_controllers.cc)
add_executable(awdsim_bench bench_scenarios.cc bench_car.cc bench_controllers.cc)
target_link_libraries(awdsim_bench PRIVATE awdsim_sim PkgConfig::ODE benchmark::benchmark)
target_compile_definitions(awdsim_bench PRIVATE AWDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  AWDSIM_PLUGIN_PI="$<TARGET_FILE:awdsim_plugin_pi>"
  AWDSIM_PLUGIN_BUILTIN_PI="$<TARGET_FILE:awdsim_plugin_builtin_pi>"
  AWDSIM_PI_FMU="${PROJECT_BINARY_DIR}/examples/fmu_pi/pi.fmu")
add_dependencies(awdsim_bench awdsim_plugin_pi awdsim_plugin_builtin_pi awdsim_pi_fmu)
