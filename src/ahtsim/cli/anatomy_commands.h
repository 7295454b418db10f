#pragma once
// The verbs of `ahtsim anatomy` (SPEC §10), each in its own anatomy_<verb>_command.cpp,
// added to the `anatomy` parent by add_anatomy_command (anatomy_command.cpp).
#include <CLI/CLI.hpp>

namespace ahtsim::cli {

void add_anatomy_register(CLI::App& anatomy);
void add_anatomy_average(CLI::App& anatomy);
void add_anatomy_frames(CLI::App& anatomy);
void add_anatomy_inertia(CLI::App& anatomy);
void add_anatomy_build(CLI::App& anatomy);

}  // namespace ahtsim::cli
