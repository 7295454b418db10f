#pragma once
// OpenSim model files (.osim) into ahtsim's Model: OpenSim 4.x documents and the 3.3
// layout (joints nested in bodies). Imported: Ground, Body (mass, mass_center, inertia),
// PhysicalOffsetFrame, gravity, the joints of osim_joints.cpp, Coordinates (default value
// and speed, range, clamped, locked, prescribed with its prescribed_function), Markers,
// and the forces of osim_forces.cpp. Everything else (muscles, actuators, controllers,
// constraints, probes, wrapping, display geometry) is skipped and listed in one warning.
//
// The base: OpenSim's Ground becomes a body named "ground" (kGroundBodyName) that is the
// Model's base (held still or moved by the base motion; its mass properties are a
// placeholder that nothing uses), unless the document was written by ahtsim's exporter,
// whose annotation names the base body (the torso, on its three-coordinate base joint,
// which the import drops in favour of ahtsim's prescribed base), or options.base_body
// names another body attached to ground by a joint, which is then dropped likewise.
// The head (the body whose kinematics are the outputs): options.head_body, else the
// exporter's annotation, else the last body of the BodySet.
#include <string>
#include <vector>

#include "ahtsim/model/model.h"

namespace ahtsim::io {

struct OsimImportOptions {
  std::string base_body;  ///< empty: as described above
  std::string head_body;  ///< empty: as described above
  /// Read ahtsim's own exported neck law (an ExpressionBasedCoordinateForce in the exact
  /// form format_osim writes) back as the ExponentialLaw it came from; when false, or for
  /// any other expression, the force stays an ExpressionForce evaluated by muparser.
  bool recognise_ahtsim_laws = true;
};

struct OsimImport {
  Model model;
  std::vector<std::string> skipped;         ///< components not imported
  std::vector<std::string> approximations;  ///< components imported with a documented change
  /// The one warning to show (empty when nothing was skipped or changed).
  std::string warning() const;
};

/// Parses and validates; throws ahtsim::Error with file, line and element.
OsimImport parse_osim(const std::string& xml_text, const std::string& origin, const OsimImportOptions& options = {});
OsimImport read_osim_file(const std::string& path, const OsimImportOptions& options = {});

}  // namespace ahtsim::io
