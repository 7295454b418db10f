#pragma once
// Measured marker trajectories, as a TRC file holds them (read and written by
// io/trc_file.h): named markers, their positions in metres in the lab axes at each frame's
// time, and the file's rate and frame metadata. Consumed by inverse kinematics
// (inverse/inverse_kinematics.h) and the quasi-static marker objective (identify/, SPEC §9).
#include <array>
#include <string>
#include <vector>

namespace ahtsim {

struct MarkerTrajectories {
  double data_rate_hz = 0.0;
  double camera_rate_hz = 0.0;
  double orig_data_rate_hz = 0.0;
  int orig_data_start_frame = 1;
  int orig_num_frames = 0;
  std::string units = "m";  ///< the file's Units; positions below are always metres
  std::vector<std::string> marker_names;
  std::vector<int> frame_numbers;
  std::vector<double> time_s;
  /// positions_m[frame][marker] in metres, in the file's (lab) axes; NaN when missing.
  std::vector<std::vector<std::array<double, 3>>> positions_m;

  size_t frames() const { return time_s.size(); }
  /// Index of the marker with this name, or -1.
  int find(const std::string& name) const;
};

}  // namespace ahtsim
