#include "ahtsim/tools/inverse_dynamics_tool.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "ahtsim/error.h"
#include "ahtsim/io/atomic_file.h"
#include "ahtsim/io/external_loads_binding.h"
#include "ahtsim/io/model_file.h"
#include "ahtsim/io/sto_file.h"
#include "ahtsim/inverse/external_loads.h"
#include "ahtsim/tools/opensim_motion.h"
#include "ahtsim/version.h"

namespace ahtsim::tools {

IdToolRun run_id_tool(const IdToolOptions& st, const std::function<void(size_t, size_t)>& progress) {
  IdToolRun run;
  run.setup = io::osim::read_id_setup(st.setup);
  run.model = io::load_model(run.setup.model_file);
  if (run.setup.external_loads_file) {
    // OpenSim runs the tool in the setup file's folder: a relative datafile is looked for there first.
    const std::string folder = std::filesystem::path(st.setup).parent_path().string();
    run.external_loads_path = *run.setup.external_loads_file;
    run.problem.external_loads =
        std::make_shared<const inverse::ExternalLoadSet>(io::read_external_loads_for(run.model, *run.external_loads_path, folder));
  }
  if (st.coordinates) run.coordinates_path = *st.coordinates;
  else if (run.setup.coordinates_file) run.coordinates_path = *run.setup.coordinates_file;
  else throw Error(fmt::format("{}: no coordinates_file and no --coordinates", st.setup));
  run.forces_path = st.out.value_or(run.setup.output_gen_force_file);
  if (run.forces_path.empty()) throw Error(fmt::format("{}: no output_gen_force_file and no --out", st.setup));
  run.report_path = st.report.value_or(std::filesystem::path(run.forces_path).replace_extension(".json").string());
  run.problem.lowpass_cutoff_hz = st.cutoff_hz.value_or(run.setup.lowpass_cutoff_hz);
  run.problem.time_range_s = run.setup.time_range_s;
  run.problem.forces_to_exclude = run.setup.forces_to_exclude;
  const TimeSeries q = read_coordinates_file(run.coordinates_path, run.model, run.setup.coordinates_in_degrees.value_or(true));
  run.solution = inverse::solve_inverse_dynamics(run.model, q, run.problem, progress);
  return run;
}

std::string format_id_report_json(const IdToolRun& run) {
  nlohmann::json j;
  j["ahtsim_version"] = kVersion;
  j["setup"] = run.setup.setup_path;
  j["model_file"] = run.setup.model_file;
  j["coordinates_file"] = run.coordinates_path;
  j["generalized_forces_file"] = run.forces_path;
  j["lowpass_cutoff_hz"] = run.problem.lowpass_cutoff_hz;
  j["filter_step_s"] = run.solution.sample_step_s;
  j["resampled"] = run.solution.resampled;
  j["forces_to_exclude"] = run.problem.forces_to_exclude;
  j["external_loads_file"] = run.external_loads_path ? nlohmann::json(*run.external_loads_path) : nlohmann::json();
  nlohmann::json loads = nlohmann::json::array();
  auto frame = [&](inverse::FrameIndex i) { return inverse::frame_name(run.model, i); };
  if (run.problem.external_loads)
    for (const auto& l : run.problem.external_loads->loads) {
      nlohmann::json e = {{"name", l.name}, {"applied_to_body", frame(l.applied_to)}};
      if (l.has_force) e["force_columns"] = l.force_columns, e["force_expressed_in"] = frame(l.force_frame);
      if (l.has_point) e["point_columns"] = l.point_columns, e["point_expressed_in"] = frame(l.point_frame);
      if (l.has_torque) e["torque_columns"] = l.torque_columns;
      loads.push_back(e);
    }
  j["external_forces"] = loads;
  j["notes"] = run.solution.notes;
  const TimeSeries& f = run.solution.generalized_forces;
  j["frames"] = f.rows();
  nlohmann::json cols = nlohmann::json::array();
  for (const auto& c : f.columns) {
    const auto [lo, hi] = std::minmax_element(c.values.begin(), c.values.end());
    cols.push_back({{"name", c.name}, {"unit", c.unit}, {"min", *lo}, {"max", *hi},
                    {"time_of_min_s", f.time_s[lo - c.values.begin()]}, {"time_of_max_s", f.time_s[hi - c.values.begin()]}});
  }
  j["columns"] = cols;
  return j.dump(2) + "\n";
}

std::vector<std::string> describe_external_loads(const IdToolRun& run) {
  std::vector<std::string> out;
  if (!run.problem.external_loads) return out;
  auto frame = [&](inverse::FrameIndex i) { return inverse::frame_name(run.model, i); };
  auto cols = [](const std::array<std::string, 3>& c) { return c[0] + " " + c[1] + " " + c[2]; };
  for (const auto& l : run.problem.external_loads->loads) {
    std::string line = fmt::format("external force '{}' on {}:", l.name, frame(l.applied_to));
    if (l.has_force) line += fmt::format(" force ({}) in {}", cols(l.force_columns), frame(l.force_frame));
    line += l.has_point ? fmt::format(" at ({}) in {}", cols(l.point_columns), frame(l.point_frame))
                        : std::string(l.has_force ? " at the body origin" : "");
    if (l.has_torque) line += fmt::format(" torque ({}) in {}", cols(l.torque_columns), frame(l.force_frame));
    out.push_back(line);
  }
  return out;
}

std::vector<std::string> write_id_outputs(const IdToolRun& run) {
  for (const auto& p : {run.forces_path, run.report_path}) io::create_parent_directories(p);
  io::write_sto(run.solution.generalized_forces, run.forces_path, "Inverse Dynamics Generalized Forces", false);
  io::write_file_atomically(run.report_path, format_id_report_json(run));
  return {run.forces_path, run.report_path};
}

}  // namespace ahtsim::tools
