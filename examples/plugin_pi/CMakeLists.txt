# plugin_pi: an awdsim controller plugin in plain C, built as a MODULE library (a .so to dlopen).
# Works inside the awdsim build (add_subdirectory from examples/) and on its own, out of tree:
#   cmake -S examples/plugin_pi -B build-plugin -DAWDSIM_ABI_INCLUDE_DIR=/path/to/awdsim
#   cmake --build build-plugin
cmake_minimum_required(VERSION 3.22)
project(awdsim_plugin_pi LANGUAGES C)

# the folder that holds controllers/awdsim_controller_abi.h (the only file a plugin needs)
set(AWDSIM_ABI_INCLUDE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../.." CACHE PATH
    "folder containing controllers/awdsim_controller_abi.h")

add_library(awdsim_plugin_pi MODULE plugin_pi.c)
target_include_directories(awdsim_plugin_pi PRIVATE "${AWDSIM_ABI_INCLUDE_DIR}")
# C99, no extensions (and so no floating-point contraction); only the entry symbol exported
set_target_properties(awdsim_plugin_pi PROPERTIES
  C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
  C_VISIBILITY_PRESET hidden PREFIX "")
target_compile_options(awdsim_plugin_pi PRIVATE -Wall -Wextra -Wpedantic -Wconversion)
