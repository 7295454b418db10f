#include "ahtsim/identify/quasi_static.h"

#include <cmath>

#include <Simbody.h>
#include <fmt/format.h>

#include "ahtsim/engine/recorder.h"
#include "ahtsim/engine/simbody/simbody_system.h"
#include "ahtsim/error.h"
#include "ahtsim/identify/fit_metrics.h"
#include "ahtsim/identify/simulation_objective.h"
#include "ahtsim/model/validate.h"

namespace ahtsim::identify {

void add_fixture_markers(const Identification& id, Model& model) {
  const auto& q = id.quasi_static;
  for (const auto& mk : q.markers) {
    if (mk.body.empty()) continue;
    for (const Marker& existing : model.markers)
      if (existing.name == mk.name)
        throw Error(id.origin + ": markers.marker (" + mk.name + "): the model already has a marker of that name (drop body and position_m to use it)");
    Marker m;
    m.name = mk.name, m.body = mk.body;
    m.position_m = {mk.position_m[0], mk.position_m[1], mk.position_m[2]};
    model.markers.push_back(m);
  }
  try {
    validate(model, "model '" + model.name + "' with the markers of " + id.origin);
  } catch (const Error& e) {
    throw Error(id.origin + ": markers.marker: " + e.what());
  }
  for (const auto& mk : q.markers) {
    bool found = false;
    for (const Marker& m : model.markers) found = found || m.name == mk.name;
    if (found) continue;
    std::string names;
    for (const Marker& m : model.markers) names += (names.empty() ? "" : ", ") + m.name;
    throw Error(id.origin + ": markers.marker (" + mk.name + "): model '" + model.name + "' has no marker '" + mk.name +
                "' (" + (names.empty() ? "it has none" : "it has: " + names) + "); give body and position_m to define it");
  }
}

MeasuredData marker_data(const Identification& id, const MarkerTrajectories& trc) {
  const auto& q = id.quasi_static;
  if (trc.frames() < 3) throw Error(q.marker_file + ": fewer than 3 frames");
  const double first = trc.time_s.front(), last = trc.time_s.back();
  if (id.window_start_s < first - 1e-9 || id.window_end_s > last + 1e-9)
    throw Error(fmt::format("{}: window [{}, {}] s (window.start_s, window.end_s) reaches outside the marker record [{}, {}] s of {}",
                            id.origin, id.window_start_s, id.window_end_s, first, last, q.marker_file));
  std::vector<int> index;
  for (const Channel& c : id.channels) {
    const int k = trc.find(c.file_column);
    if (k < 0) {
      std::string names;
      for (const auto& n : trc.marker_names) names += (names.empty() ? "" : ", ") + n;
      throw Error(q.marker_file + ": marker '" + c.file_column + "' (markers.marker " + c.marker + ", trc) is not in the file; it has: " + names);
    }
    index.push_back(k);
  }
  MeasuredData d;
  d.units.assign(id.channels.size(), "m");
  d.channels.resize(id.channels.size());
  d.resampling = "none";
  for (size_t f = 0; f < trc.frames(); ++f) {
    const double t = trc.time_s[f];
    if (t < id.window_start_s - 1e-9 || t > id.window_end_s + 1e-9) continue;
    d.time_s.push_back(t);
    for (size_t c = 0; c < id.channels.size(); ++c) {
      const double v = trc.positions_m[f][index[c]][id.channels[c].marker_axis];
      if (!std::isfinite(v))
        throw Error(fmt::format("{}: marker '{}' is missing at frame {} (t = {} s) inside the window", q.marker_file,
                                id.channels[c].file_column, trc.frame_numbers[f], t));
      d.channels[c].push_back(v);
    }
  }
  if (d.time_s.size() < 3) throw Error(id.origin + ": window: fewer than 3 frames of " + q.marker_file + " inside it");
  d.sample_rate_hz = (d.time_s.size() - 1) / (d.time_s.back() - d.time_s.front());
  d.original_rate_hz = trc.data_rate_hz;
  return d;
}

std::shared_ptr<const HeadLoad> measured_head_load(const Identification& id, const TimeSeries& s, double t0) {
  const auto& q = id.quasi_static;
  if (s.time_s.front() > t0 + 1e-9 || s.time_s.back() < id.window_end_s - 1e-9)
    throw Error(fmt::format("{}: the head load record [{}, {}] s of {} does not cover the simulated span [{}, {}] s "
                            "(simulation start to window.end_s)",
                            id.origin, s.time_s.front(), s.time_s.back(), q.load_file, t0, id.window_end_s));
  auto load = std::make_shared<HeadLoad>();
  load->frame = q.load_frame == "ground" ? LoadFrame::kGround : LoadFrame::kHead;
  load->point_m = {q.load_point_m[0], q.load_point_m[1], q.load_point_m[2]};
  load->source = q.load_file;
  for (double t : s.time_s) load->time_s.push_back(t - t0);
  load->force_x_N = s.columns[0].values;
  load->force_y_N = s.columns[1].values;
  load->torque_z_Nm = s.columns[2].values;
  load->validate();
  return load;
}

std::vector<std::vector<double>> simulated_marker_channels(const Model& model, const TimeSeries& run,
                                                           const std::vector<Channel>& channels,
                                                           const std::vector<double>& times) {
  // The base held at the identity pose: stations come out in the base frame, and the
  // recorded planar base pose then places them in ground.
  FixedBaseMotion still;  // declared before sys, which keeps a reference to it
  SimbodySystem sys(model, still);
  SimTK::State s = sys.make_state(model, 0.0);
  auto column = [&](const std::string& name) {
    const int k = run.find(name);
    if (k < 0) throw Error("marker kinematics: the run has no column '" + name + "'");
    return k;
  };
  const int bx = column(kColumnBaseX), by = column(kColumnBaseY), bp = column("base_pitch");
  struct Slot { int joint, index, column; };
  std::vector<Slot> slots;
  for (size_t ji = 0; ji < model.joints.size(); ++ji)
    for (size_t i = 0; i < model.joints[ji].coordinates.size(); ++i)
      slots.push_back({static_cast<int>(ji), static_cast<int>(i), column(model.joints[ji].coordinates[i].name)});
  std::vector<const Marker*> marker(channels.size(), nullptr);
  for (size_t c = 0; c < channels.size(); ++c)
    for (const Marker& m : model.markers)
      if (m.name == channels[c].marker) marker[c] = &m;
  std::vector<std::vector<double>> out(channels.size(), std::vector<double>(times.size()));
  for (size_t i = 0; i < times.size(); ++i) {
    const double t = times[i];
    for (const Slot& q : slots)
      sys.joint_mobods[q.joint].setOneQ(s, q.index, interpolate(run.time_s, run.columns[q.column].values, t));
    sys.system.realize(s, SimTK::Stage::Position);
    const double x0 = interpolate(run.time_s, run.columns[bx].values, t), y0 = interpolate(run.time_s, run.columns[by].values, t);
    const double pitch = interpolate(run.time_s, run.columns[bp].values, t);
    const double cp = std::cos(pitch), sp = std::sin(pitch);
    for (size_t c = 0; c < channels.size(); ++c) {
      const Marker* m = marker[c];
      if (!m) throw Error("marker kinematics: model '" + model.name + "' has no marker '" + channels[c].marker + "'");
      const SimTK::Vec3 p = sys.mobods[m->body_index].findStationLocationInGround(
          s, SimTK::Vec3(m->position_m[0], m->position_m[1], m->position_m[2]));
      const double g[3] = {x0 + cp * p[0] - sp * p[1], y0 + sp * p[0] + cp * p[1], p[2]};
      out[c][i] = g[channels[c].marker_axis];
    }
  }
  return out;
}

MarkerRmse marker_rmse_of(const std::vector<Channel>& channels, const std::vector<std::vector<double>>& sim,
                          const std::vector<std::vector<double>>& exp) {
  MarkerRmse r;
  std::vector<double> sum;
  size_t n = 0;
  for (size_t c = 0; c < channels.size(); ++c) {
    if (channels[c].marker.empty()) continue;
    size_t k = 0;
    while (k < r.markers.size() && r.markers[k] != channels[c].marker) ++k;
    if (k == r.markers.size()) r.markers.push_back(channels[c].marker), sum.push_back(0.0);
    n = exp[c].size();
    for (size_t i = 0; i < n; ++i) sum[k] += (sim[c][i] - exp[c][i]) * (sim[c][i] - exp[c][i]);
  }
  if (r.markers.empty() || n == 0) throw Error("marker RMSE: no marker channels");
  double F = 0;
  for (size_t k = 0; k < sum.size(); ++k) {
    F += sum[k];
    r.rmse_m.push_back(std::sqrt(sum[k] / static_cast<double>(n)));
  }
  r.total_m = marker_rmse(F, static_cast<int>(n), static_cast<int>(r.markers.size()));
  return r;
}

}  // namespace ahtsim::identify
