# awdsim_bench: the bench scenarios (bench_scenarios.cc) and the car's macro step split into its
# parts (bench_car.cc, which also builds a bare ODE world and so links ODE itself)
add_executable(awdsim_bench bench_scenarios.cc bench_car.cc)
target_link_libraries(awdsim_bench PRIVATE awdsim_sim PkgConfig::ODE benchmark::benchmark)
target_compile_definitions(awdsim_bench PRIVATE AWDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
