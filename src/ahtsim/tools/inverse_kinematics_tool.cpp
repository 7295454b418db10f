#include "ahtsim/tools/inverse_kinematics_tool.h"

#include <fmt/format.h>

#include <filesystem>
#include <memory>

#include <nlohmann/json.hpp>

#include "ahtsim/error.h"
#include "ahtsim/io/atomic_file.h"
#include "ahtsim/io/model_file.h"
#include "ahtsim/numerics/gcv_spline.h"
#include "ahtsim/inverse/model_coordinates.h"
#include "ahtsim/tools/opensim_motion.h"
#include "ahtsim/version.h"

namespace ahtsim::tools {
namespace {

std::function<double(double)> from_file(const TimeSeries& q, const std::string& name, const std::string& file) {
  const int c = q.find(name);
  if (c < 0) throw Error(fmt::format("{}: coordinate task '{}' is from_file but the file has no such column", file, name));
  auto s = std::make_shared<GcvSpline>(q.time_s, q.columns[c].values, 5, 0.0);
  return [s](double t) { return s->value(t); };
}

double default_value(const Model& model, const std::string& name) {
  for (const auto& c : inverse::model_coordinates(model))
    if (c.name == name) return c.coordinate->default_value;
  throw Error(fmt::format("inverse kinematics: coordinate task '{}' names no coordinate of model '{}'", name, model.name));
}

inverse::IkProblem problem_of(const io::osim::IkSetup& setup, const Model& model) {
  inverse::IkProblem p;
  p.accuracy = setup.accuracy;
  p.constraint_weight = setup.constraint_weight;
  p.time_range_s = setup.time_range_s;
  for (const auto& t : setup.marker_tasks)
    if (t.apply) p.marker_weights[t.name] = t.weight;
  std::optional<TimeSeries> file;
  for (const auto& t : setup.coordinate_tasks) {
    if (!t.apply) continue;
    using VT = io::osim::IkCoordinateTask::ValueType;
    std::function<double(double)> value;
    if (t.value_type == VT::kFromFile) {
      if (!setup.coordinate_file)
        throw Error(fmt::format("{}: coordinate task '{}' is from_file but no coordinate_file is given", setup.setup_path, t.name));
      if (!file) file = read_coordinates_file(*setup.coordinate_file, model, true);
      value = from_file(*file, t.name, *setup.coordinate_file);
    } else {
      const double v = t.value_type == VT::kManualValue ? t.value : default_value(model, t.name);
      value = [v](double) { return v; };
    }
    p.coordinate_goals.push_back({t.name, t.weight, value});
  }
  return p;
}

std::string with_extension(const std::string& path, const char* ext) {
  return std::filesystem::path(path).replace_extension(ext).string();
}

}  // namespace

IkToolRun run_ik_tool(const IkToolOptions& st, const std::function<void(size_t, size_t)>& progress) {
  IkToolRun run;
  run.setup = io::osim::read_ik_setup(st.setup);
  run.model = io::load_model(run.setup.model_file);
  run.markers = io::read_trc(run.setup.marker_file);
  run.problem = problem_of(run.setup, run.model);
  run.motion_path = st.out.value_or(run.setup.output_motion_file);
  if (run.motion_path.empty())
    throw Error(fmt::format("{}: no output_motion_file and no --out", st.setup));
  run.report_path = st.report.value_or(with_extension(run.motion_path, ".json"));
  run.solution = inverse::solve_inverse_kinematics(run.model, run.markers, run.problem, progress);
  return run;
}

IkErrorSummary summarise_errors(const inverse::IkSolution& s) {
  IkErrorSummary out;
  out.frames = s.errors.size();
  for (const auto& e : s.errors) {
    out.mean_rms_m += e.rms_m / static_cast<double>(s.errors.size());
    if (e.rms_m >= out.max_rms_m) out.max_rms_m = e.rms_m, out.max_rms_time_s = e.time_s;
    if (e.max_m >= out.max_m) out.max_m = e.max_m, out.max_time_s = e.time_s, out.max_marker = e.max_marker;
  }
  return out;
}

std::string format_ik_report_json(const IkToolRun& run) {
  nlohmann::json j;
  j["ahtsim_version"] = kVersion;
  j["setup"] = run.setup.setup_path;
  j["model_file"] = run.setup.model_file;
  j["marker_file"] = run.setup.marker_file;
  j["motion_file"] = run.motion_path;
  j["accuracy"] = run.problem.accuracy;
  j["markers"] = run.solution.markers_used;
  nlohmann::json weights;
  for (const auto& [name, w] : run.problem.marker_weights) weights[name] = w;
  j["marker_weights"] = weights;
  const IkErrorSummary s = summarise_errors(run.solution);
  j["summary"] = {{"frames", s.frames},       {"mean_rms_m", s.mean_rms_m}, {"max_rms_m", s.max_rms_m},
                  {"max_rms_time_s", s.max_rms_time_s}, {"max_marker_error_m", s.max_m},
                  {"max_marker_error_time_s", s.max_time_s}, {"max_marker", s.max_marker}};
  nlohmann::json frames = nlohmann::json::array();
  for (const auto& e : run.solution.errors)
    frames.push_back({{"time_s", e.time_s}, {"total_squared_error_m2", e.total_squared_m2}, {"rms_m", e.rms_m},
                      {"max_m", e.max_m}, {"max_marker", e.max_marker}, {"markers", e.markers}});
  j["frames"] = frames;
  return j.dump(2) + "\n";
}

std::vector<std::string> write_ik_outputs(const IkToolRun& run) {
  for (const auto& p : {run.motion_path, run.report_path}) io::create_parent_directories(p);
  write_coordinates_mot(run.solution.coordinates, run.model, run.motion_path);
  io::write_file_atomically(run.report_path, format_ik_report_json(run));
  return {run.motion_path, run.report_path};
}

}  // namespace ahtsim::tools
