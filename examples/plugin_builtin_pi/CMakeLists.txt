# builtin_pi: the built-in PI controller (controllers/pi_controller.cc) exported through the
# plugin ABI by its adapter (controllers/builtin_adapter.h), as a MODULE library. The plugin
# tests load it with dlopen and check that it reproduces the built-in bit for bit.
add_library(awdsim_plugin_builtin_pi MODULE builtin_pi_plugin.cc)
target_link_libraries(awdsim_plugin_builtin_pi PRIVATE awdsim_controllers awdsim_warnings)
# the static awdsim code inside stays private to the module: only the entry symbol is exported
set_target_properties(awdsim_plugin_builtin_pi PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON PREFIX "")
target_link_options(awdsim_plugin_builtin_pi PRIVATE "LINKER:--exclude-libs,ALL")
