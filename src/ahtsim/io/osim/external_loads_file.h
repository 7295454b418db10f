#pragma once
// OpenSim ExternalLoads files (the external_loads_file of an InverseDynamicsTool setup),
// read as OpenSim 4 reads them (opensim-core OpenSim/Simulation/Model/ExternalLoads.cpp,
// ExternalForce.cpp):
//   <ExternalLoads name="…">
//     <objects>
//       <ExternalForce name="…">
//         <applied_to_body>, <force_expressed_in_body> (default ground),
//         <point_expressed_in_body> (default ground), <force_identifier>,
//         <point_identifier>, <torque_identifier>, <data_source_name>
//       </ExternalForce> …
//     </objects>
//     <datafile>…</datafile>
//     <external_loads_model_kinematics_file>, <lowpass_cutoff_frequency_for_load_kinematics>
//   </ExternalLoads>
// An identifier is a column-label prefix: the columns whose labels begin with it, in the
// file's order, must be exactly three (Storage::getColumnIndicesForIdentifier).
// The datafile, when relative, is looked for as OpenSim does: first against the folder the
// tool runs in (the setup file's folder, OpenSim's working directory during the run), then
// against the ExternalLoads file's own folder (ExternalLoads::extendConnectToModel).
// OpenSim 4 no longer uses the load-kinematics file ("external_loads_model_kinematics_file
// option is not supported anymore") nor its cutoff; both are read and reported as ignored.
// Errors name the file, the line and the element.
#include <optional>
#include <string>
#include <vector>

namespace ahtsim::io::osim {

struct ExternalForceSpec {
  std::string name;
  std::string applied_to_body;
  std::string force_expressed_in_body = "ground";
  std::string point_expressed_in_body = "ground";
  std::string force_identifier;   ///< empty: no force
  std::string point_identifier;   ///< empty: applied at the body origin
  std::string torque_identifier;  ///< empty: no torque
  std::string data_source_name;
  std::string where;  ///< "file:line: <ExternalForce>" for messages about this force
};

struct ExternalLoadsSetup {
  std::string path;
  std::string name;
  std::string datafile;  ///< resolved (see above)
  std::string datafile_where;
  std::vector<ExternalForceSpec> forces;
  std::optional<std::string> model_kinematics_file;  ///< as written; ignored (OpenSim 4)
  std::optional<double> kinematics_cutoff_hz;         ///< as written; ignored (OpenSim 4)
};

/// Reads `path`; a relative datafile is tried against `run_folder` first, then against the
/// loads file's folder. Throws ahtsim::Error for malformed XML, a missing <ExternalLoads>,
/// an ExternalForce with neither force nor torque identifier, a point without a force, a
/// missing applied_to_body, or a datafile that is not given or not found.
ExternalLoadsSetup read_external_loads(const std::string& path, const std::string& run_folder);

}  // namespace ahtsim::io::osim
