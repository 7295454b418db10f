#pragma once
// One function per CLI command: each adds its subcommand and options to the app and binds
// them to an options struct; the callback calls the library. No CLI types below this layer.
#include <CLI/CLI.hpp>

namespace ahtsim::cli {

void add_simulate_command(CLI::App& app);
void add_model_command(CLI::App& app);
void add_reference_shakes_command(CLI::App& app);
void add_study_command(CLI::App& app);
void add_thresholds_command(CLI::App& app);
void add_imu_command(CLI::App& app);
void add_anatomy_command(CLI::App& app);
void add_ik_command(CLI::App& app);
void add_id_command(CLI::App& app);
void add_identify_command(CLI::App& app);
void add_sensitivity_command(CLI::App& app);
void add_worst_case_command(CLI::App& app);
void add_calibrate_command(CLI::App& app);

}  // namespace ahtsim::cli
