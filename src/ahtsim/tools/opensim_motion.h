#pragma once
// Coordinates between ahtsim (SI: rad, m) and OpenSim motion files (.mot / .sto, rotational
// coordinates in degrees when the header says inDegrees=yes). Which columns are rotational
// comes from the model.
#include <string>

#include "ahtsim/model/model.h"
#include "ahtsim/numerics/time_series.h"

namespace ahtsim::tools {

/// Rotational coordinate columns (unit "rad" or named as a rotational model coordinate)
/// converted to degrees (unit "deg"); others unchanged.
TimeSeries to_degrees(const TimeSeries& coordinates_rad, const Model& model);
/// Columns named as rotational model coordinates converted from degrees to radians.
TimeSeries to_radians(const TimeSeries& coordinates_deg, const Model& model);

/// Reads a .mot/.sto of coordinates into SI units: degrees → radians for the model's
/// rotational coordinates when the file says inDegrees=yes (or, with no such header line,
/// when `in_degrees_if_unsaid`).
TimeSeries read_coordinates_file(const std::string& path, const Model& model, bool in_degrees_if_unsaid);

/// Writes coordinates (rad, m) as OpenSim writes an IK result: name "Coordinates",
/// inDegrees=yes, rotational columns in degrees, OpenSim's two description lines.
void write_coordinates_mot(const TimeSeries& coordinates_rad, const Model& model, const std::string& path);

}  // namespace ahtsim::tools
