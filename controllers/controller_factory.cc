#include <cstdio>
#include <cstdlib>

#include "controllers/controller.h"
#include "controllers/open_loop_controller.h"
#include "controllers/pi_controller.h"

namespace awdsim {

std::unique_ptr<Controller> MakeController(const ControllerParams& params) {
  if (params.type == "open_loop") return std::make_unique<OpenLoopController>(params);
  if (params.type == "pi") return std::make_unique<PiController>(params);
  // the loader admits only the types above: anything else is a programming error
  std::fprintf(stderr, "awdsim: internal error: unknown controller type '%s'\n",
               params.type.c_str());
  std::abort();
}

}  // namespace awdsim
