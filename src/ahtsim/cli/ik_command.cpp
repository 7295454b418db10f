// `ahtsim ik SETUP.xml [--out FILE.mot] [--report FILE.json]`: OpenSim's inverse kinematics
// tool (tools/inverse_kinematics_tool.h).
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "ahtsim/cli/commands.h"
#include "ahtsim/tools/inverse_kinematics_tool.h"

namespace ahtsim::cli {
namespace {

struct IkOptions {
  tools::IkToolOptions settings;
  std::string out, report;
};

void run(IkOptions& o) {
  if (!o.out.empty()) o.settings.out = o.out;
  if (!o.report.empty()) o.settings.report = o.report;
  std::cerr << "inverse kinematics from " << o.settings.setup << " ...\n";
  const auto run = tools::run_ik_tool(o.settings, [](size_t k, size_t n) {
    if (k == n || k % 50 == 0) std::cerr << fmt::format("  frame {}/{}\n", k, n);
  });
  const auto files = tools::write_ik_outputs(run);
  const auto s = tools::summarise_errors(run.solution);
  std::cout << fmt::format("model {}: {} frames, markers {}\n", run.model.name, s.frames,
                           fmt::join(run.solution.markers_used, ", "));
  std::cout << fmt::format("{:>10} {:>14} {:>12} {:>12}  {}\n", "time (s)", "total sq (m²)", "RMS (mm)", "max (mm)", "max marker");
  const size_t n = run.solution.errors.size(), every = std::max<size_t>(1, n / 10);
  for (size_t i = 0; i < n; ++i) {
    if (i % every != 0 && i + 1 != n) continue;
    const auto& e = run.solution.errors[i];
    std::cout << fmt::format("{:>10.5f} {:>14.6g} {:>12.4f} {:>12.4f}  {}\n", e.time_s, e.total_squared_m2, e.rms_m * 1e3,
                             e.max_m * 1e3, e.max_marker);
  }
  std::cout << fmt::format("marker RMS: mean {:.4f} mm, largest {:.4f} mm at t = {:.5f} s; largest marker error {:.4f} mm ({}, t = {:.5f} s)\n",
                           s.mean_rms_m * 1e3, s.max_rms_m * 1e3, s.max_rms_time_s, s.max_m * 1e3, s.max_marker, s.max_time_s);
  for (const auto& f : files) std::cout << "wrote " << f << "\n";
}

}  // namespace

void add_ik_command(CLI::App& app) {
  auto o = std::make_shared<IkOptions>();
  CLI::App* c = app.add_subcommand("ik", "Inverse kinematics from an OpenSim InverseKinematicsTool setup file");
  c->footer(
      "Example:\n"
      "  ahtsim ik ../shared/data/opensim-models/arm26_Setup_InverseKinematics.xml --out out/arm26_ik.mot\n"
      "Outputs: the .mot (OpenSim format, degrees) and a JSON report of per-frame marker errors\n"
      "(default: the .mot's name with .json). Relative paths in the setup resolve against its folder. Without --out\n"
      "the .mot goes where the setup file says: its output_motion_file in its results_directory, relative to the\n"
      "setup file's folder (for OpenSim's arm26 setup: beside the setup file); give --out to write elsewhere.");
  c->add_option("setup", o->settings.setup, "InverseKinematicsTool setup file (.xml)")->required()->check(CLI::ExistingFile);
  c->add_option("--out", o->out, "Output motion file (.mot); default: the setup's output_motion_file in its results_directory, "
                "both relative to the setup file's folder (so beside the setup file unless --out is given)");
  c->add_option("--report", o->report, "JSON report of marker errors; default: the .mot with .json");
  c->callback([o] { run(*o); });
}

}  // namespace ahtsim::cli
