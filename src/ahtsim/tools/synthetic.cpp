#include "ahtsim/tools/synthetic.h"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "ahtsim/error.h"
#include "ahtsim/io/atomic_file.h"
#include "ahtsim/io/base_motion_storage.h"
#include "ahtsim/io/csv_file.h"
#include "ahtsim/io/identification_inputs.h"
#include "ahtsim/io/model_file.h"
#include "ahtsim/identify/quasi_static.h"
#include "ahtsim/identify/simulation_objective.h"
#include "ahtsim/io/trc_file.h"
#include "ahtsim/model/fields.h"
#include "ahtsim/study/sampling.h"

namespace ahtsim::tools {

using identify::Channel;
using identify::Identification;
using identify::ObjectiveKind;
using identify::QuasiStaticInputs;
using identify::SyntheticRecipe;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string header(const Identification& id, const std::string& what) {
  std::string truth;
  for (const auto& [n, v] : id.synthetic.truth) truth += fmt::format(" {}={}", n, v);
  return fmt::format("# SYNTHETIC {} (not a measurement), made by `ahtsim identify {} --synthesize`\n"
                     "# from the [synthetic] recipe of that file: model {}, truth{}, seed {}, {} Hz.\n",
                     what, std::filesystem::path(id.origin).filename().string(), id.model, truth.empty() ? " (model values)" : truth,
                     id.synthetic.seed, id.synthetic.rate_hz);
}

}  // namespace

std::vector<double> gaussian_noise(unsigned long long seed, unsigned long long stream, size_t count, double sd) {
  const std::vector<double> u = study::trial_uniforms(seed, stream, static_cast<int>(2 * ((count + 1) / 2)));
  std::vector<double> out(count);
  for (size_t i = 0; i < count; i += 2) {
    const double r = std::sqrt(-2.0 * std::log(u[i])), a = 2 * kPi * u[i + 1];
    out[i] = sd * r * std::cos(a);
    if (i + 1 < count) out[i + 1] = sd * r * std::sin(a);
  }
  return out;
}

TimeSeries synthetic_base_pose(const SyntheticRecipe& r) {
  TimeSeries s;
  const size_t n = static_cast<size_t>(std::floor(r.duration_s * r.rate_hz)) + 1;
  s.columns = {{"x", "m", {}}, {"y", "m", {}}, {"pitch", "rad", {}}};
  const std::vector<double> nx = gaussian_noise(r.seed, 1000, n, r.base_noise_m);
  const std::vector<double> ny = gaussian_noise(r.seed, 1001, n, r.base_noise_m);
  for (size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / r.rate_hz;
    const double ramp = t < r.ramp_s ? 0.5 * (1 - std::cos(kPi * t / r.ramp_s)) : 1.0;
    const double w = 2 * kPi * r.frequency_hz;
    s.time_s.push_back(t);
    s.columns[0].values.push_back(r.amplitude_m * ramp * (std::sin(w * t) + r.second_harmonic * std::sin(2 * w * t + r.second_harmonic_phase_rad)) + nx[i]);
    s.columns[1].values.push_back(r.y_amplitude_ratio * r.amplitude_m * ramp * std::sin(2 * w * t) + ny[i]);
    s.columns[2].values.push_back(r.pitch_amplitude_rad * ramp * std::sin(w * t + r.pitch_phase_rad));
  }
  return s;
}

