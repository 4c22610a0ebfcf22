# awdsim_output: CSV and JSON writers and the atomic run-output directory (POSIX I/O).
awdsim_library(awdsim_output SOURCES csv_writer.cc json_writer.cc run_output.cc
               DEPS awdsim_common)

if(AWDSIM_BUILD_TESTS)
  awdsim_test(output_test
              SOURCES test/csv_writer_test.cc test/json_writer_test.cc test/run_output_test.cc
              DEPS awdsim_output)
endif()
