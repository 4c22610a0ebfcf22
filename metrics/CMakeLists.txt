# awdsim_metrics: step-response and integral metrics of logged signals (pure functions).
awdsim_library(awdsim_metrics SOURCES step_response.cc DEPS awdsim_common)

if(AWDSIM_BUILD_TESTS)
  awdsim_test(metrics_test SOURCES test/step_response_test.cc DEPS awdsim_metrics)
endif()
