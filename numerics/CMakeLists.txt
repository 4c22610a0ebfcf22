awdsim_library(awdsim_numerics SOURCES cvode_solver.cc cvode_dense_lu.cc DEPS awdsim_common Eigen3::Eigen SUNDIALS::cvode)

if(AWDSIM_BUILD_TESTS)
  awdsim_test(numerics_test SOURCES test/cvode_dense_lu_test.cc test/cvode_solver_test.cc DEPS awdsim_numerics)
  # its own binary: the allocation counter replaces operator new for the whole executable
  awdsim_test(numerics_no_allocation_test SOURCES test/no_allocation_test.cc DEPS awdsim_numerics)
endif()
