// `ahtsim sensitivity FILE`: one-at-a-time parameter sweeps against measured data (SPEC §9).
#include <iostream>
#include <memory>

#include "ahtsim/cli/commands.h"
#include "ahtsim/cli/identification_options.h"
#include "ahtsim/identify/sensitivity.h"
#include "ahtsim/io/atomic_file.h"
#include "ahtsim/io/identification_file.h"
#include "ahtsim/report/fit_report.h"
#include "ahtsim/tools/identify_tool.h"

namespace ahtsim::cli {
namespace {

void run(const IdentificationFileOptions& o) {
  const identify::Identification id = io::read_identification_file(o.file);
  check_output_directory(o, "sensitivity");
  const identify::SimulationObjective objective = tools::prepare_objective(id);
  std::cerr << "sensitivity '" << id.name << "': running the sweeps...\n";
  const identify::SensitivityResult r = identify::run_sensitivity(objective, o.threads);
  identify::print_sensitivity_table(std::cout, r);
  const std::string dir = make_output_directory(o, "sensitivity");
  io::write_file_atomically(dir + "/sensitivity.json", identify::format_sensitivity_json(r));
  io::write_file_atomically(dir + "/sensitivity.html", report::format_sensitivity_report(r));
  std::cout << "\nwrote " << dir << "/sensitivity.json, " << dir << "/sensitivity.html\n";
}

}  // namespace

void add_sensitivity_command(CLI::App& app) {
  auto o = std::make_shared<IdentificationFileOptions>();
  CLI::App* c = app.add_subcommand("sensitivity", "One-at-a-time parameter sweeps (μ ± 2σ or ±10 %, ±20 %) against measured data");
  c->footer("Examples:\n"
            "  ahtsim sensitivity examples/identify/phantom-200g.toml          # the file's [sensitivity] settings\n"
            "  ahtsim sensitivity examples/identify/lamb1.toml --out out/lamb1-sweeps --threads 2\n"
            "Sweeps the [sensitivity] parameters (default: the [[parameters]] to fit) about the model's values.\n"
            "Outputs: DIR/sensitivity.json, DIR/sensitivity.html (RMSE and peak change per channel)");
  add_identification_file_options(*c, *o, "sensitivity");
  c->callback([o] { run(*o); });
}

}  // namespace ahtsim::cli
