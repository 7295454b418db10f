#include "ahtsim/io/base_motion_storage.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <filesystem>

#include "ahtsim/error.h"
#include "ahtsim/io/base_motion_csv.h"
#include "ahtsim/io/sto_file.h"

namespace ahtsim::io {
namespace {

std::vector<std::string> labels(const TimeSeries& ts) {
  std::vector<std::string> out;
  for (const auto& c : ts.columns) out.push_back(c.name);
  return out;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string by_suffix(const TimeSeries& ts, const std::string& suffix, const std::string& path) {
  std::vector<std::string> found;
  for (const auto& c : ts.columns)
    if (ends_with(c.name, suffix)) found.push_back(c.name);
  if (found.size() != 1)
    throw Error(fmt::format("{}: {} columns end in '{}' ({}); name the base columns with --base-columns X,Y,PITCH "
                            "(the file has: {})",
                            path, found.size(), suffix, fmt::join(found, ", "), fmt::join(labels(ts), ", ")));
  return found[0];
}

TimeSeries::Column take(const TimeSeries& ts, const std::string& name, const char* as, const char* unit,
                        double scale, const std::string& path) {
  const int i = ts.find(name);
  if (i < 0)
    throw Error(fmt::format("{}: base column '{}' is not in the file (it has: {})", path, name, fmt::join(labels(ts), ", ")));
  TimeSeries::Column c{as, unit, ts.columns[i].values};
  for (double& v : c.values) v *= scale;
  return c;
}

}  // namespace

TimeSeries read_planar_pose_storage(const std::string& path, const std::optional<BaseColumns>& columns) {
  const StorageFile f = read_storage(path);
  const BaseColumns names =
      columns ? *columns
              : BaseColumns{by_suffix(f.series, "_tx", path), by_suffix(f.series, "_ty", path), by_suffix(f.series, "_rz", path)};
  TimeSeries out;
  out.time_s = f.series.time_s;
  const double pitch_scale = f.in_degrees.value_or(false) ? M_PI / 180.0 : 1.0;
  out.columns = {take(f.series, names[0], "x_m", "m", 1.0, path), take(f.series, names[1], "y_m", "m", 1.0, path),
                 take(f.series, names[2], "pitch_rad", "rad", pitch_scale, path)};
  return out;
}

std::unique_ptr<SplineBaseMotion> read_base_motion(const std::string& path, double cutoff_hz,
                                                   const std::optional<BaseColumns>& columns) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".csv") {
    if (columns) throw Error(fmt::format("{}: --base-columns applies to .mot/.sto files (a CSV names time, x, y, pitch)", path));
    return read_base_motion_csv(path, cutoff_hz);
  }
  if (ext != ".mot" && ext != ".sto")
    throw Error(fmt::format("{}: a base motion file must be .csv, .mot or .sto", path));
  return std::make_unique<SplineBaseMotion>(
      SplineBaseMotion::with_cutoff(read_planar_pose_storage(path, columns), cutoff_hz, path));
}

}  // namespace ahtsim::io
