# libFuzzer targets (clang only): -DAWDSIM_BUILD_FUZZ=ON with CC=clang CXX=clang++.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "AWDSIM_BUILD_FUZZ needs clang (libFuzzer); configure with CXX=clang++")
endif()

set(AWDSIM_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
# the code under test gets coverage instrumentation and the same sanitizers
target_compile_options(awdsim_scenarios PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                                                -fno-sanitize-recover=undefined
                                                -fno-omit-frame-pointer)

add_executable(scenario_loader_fuzzer scenario_loader_fuzzer.cc)
target_compile_options(scenario_loader_fuzzer PRIVATE ${AWDSIM_FUZZ_FLAGS})
target_link_options(scenario_loader_fuzzer PRIVATE ${AWDSIM_FUZZ_FLAGS})
target_link_libraries(scenario_loader_fuzzer PRIVATE awdsim_scenarios awdsim_warnings)

# the DBC reader and signal codec (can/)
target_compile_options(awdsim_can PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                                          -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_executable(dbc_fuzzer dbc_fuzzer.cc)
target_compile_options(dbc_fuzzer PRIVATE ${AWDSIM_FUZZ_FLAGS})
target_link_options(dbc_fuzzer PRIVATE ${AWDSIM_FUZZ_FLAGS})
target_link_libraries(dbc_fuzzer PRIVATE awdsim_can awdsim_warnings)
