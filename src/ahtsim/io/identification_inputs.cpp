#include "ahtsim/io/identification_inputs.h"

#include <filesystem>

#include "ahtsim/error.h"
#include "ahtsim/io/base_motion_storage.h"
#include "ahtsim/io/csv_file.h"
#include "ahtsim/io/imu_csv.h"
#include "ahtsim/io/model_file.h"
#include "ahtsim/io/sto_file.h"
#include "ahtsim/io/trc_file.h"

namespace ahtsim::io {
namespace {

using identify::Identification;

// Throws ahtsim::Error "origin: key: data file 'path' does not exist" unless `path` is a file.
void require_file(const std::string& path, const std::string& origin, const std::string& key) {
  if (!std::filesystem::is_regular_file(path))
    throw Error(origin + ": " + key + ": data file '" + path + "' does not exist");
}

bool is_storage_file(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  return ext == ".sto" || ext == ".mot";
}

// Factor to SI of a force or torque unit; the file field wins, else the header's, else SI.
double si_factor(const std::string& field_unit, const std::string& header_unit, bool torque, const std::string& where) {
  auto normal = [](std::string u) {
    if (u == "N.m" || u == "Nm" || u == "N m" || u == "N·m") return std::string("N*m");
    if (u == "N.mm" || u == "Nmm" || u == "N mm" || u == "N·mm") return std::string("N*mm");
    return u;
  };
  const std::string f = normal(field_unit), h = normal(header_unit);
  if (!f.empty() && !h.empty() && f != h)
    throw Error(where + ": the file's header says '" + header_unit + "', the identification file says '" + field_unit + "'");
  const std::string u = !f.empty() ? f : !h.empty() ? h : (torque ? "N*m" : "N");
  if (!torque && u == "N") return 1.0;
  if (torque && u == "N*m") return 1.0;
  if (torque && u == "N*mm") return 1e-3;
  throw Error(where + ": unit '" + u + "' is not " + (torque ? "N*m or N*mm" : "N"));
}

std::string missing_column(const TimeSeries& s, const std::string& path, const std::string& field, const std::string& column) {
  std::string names;
  for (const auto& c : s.columns) names += (names.empty() ? "" : ", ") + c.name;
  return path + ": column '" + column + "' (head_load." + field + ") does not exist; the file has: " + names;
}

// The IMU channels of the identification, named after each channel, in SI units.
TimeSeries read_recording(const Identification& id) {
  require_file(id.data_file, id.origin, "data.file");
  ImuCsvMapping mapping;
  mapping.time_column = id.time_column;
  mapping.time_unit = id.time_unit;
  for (const identify::Channel& c : id.channels) mapping.columns.push_back({c.file_column, c.name, c.unit, c.negate});
  return read_imu_csv(id.data_file, mapping);
}

MarkerTrajectories read_markers(const Identification& id) {
  require_file(id.quasi_static.marker_file, id.origin, "markers.file");
  return read_trc(id.quasi_static.marker_file);
}

}  // namespace

TimeSeries read_base_poses(const Identification& id) {
  require_file(id.base_motion_file, id.origin, "base_motion.file");
  try {
    return read_planar_pose(id.base_motion_file, id.base_columns, parse_base_motion_format(id.base_format, "base_motion.format"));
  } catch (const Error& e) {
    throw Error(id.origin + ": base_motion: " + e.what());
  }
}

TimeSeries read_head_load(const Identification& id) {
  const auto& q = id.quasi_static;
  require_file(q.load_file, id.origin, "head_load.file");
  TimeSeries raw;
  if (is_storage_file(q.load_file)) {
    if (q.load_time_column != "time")
      throw Error(id.origin + ": head_load.time_column: a storage file's time column is 'time', not '" + q.load_time_column + "'");
    raw = read_sto(q.load_file);
  } else {
    raw = read_csv_time_series(q.load_file, q.load_time_column);
  }
  TimeSeries out;
  out.time_s = raw.time_s;
  const struct { const char* field; const std::string& column; const std::string& unit; bool torque; const char* name; } cols[] = {
      {"force_x", q.force_x_column, q.force_unit, false, "force_x"},
      {"force_y", q.force_y_column, q.force_unit, false, "force_y"},
      {"torque_z", q.torque_z_column, q.torque_unit, true, "torque_z"}};
  for (const auto& c : cols) {
    const int k = raw.find(c.column);
    if (k < 0) throw Error(missing_column(raw, q.load_file, c.field, c.column));
    const double f = si_factor(c.unit, raw.columns[k].unit, c.torque,
                               q.load_file + ": column '" + c.column + "' (head_load." + c.field + ")");
    std::vector<double> v = raw.columns[k].values;
    for (double& x : v) x *= f;
    out.columns.push_back({c.name, c.torque ? "N*m" : "N", v});
  }
  if (out.rows() < 1) throw Error(q.load_file + ": no samples");
  return out;
}

identify::IdentificationInputs read_identification_inputs(const Identification& id) {
  identify::IdentificationInputs in;
  in.model = load_model(id.model);
  const bool markers = id.objective == identify::ObjectiveKind::kMarkerDistance;
  if (!id.base_motion_file.empty() || !markers) in.base_poses = read_base_poses(id);
  if (markers) {
    in.markers = read_markers(id);
    in.head_load = read_head_load(id);
  } else {
    in.recording = read_recording(id);
  }
  return in;
}

}  // namespace ahtsim::io
