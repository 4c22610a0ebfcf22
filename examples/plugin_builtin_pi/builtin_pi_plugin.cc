// The built-in PI controller as a plugin: the adapter's table for "pi" is the whole plugin.
// Built from the same object code the awdsim executable links, so a run through this shared
// library must give the same bytes as the built-in (tests/plugin_cli_test.cc).

#include "controllers/awdsim_controller_abi.h"
#include "controllers/builtin_adapter.h"

extern "C" AWDSIM_CONTROLLER_EXPORT const awdsim_controller_plugin* awdsim_controller_plugin_v1(
    void) {
  return awdsim::BuiltinPluginTable("pi");
}
