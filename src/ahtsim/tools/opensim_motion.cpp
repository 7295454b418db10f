#include "ahtsim/tools/opensim_motion.h"

#include <cmath>

#include "ahtsim/io/sto_file.h"
#include "ahtsim/inverse/model_coordinates.h"

namespace ahtsim::tools {
namespace {

bool is_rotational(const Model& model, const std::string& name) {
  for (const auto& c : inverse::model_coordinates(model))
    if (c.name == name) return c.rotational;
  return false;
}

TimeSeries scaled(TimeSeries ts, const Model& model, double factor, const char* unit) {
  for (auto& c : ts.columns) {
    if (!is_rotational(model, c.name)) continue;
    for (double& v : c.values) v *= factor;
    c.unit = unit;
  }
  return ts;
}

}  // namespace

TimeSeries to_degrees(const TimeSeries& q, const Model& model) { return scaled(q, model, 180.0 / M_PI, "deg"); }
TimeSeries to_radians(const TimeSeries& q, const Model& model) { return scaled(q, model, M_PI / 180.0, "rad"); }

TimeSeries read_coordinates_file(const std::string& path, const Model& model, bool in_degrees_if_unsaid) {
  const io::StorageFile f = io::read_storage(path);
  return f.in_degrees.value_or(in_degrees_if_unsaid) ? to_radians(f.series, model) : f.series;
}

void write_coordinates_mot(const TimeSeries& q, const Model& model, const std::string& path) {
  io::write_sto(to_degrees(q, model), path, "Coordinates", true,
                {"", "Units are S.I. units (second, meters, Newtons, ...)", "Angles are in degrees.", ""});
}

}  // namespace ahtsim::tools
