awdsim_library(awdsim_numerics SOURCES cvode_solver.cc DEPS awdsim_common Eigen3::Eigen SUNDIALS::cvode)
