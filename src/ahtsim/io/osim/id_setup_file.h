#pragma once
// OpenSim InverseDynamicsTool setup files (e.g. the arm26 tutorial's
// arm26_Setup_InverseDynamics.xml). Read: model_file, coordinates_file,
// coordinates_in_degrees, lowpass_cutoff_frequency_for_coordinates (negative = no filter, the
// default −1), time_range, forces_to_exclude, external_loads_file, results_directory,
// output_gen_force_file. Paths come back resolved against the setup file's folder.
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace ahtsim::io::osim {

struct IdSetup {
  std::string setup_path;
  std::string tool_name;
  std::string model_file;
  std::optional<std::string> coordinates_file;
  /// OpenSim 3's property; OpenSim 4 goes by the file's own inDegrees header instead, which
  /// the tool prefers when the file has one.
  std::optional<bool> coordinates_in_degrees;
  double lowpass_cutoff_hz = -1.0;
  std::optional<std::array<double, 2>> time_range_s;
  std::vector<std::string> forces_to_exclude;
  std::optional<std::string> external_loads_file;
  std::string output_gen_force_file;  ///< resolved (results_directory joined); empty if none
};

IdSetup read_id_setup(const std::string& path);

}  // namespace ahtsim::io::osim
