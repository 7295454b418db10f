// ahtsim command line: a thin shell over the library (see README.md for a tour).
// Exit codes, one convention for every command (README "Exit codes"): 0 the command ran
// and its checks passed; 1 it ran but a check it reports failed (e.g. a fit that did not
// converge); 2 bad input or usage, before any output is written; 3 an internal error.
#include <iostream>

#include "ahtsim/cli/commands.h"
#include "ahtsim/cli/numeric_options.h"
#include "ahtsim/error.h"
#include "ahtsim/version.h"

int main(int argc, char** argv) {
  CLI::App app{"ahtsim — head–neck kinematics of shaken infants, animal models and phantoms"};
  app.set_version_flag("--version", std::string("ahtsim ") + ahtsim::kVersion);
  app.require_subcommand(1);
  ahtsim::cli::add_simulate_command(app);
  ahtsim::cli::add_model_command(app);
  ahtsim::cli::add_reference_shakes_command(app);
  ahtsim::cli::add_study_command(app);
  ahtsim::cli::add_thresholds_command(app);
  ahtsim::cli::add_imu_command(app);
  ahtsim::cli::add_anatomy_command(app);
  ahtsim::cli::add_ik_command(app);
  ahtsim::cli::add_id_command(app);
  ahtsim::cli::add_identify_command(app);
  ahtsim::cli::add_sensitivity_command(app);
  ahtsim::cli::add_worst_case_command(app);
  ahtsim::cli::add_calibrate_command(app);
  ahtsim::cli::check_numeric_options(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);  // --help, --version
    // A command that ran and reports a failed check (exit 1) has already said why.
    if (dynamic_cast<const CLI::RuntimeError*>(&e)) return e.get_exit_code();
    std::cerr << "ahtsim: error: " << e.what() << " (see --help)\n";
    return 2;
  } catch (const ahtsim::Error& e) {
    std::cerr << "ahtsim: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "ahtsim: internal error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
