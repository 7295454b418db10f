// `ahtsim anatomy`: from bone meshes to a model (SPEC §10); each verb in its own file.
#include "ahtsim/cli/anatomy_commands.h"
#include "ahtsim/cli/commands.h"

namespace ahtsim::cli {

void add_anatomy_command(CLI::App& app) {
  CLI::App* a = app.add_subcommand("anatomy", "Bone meshes to models: frames, inertia, model building (SPEC §10)");
  a->require_subcommand(1);
  add_anatomy_frames(*a);
  add_anatomy_inertia(*a);
  add_anatomy_build(*a);
}

}  // namespace ahtsim::cli
