// `ahtsim anatomy`: from bone meshes to a model (SPEC §10). The parent command only; each
// verb lives in its own file (anatomy_commands.h).
#include "ahtsim/cli/anatomy_commands.h"
#include "ahtsim/cli/commands.h"

namespace ahtsim::cli {

void add_anatomy_command(CLI::App& app) {
  CLI::App* anatomy = app.add_subcommand(
      "anatomy", "Bone meshes to a model: registration, average shapes, frames, inertia, model building (SPEC 10)");
  anatomy->require_subcommand(1);
  add_anatomy_register(*anatomy);
  add_anatomy_average(*anatomy);
  add_anatomy_frames(*anatomy);
  add_anatomy_inertia(*anatomy);
  add_anatomy_build(*anatomy);
}

}  // namespace ahtsim::cli
