cmake_minimum_required(VERSION 3.22)
project(awdsim VERSION 0.1.0 LANGUAGES C CXX)

# awdsim: co-simulation of an AWD car with a Haldex limited-slip coupling.
# The libraries below are listed in dependency order; each may only link the ones above it.
#   awdsim_common       error types, schedules, small numeric helpers (no third-party deps)
#   awdsim_numerics     RAII wrapper around SUNDIALS CVODE
#   awdsim_coupling     hydraulic coupling, valve, clutch, sensor chain      (common)
#   awdsim_controllers  ECU-side controllers; see only ECU signals          (common)
#   awdsim_metrics      step-response metrics of logged signals              (common)
#   awdsim_output       CSV/JSON writers, atomic output folders              (common)
#   awdsim_scenarios    strict YAML scenario loader and field registry      (coupling, controllers)
#   awdsim_sim          co-simulation master, signal log, output writers    (all of the above)
#   awdsim              the command line                                    (sim, CLI11)
# vehicle/ (ODE), driveline/ and tyres/ join this chain with the car (issue 3).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(AWDSIM_BUILD_TESTS "Build the unit and scenario tests" ON)
option(AWDSIM_BUILD_BENCH "Build the Google Benchmark suite in bench/" ON)
option(AWDSIM_BUILD_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(AWDSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

include(cmake/awdsim_options.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SUNDIALS 6 REQUIRED COMPONENTS cvode)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)

if(AWDSIM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

add_subdirectory(common)
add_subdirectory(numerics)
add_subdirectory(coupling)
add_subdirectory(controllers)
add_subdirectory(metrics)
add_subdirectory(output)
add_subdirectory(scenarios)
if(AWDSIM_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
