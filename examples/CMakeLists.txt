# Example controller plugins and FMUs, built with the project and used by its tests.
add_subdirectory(plugin_pi)
add_subdirectory(plugin_builtin_pi)
add_subdirectory(fmu_pi)
