awdsim_library(awdsim_sim
  SOURCES bench_simulation.cc bench_metrics.cc run_scenario.cc
  DEPS awdsim_scenarios awdsim_coupling awdsim_controllers awdsim_numerics awdsim_metrics
       awdsim_output)
