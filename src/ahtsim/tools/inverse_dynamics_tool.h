#pragma once
// `ahtsim id SETUP.xml`: OpenSim's InverseDynamicsTool from its setup file
// (io/osim/id_setup_file.h): the model, the coordinates file (degrees per its inDegrees
// header, else per coordinates_in_degrees), the low-pass cutoff, the time range and the
// forces to exclude; solved by solve_inverse_dynamics (inverse/inverse_dynamics.h). Outputs: the
// generalized forces as OpenSim's .sto ("Inverse Dynamics Generalized Forces", columns
// <coordinate>_moment / _force) and a JSON summary. An external_loads_file (OpenSim
// ExternalLoads, io/osim/external_loads_file.h) is read with its datafile and applied
// (inverse/external_loads.h); any error in it stops the run before anything is written.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ahtsim/io/osim/id_setup_file.h"
#include "ahtsim/model/model.h"
#include "ahtsim/inverse/inverse_dynamics.h"

namespace ahtsim::tools {

struct IdToolOptions {
  std::string setup;
  std::optional<std::string> coordinates;  ///< overrides coordinates_file
  std::optional<std::string> out;          ///< overrides output_gen_force_file
  std::optional<double> cutoff_hz;         ///< overrides lowpass_cutoff_frequency_for_coordinates
  std::optional<std::string> report;       ///< JSON summary; default: the .sto with .json
};

struct IdToolRun {
  io::osim::IdSetup setup;
  Model model;
  std::string coordinates_path;
  std::optional<std::string> external_loads_path;
  inverse::IdProblem problem;
  inverse::IdSolution solution;
  std::string forces_path;
  std::string report_path;
};

IdToolRun run_id_tool(const IdToolOptions& settings, const std::function<void(size_t, size_t)>& progress = {});
std::string format_id_report_json(const IdToolRun& run);
/// One line per external force: its name, body, columns and frames (for the CLI's table).
std::vector<std::string> describe_external_loads(const IdToolRun& run);
std::vector<std::string> write_id_outputs(const IdToolRun& run);

}  // namespace ahtsim::tools
