# Shared compile options and helpers for awdsim targets.

add_library(awdsim_warnings INTERFACE)
target_compile_options(awdsim_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                 -Wconversion -Wno-sign-conversion)

if(AWDSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# awdsim_library(NAME SOURCES... DEPS ...): one static library per subsystem, its folder the
# include root (so code includes "coupling/clutch_pack.h").
function(awdsim_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARG_DEPS} PRIVATE awdsim_warnings ${ARG_PRIVATE_DEPS})
endfunction()

# awdsim_test(NAME SOURCES... DEPS ...): a GoogleTest executable registered with CTest.
function(awdsim_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest_main GTest::gmock
                                        awdsim_warnings)
  target_compile_definitions(${name} PRIVATE AWDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "AWDSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()
