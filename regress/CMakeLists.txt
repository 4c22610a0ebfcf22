# awdsim_regress: regression suites (suite files, baselines, running and comparing them).
awdsim_library(awdsim_regress
  SOURCES suite.cc baseline.cc regress.cc run_compare.cc
  DEPS awdsim_sim awdsim_scenarios awdsim_metrics awdsim_output yaml-cpp)

if(AWDSIM_BUILD_TESTS)
  awdsim_test(regress_test SOURCES test/suite_test.cc test/baseline_test.cc test/regress_test.cc
    DEPS awdsim_regress)
endif()

# the command line: the repository's suite against regression/baseline.json (what CI keeps
# under regression), the worse-controller failure, --update, compare
if(AWDSIM_BUILD_TESTS)
  awdsim_test(regress_cli_test SOURCES test/regress_cli_test.cc DEPS awdsim_common)
  target_compile_definitions(regress_cli_test PRIVATE AWDSIM_EXE="$<TARGET_FILE:awdsim>")
  add_dependencies(regress_cli_test awdsim)
endif()
