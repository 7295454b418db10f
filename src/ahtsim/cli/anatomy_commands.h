#pragma once
// The verbs of `ahtsim anatomy` (SPEC §10), one file each (cli/anatomy_<verb>_command.cpp).
#include <CLI/CLI.hpp>

namespace ahtsim::cli {

void add_anatomy_frames(CLI::App& anatomy);
void add_anatomy_inertia(CLI::App& anatomy);
void add_anatomy_build(CLI::App& anatomy);

}  // namespace ahtsim::cli
