#pragma once
// OpenSim InverseKinematicsTool setup files (OpenSim 3.3 and 4.x; e.g. the arm26 tutorial's
// arm26_Setup_InverseKinematics.xml). Read: model_file, marker_file, coordinate_file,
// IKTaskSet (IKMarkerTask and IKCoordinateTask: apply, weight, value_type, value),
// time_range, accuracy, constraint_weight, report_errors, results_directory,
// output_motion_file. Paths come back resolved against the setup file's folder, as OpenSim
// resolves them. Other elements are ignored.
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace ahtsim::io::osim {

struct IkMarkerTask {
  std::string name;
  bool apply = true;
  double weight = 1.0;
};

struct IkCoordinateTask {
  enum class ValueType { kDefaultValue, kManualValue, kFromFile };
  std::string name;
  bool apply = true;
  double weight = 1.0;
  ValueType value_type = ValueType::kDefaultValue;
  double value = 0.0;  ///< manual_value (rad or m, the model's units, as OpenSim stores it)
};

struct IkSetup {
  std::string setup_path;
  std::string tool_name;
  std::string model_file;
  std::string marker_file;
  std::optional<std::string> coordinate_file;
  std::vector<IkMarkerTask> marker_tasks;
  std::vector<IkCoordinateTask> coordinate_tasks;
  std::optional<std::array<double, 2>> time_range_s;
  double accuracy = 1e-5;
  double constraint_weight = 1e300;  ///< "infinity" = constraints strictly enforced
  bool report_errors = true;
  std::string output_motion_file;  ///< resolved (results_directory joined); empty if none
};

/// Throws ahtsim::Error naming the file, line and element for malformed content or a missing
/// model_file / marker_file.
IkSetup read_ik_setup(const std::string& path);

}  // namespace ahtsim::io::osim