TimeSeries synthetic_recording(const Identification& id) {
  if (!id.synthetic.present) throw Error(id.origin + ": no [synthetic] section: this file's data are not synthetic");
  // The objective's machinery, pointed at the truth: model, sets, engine, base spline.
  Identification truth = id;
  for (const auto& a : id.synthetic.truth) truth.sets.push_back(a);
  Model model = io::load_model(truth.model);
  for (const auto& [n, v] : truth.sets) {
    try {
      set_value(model, n, v);
    } catch (const Error& e) {
      throw Error(id.origin + ": synthetic.truth / set: " + e.what());
    }
  }
  const auto base = identify::measured_base_motion(truth, io::read_base_poses(truth));
  EngineChoice choice = choose_engine(id.engine, model, IntegratorKind::kCpodes);
  Protocol protocol;
  protocol.settle_duration_s = model.initial_state.settle_duration_s;
  protocol.duration_s = id.synthetic.duration_s;
  protocol.output_step_s = id.output_step_s;
  protocol.window_end_s = protocol.duration_s;
  SolverOptions solver;
  solver.accuracy = id.accuracy;
  const RunResult run = choice.engine->run(model, *base, protocol, solver);
  if (!run.ok) throw Error(id.origin + ": the synthetic-truth simulation failed: " + run.failure);
  TimeSeries out;
  const double t0 = base->start_time_s();
  const size_t n = static_cast<size_t>(std::floor(id.synthetic.duration_s * id.synthetic.rate_hz)) + 1;
  for (size_t i = 0; i < n; ++i) out.time_s.push_back(t0 + static_cast<double>(i) / id.synthetic.rate_hz);
  for (size_t c = 0; c < id.channels.size(); ++c) {
    const Channel& ch = id.channels[c];
    const int k = run.series.find(ch.simulated);
    if (k < 0) throw Error(id.origin + ": data.channels (" + ch.name + "): simulated output '" + ch.simulated + "' does not exist");
    const double sd = id.synthetic.noise_sd.empty() ? ch.sigma : id.synthetic.noise_sd[c];
    const std::vector<double> noise = gaussian_noise(id.synthetic.seed, c, n, sd);
    std::vector<double> v(n);
    const double sign = ch.negate ? -1.0 : 1.0;  // the file holds minus the channel
    for (size_t i = 0; i < n; ++i)
      v[i] = sign * (identify::interpolate(run.series.time_s, run.series.columns[k].values, out.time_s[i] - t0) + noise[i]);
    out.columns.push_back({ch.file_column, run.series.columns[k].unit == "m/s^2" ? "m/s^2" : run.series.columns[k].unit, v});
  }
  return out;
}

