add_executable(awdsim_bench bench_scenarios.cc)
target_link_libraries(awdsim_bench PRIVATE awdsim_sim benchmark::benchmark)
target_compile_definitions(awdsim_bench PRIVATE AWDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
