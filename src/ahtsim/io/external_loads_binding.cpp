#include "ahtsim/io/external_loads_binding.h"

#include <fmt/format.h>

#include <algorithm>
#include <memory>

#include "ahtsim/error.h"
#include "ahtsim/io/sto_file.h"
#include "ahtsim/numerics/gcv_spline.h"

namespace ahtsim::io {
namespace {

using inverse::ExternalLoad;
using inverse::ExternalLoadSet;
using inverse::FrameIndex;
using osim::ExternalForceSpec;

// A frame named in an ExternalForce: a body, "/bodyset/<body>", or ground.
FrameIndex frame_named(const Model& m, const ExternalForceSpec& f, const char* property, std::string name) {
  const std::string written = name;
  if (name.rfind("/bodyset/", 0) == 0) name = name.substr(9);
  if (name == "/ground") name = "ground";
  if (const int i = m.find_body(name); i >= 0) return i;
  if (name == "ground") return -1;
  std::string bodies;
  for (const auto& b : m.bodies) bodies += (bodies.empty() ? "" : ", ") + b.name;
  throw Error(fmt::format("{}: <{}> '{}' is no body of model '{}' (bodies: {}; or ground)", f.where, property, written,
                          m.name, bodies));
}

// Storage::getColumnIndicesForIdentifier: the columns whose labels begin with the
// identifier, in the file's order; ExternalForce needs exactly three.
std::array<int, 3> columns_for(const TimeSeries& data, const ExternalForceSpec& f, const char* property,
                               const std::string& id, const std::string& origin) {
  std::vector<int> found;
  std::string names;
  for (size_t i = 0; i < data.columns.size(); ++i)
    if (data.columns[i].name.compare(0, id.size(), id) == 0) {
      found.push_back(static_cast<int>(i));
      names += (names.empty() ? "" : ", ") + data.columns[i].name;
    }
  if (found.size() != 3)
    throw Error(fmt::format("{}: <{}> '{}' must begin the labels of exactly 3 columns of {}, it begins {}{}", f.where,
                            property, id, origin, found.size(), found.empty() ? " (missing column)" : " (" + names + ")"));
  return {found[0], found[1], found[2]};
}

// ExternalForce::extendConnectToModel: Constant (1 sample), PiecewiseLinearFunction (2 or 3;
// outside the samples: the end segment's line), GCVSpline(3, …) (4 or more).
std::function<double(double)> of_time(const std::vector<double>& t, const std::vector<double>& v) {
  if (t.size() == 1) {
    const double c = v[0];
    return [c](double) { return c; };
  }
  if (t.size() <= 3)
    return [t, v](double x) {
      size_t k = std::upper_bound(t.begin(), t.end(), x) - t.begin();
      k = std::clamp<size_t>(k, 1, t.size() - 1);
      return v[k - 1] + (x - t[k - 1]) * (v[k] - v[k - 1]) / (t[k] - t[k - 1]);
    };
  // Simbody's spline is defined on the samples' span only: solve times are checked against
  // it (inverse_dynamics.cpp, within kLoadTimeTolerance_s) and clamped into it here.
  auto s = std::make_shared<const GcvSpline>(t, v, 3, 0.0);
  return [s](double x) { return s->value(std::clamp(x, s->first_time(), s->last_time())); };
}

void bind_columns(const TimeSeries& data, const std::array<int, 3>& cols, std::array<std::function<double(double)>, 3>& fn,
                  std::array<std::string, 3>& names) {
  for (int k = 0; k < 3; ++k) {
    fn[k] = of_time(data.time_s, data.columns[cols[k]].values);
    names[k] = data.columns[cols[k]].name;
  }
}

}  // namespace

ExternalLoadSet bind_external_loads(const Model& model, const osim::ExternalLoadsSetup& setup, const TimeSeries& data,
                                    const std::string& origin) {
  if (data.rows() == 0) throw Error(fmt::format("{}: no data rows (the loads of {} need at least one)", origin, setup.path));
  ExternalLoadSet set;
  set.datafile = origin;
  set.data_first_s = data.time_s.front();
  set.data_last_s = data.time_s.back();
  for (const ExternalForceSpec& f : setup.forces) {
    ExternalLoad l;
    l.name = f.name;
    l.applied_to = frame_named(model, f, "applied_to_body", f.applied_to_body);
    l.force_frame = frame_named(model, f, "force_expressed_in_body", f.force_expressed_in_body);
    l.has_force = !f.force_identifier.empty();
    l.has_point = !f.point_identifier.empty();
    l.has_torque = !f.torque_identifier.empty();
    if (l.has_force) bind_columns(data, columns_for(data, f, "force_identifier", f.force_identifier, origin), l.force, l.force_columns);
    if (l.has_point) {
      l.point_frame = frame_named(model, f, "point_expressed_in_body", f.point_expressed_in_body);
      bind_columns(data, columns_for(data, f, "point_identifier", f.point_identifier, origin), l.point, l.point_columns);
    }
    if (l.has_torque)
      bind_columns(data, columns_for(data, f, "torque_identifier", f.torque_identifier, origin), l.torque, l.torque_columns);
    if (l.applied_to < 0)
      set.notes.push_back(fmt::format("external force '{}' is applied to ground: it changes no generalized force", f.name));
    set.loads.push_back(std::move(l));
  }
  if (setup.model_kinematics_file)
    set.notes.push_back(fmt::format("{}: external_loads_model_kinematics_file '{}' ignored (OpenSim 4 no longer uses it)",
                                    setup.path, *setup.model_kinematics_file));
  if (setup.kinematics_cutoff_hz)
    set.notes.push_back(fmt::format("{}: lowpass_cutoff_frequency_for_load_kinematics {} ignored (OpenSim 4 no longer uses "
                                    "it; the load data are not filtered)",
                                    setup.path, *setup.kinematics_cutoff_hz));
  return set;
}

ExternalLoadSet read_external_loads_for(const Model& model, const std::string& loads_path, const std::string& run_folder) {
  const osim::ExternalLoadsSetup setup = osim::read_external_loads(loads_path, run_folder);
  const TimeSeries data = read_sto(setup.datafile);
  return bind_external_loads(model, setup, data, setup.datafile);
}

}  // namespace ahtsim::io