std::vector<std::string> write_synthetic_quasi_static(const Identification& id) {
  const SyntheticRecipe& r = id.synthetic;
  const QuasiStaticInputs& q = id.quasi_static;
  if (!id.base_motion_file.empty())
    throw Error(id.origin + ": synthetic quasi-static data are made with the torso fixed ([fixed_base]), not [base_motion]");
  if (r.load_time_s.empty()) throw Error(id.origin + ": synthetic.load_time_s: the head load's knots are required");
  HeadLoad knots;
  knots.source = id.origin + " [synthetic]";
  knots.time_s = r.load_time_s;
  knots.force_x_N = r.load_force_x_N, knots.force_y_N = r.load_force_y_N, knots.torque_z_Nm = r.load_torque_z_Nm;
  knots.validate();
  const size_t n = static_cast<size_t>(std::floor(r.duration_s * r.rate_hz)) + 1;
  TimeSeries load;
  const double torque_scale = q.torque_unit == "N*mm" ? 1e3 : 1.0;  // written in the file's declared unit
  load.columns = {{q.force_x_column, "N", {}}, {q.force_y_column, "N", {}},
                  {q.torque_z_column, q.torque_unit.empty() ? "N*m" : q.torque_unit, {}}};
  for (size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / r.rate_hz;
    const HeadLoadSample a = knots.at(t);
    load.time_s.push_back(t);
    load.columns[0].values.push_back(a.force_x_N);
    load.columns[1].values.push_back(a.force_y_N);
    load.columns[2].values.push_back(a.torque_z_Nm * torque_scale);
  }
  for (const std::string& p : {q.load_file, q.marker_file})
    std::filesystem::create_directories(std::filesystem::absolute(p).parent_path());
  io::write_file_atomically(q.load_file, header(id, "head load") + io::format_csv(load));
  // The truth: the model with the truth values and the fixture markers, under that load.
  Model model = io::load_model(id.model);
  for (const auto& sets : {id.sets, r.truth})
    for (const auto& [name, v] : sets) {
      try {
        set_value(model, name, v);
      } catch (const Error& e) {
        throw Error(id.origin + ": synthetic.truth / set: " + e.what());
      }
    }
  identify::add_fixture_markers(id, model);
  EngineChoice choice = choose_engine(id.engine, model, IntegratorKind::kCpodes);
  Protocol protocol;
  protocol.settle_duration_s = model.initial_state.settle_duration_s;
  protocol.duration_s = load.time_s.back();
  protocol.output_step_s = id.output_step_s;
  protocol.window_end_s = protocol.duration_s;
  protocol.head_load = identify::measured_head_load(id, io::read_head_load(id), 0.0);
  SolverOptions solver;
  solver.accuracy = id.accuracy;
  const RunResult run = choice.engine->run(model, FixedBaseMotion(PlanarPose{q.fixed_base_pose[0], q.fixed_base_pose[1], q.fixed_base_pose[2]}),
                                           protocol, solver);
  if (!run.ok) throw Error(id.origin + ": the synthetic-truth simulation failed: " + run.failure);
  // Every marker's three coordinates (the TRC holds x, y, z whatever axes the objective uses).
  std::vector<Channel> xyz;
  for (const auto& mk : q.markers)
    for (int a = 0; a < 3; ++a) {
      Channel c;
      c.marker = mk.name, c.marker_axis = a, c.file_column = mk.trc;
      xyz.push_back(c);
    }
  const std::vector<std::vector<double>> pos = simulated_marker_channels(model, run.series, xyz, load.time_s);
  MarkerTrajectories trc;
  trc.data_rate_hz = trc.camera_rate_hz = trc.orig_data_rate_hz = r.rate_hz;
  trc.orig_num_frames = static_cast<int>(n);
  for (const auto& mk : q.markers) trc.marker_names.push_back(mk.trc);
  trc.time_s = load.time_s;
  trc.positions_m.assign(n, std::vector<std::array<double, 3>>(q.markers.size()));
  for (size_t c = 0; c < xyz.size(); ++c) {
    const std::vector<double> noise = gaussian_noise(r.seed, c, n, r.marker_noise_m);
    for (size_t i = 0; i < n; ++i) trc.positions_m[i][c / 3][c % 3] = pos[c][i] + noise[i];
  }
  for (size_t i = 0; i < n; ++i) trc.frame_numbers.push_back(static_cast<int>(i) + 1);
  // TRC has no comment lines: the SYNTHETIC label goes in the file-name field of line 1.
  io::write_file_atomically(q.marker_file, io::format_trc(trc, fmt::format("SYNTHETIC (not a measurement): `ahtsim identify {} --synthesize`",
                                                                           std::filesystem::path(id.origin).filename().string()), "mm"));
  return {q.load_file, q.marker_file};
}

std::vector<std::string> write_synthetic_data(const Identification& id) {
  if (!id.synthetic.present) throw Error(id.origin + ": no [synthetic] section: nothing to synthesize");
  if (id.objective == ObjectiveKind::kMarkerDistance) return write_synthetic_quasi_static(id);
  for (const std::string& p : {id.base_motion_file, id.data_file})
    std::filesystem::create_directories(std::filesystem::absolute(p).parent_path());
  const TimeSeries pose = synthetic_base_pose(id.synthetic);
  const io::BaseMotionFormat format = io::resolve_base_motion_format(
      id.base_motion_file, io::parse_base_motion_format(id.base_format, id.origin + ": base_motion.format"));
  if (format == io::BaseMotionFormat::kStorage)  // like an IK result: the rotation in degrees
    io::write_planar_pose_storage(pose, id.base_motion_file, id.base_columns.value_or(io::BaseColumns{"base_tx", "base_ty", "base_rz"}),
                                  {"SYNTHETIC base (torso) pose (not a measurement), made by ahtsim identify " +
                                   std::filesystem::path(id.origin).filename().string() + " --synthesize"});
  else
    io::write_file_atomically(id.base_motion_file, header(id, "base (torso) pose") + io::format_csv(pose));
  const TimeSeries rec = synthetic_recording(id);
  io::write_file_atomically(id.data_file, header(id, "IMU recording") + io::format_csv(rec));
  return {id.base_motion_file, id.data_file};
}

}  // namespace ahtsim::tools
