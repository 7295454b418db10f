// `ahtsim id SETUP.xml [--coordinates FILE] [--out FILE.sto]`: OpenSim's inverse dynamics tool
// (tools/inverse_dynamics_tool.h).
#include <fmt/format.h>

#include <algorithm>
#include <iostream>
#include <memory>

#include "ahtsim/cli/commands.h"
#include "ahtsim/tools/inverse_dynamics_tool.h"

namespace ahtsim::cli {
namespace {

struct IdOptions {
  tools::IdToolOptions settings;
  std::string coordinates, out, report;
  double cutoff = 0;
};

void run(IdOptions& o, bool cutoff_given) {
  if (!o.coordinates.empty()) o.settings.coordinates = o.coordinates;
  if (!o.out.empty()) o.settings.out = o.out;
  if (!o.report.empty()) o.settings.report = o.report;
  if (cutoff_given) o.settings.cutoff_hz = o.cutoff;
  std::cerr << "inverse dynamics from " << o.settings.setup << " ...\n";
  const auto run = tools::run_id_tool(o.settings);
  const auto files = tools::write_id_outputs(run);
  const auto& f = run.solution.generalized_forces;
  std::cout << fmt::format("model {}: {} frames from {} (low-pass {})\n", run.model.name, f.rows(), run.coordinates_path,
                           run.problem.lowpass_cutoff_hz < 0 ? std::string("off") : fmt::format("{} Hz", run.problem.lowpass_cutoff_hz));
  for (const auto& line : tools::describe_external_loads(run)) std::cout << line << "\n";
  std::cout << fmt::format("{:<28} {:>6} {:>12} {:>10} {:>12} {:>10}\n", "generalized force", "unit", "min", "at (s)", "max", "at (s)");
  for (const auto& c : f.columns) {
    const auto [lo, hi] = std::minmax_element(c.values.begin(), c.values.end());
    std::cout << fmt::format("{:<28} {:>6} {:>12.5f} {:>10.5f} {:>12.5f} {:>10.5f}\n", c.name, c.unit, *lo,
                             f.time_s[lo - c.values.begin()], *hi, f.time_s[hi - c.values.begin()]);
  }
  for (const auto& n : run.solution.notes) std::cout << "note: " << n << "\n";
  for (const auto& p : files) std::cout << "wrote " << p << "\n";
}

}  // namespace

void add_id_command(CLI::App& app) {
  auto o = std::make_shared<IdOptions>();
  CLI::App* c = app.add_subcommand("id", "Inverse dynamics from an OpenSim InverseDynamicsTool setup file");
  c->footer(
      "Examples:\n"
      "  ahtsim id ../shared/data/opensim-models/arm26_Setup_InverseDynamics.xml \\\n"
      "      --coordinates out/arm26_ik.mot --out out/arm26_id.sto\n"
      "  ahtsim id SETUP.xml --cutoff -1     # no low-pass filter\n"
      "A setup's <external_loads_file> (OpenSim ExternalLoads: ExternalForce elements and a .mot/.sto datafile)\n"
      "is applied as OpenSim 4 applies it (see docs/opensim-tools.md).\n"
      "Outputs: the generalized forces (.sto, <coordinate>_moment / _force) and a JSON summary. Without --out they go\n"
      "where the setup file says: its output_gen_force_file in its results_directory, relative to the setup file's\n"
      "folder (for OpenSim's arm26 setup: FilteredResults/ beside the setup file); give --out to write elsewhere.");
  c->add_option("setup", o->settings.setup, "InverseDynamicsTool setup file (.xml)")->required()->check(CLI::ExistingFile);
  c->add_option("--coordinates", o->coordinates, "Coordinates (.mot/.sto); default: the setup's coordinates_file")
      ->check(CLI::ExistingFile);
  c->add_option("--out", o->out, "Generalized-force file (.sto); default: the setup's output_gen_force_file in its results_directory, "
                "both relative to the setup file's folder (so beside the setup file unless --out is given)");
  auto* cut = c->add_option("--cutoff", o->cutoff, "Low-pass cutoff for the coordinates (Hz; negative = none); default: the setup's");
  c->add_option("--report", o->report, "JSON summary; default: the .sto with .json");
  c->callback([o, cut] { run(*o, cut->count() > 0); });
}

}  // namespace ahtsim::cli
