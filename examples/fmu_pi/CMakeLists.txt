# The project's PI controller as an FMI 2.0 Co-Simulation FMU: builds the binary awdsim_pi.so
# from pi_fmu.cc and controllers/pi_controller.cc (the built-in's own source, so both give
# identical commands) and zips it with modelDescription.xml into pi.fmu in this build folder:
#   pi.fmu = modelDescription.xml + binaries/linux64/awdsim_pi.so
# The importer's tests also build two faulty variants of the binary here.

set(AWDSIM_PI_FMU_GUID "{5f0c3b2e-8a41-4c6e-9d27-3a7e1d0c9b51}")
set(AWDSIM_PI_FMU_DIR ${CMAKE_CURRENT_BINARY_DIR}/pi_fmu)
configure_file(modelDescription.xml.in ${AWDSIM_PI_FMU_DIR}/modelDescription.xml @ONLY)

# awdsim_pi_fmu_binary(TARGET DEFINITIONS...): the FMU's shared library
function(awdsim_pi_fmu_binary target)
  add_library(${target} MODULE pi_fmu.cc ${PROJECT_SOURCE_DIR}/controllers/pi_controller.cc
                               ${PROJECT_SOURCE_DIR}/controllers/setpoint.cc)
  set_target_properties(${target} PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE AWDSIM_PI_FMU_GUID="${AWDSIM_PI_FMU_GUID}"
                                               ${ARGN})
  target_link_libraries(${target} PRIVATE awdsim_warnings)
endfunction()

awdsim_pi_fmu_binary(awdsim_pi)
set(AWDSIM_PI_FMU ${CMAKE_CURRENT_BINARY_DIR}/pi.fmu)
add_custom_command(
  OUTPUT ${AWDSIM_PI_FMU}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${AWDSIM_PI_FMU_DIR}/binaries/linux64
  COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:awdsim_pi>
          ${AWDSIM_PI_FMU_DIR}/binaries/linux64/awdsim_pi.so
  COMMAND ${CMAKE_COMMAND} -E rm -f ${AWDSIM_PI_FMU}
  COMMAND ${CMAKE_COMMAND} -E tar cf ${AWDSIM_PI_FMU} --format=zip modelDescription.xml binaries
  WORKING_DIRECTORY ${AWDSIM_PI_FMU_DIR}
  DEPENDS awdsim_pi ${AWDSIM_PI_FMU_DIR}/modelDescription.xml
  COMMENT "Packing pi.fmu")
add_custom_target(awdsim_pi_fmu ALL DEPENDS ${AWDSIM_PI_FMU})
# for tests/: where the FMU is (a cache variable: tests/ is not a child of this folder)
set(AWDSIM_PI_FMU ${AWDSIM_PI_FMU} CACHE INTERNAL "the PI FMU")
set(AWDSIM_PI_FMU_XML ${AWDSIM_PI_FMU_DIR}/modelDescription.xml CACHE INTERNAL "its XML")

if(AWDSIM_BUILD_TESTS)
  awdsim_pi_fmu_binary(awdsim_pi_test_faults AWDSIM_PI_FMU_TEST_FAULTS)
  awdsim_pi_fmu_binary(awdsim_pi_no_do_step AWDSIM_PI_FMU_OMIT_DO_STEP)
endif()
