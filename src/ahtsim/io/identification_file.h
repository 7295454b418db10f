#pragma once
// Identification files (TOML, format "ahtsim-identify/1"), read into identify::Identification
// (identify/identification.h). Examples are in examples/identify/. By example:
//
//   format = "ahtsim-identify/1"
//   name = "phantom 200 g, synthetic recording"
//   model = "phantom-200g"                 # reference model name or model file (relative to this file)
//   set = { zero_angle = 0.0 }             # fixed changes to the model (optional)
//   [solver]  engine = "auto"  accuracy = 1e-7  output_step_s = 0.001
//   [base_motion]                          # measured torso pose (SPEC §5.1)
//   file = "phantom-base.csv"              # columns time, x, y, pitch (io/csv_file.h units)
//   cutoff_hz = 10.0                       # smoothing spline: cutoff, or smoothing_lambda = λ (s³)
//   [data]                                 # measured IMU channels (io/imu_csv.h)
//   file = "phantom-200g-imu.csv"
//   time_column = "time"  time_unit = "s"
//   resample_hz = 100.0                    # anti-aliased 250 → 100 Hz (SPEC §9), optional
//   [[data.channels]]
//   name = "a_x"  column = "ax"  unit = "m/s^2"  simulated = "head_imu_accel_x"  sigma = 0.1
//   [window]  start_s = 1.0  end_s = 5.0
//   [objective]  type = "weighted"         # Eq. 3.2; or "acceleration_magnitude" (Eq. 5.2, shake_frequency_hz optional)
//                                          # or "markers" (Eq. 4.8): then [markers], [head_load] and [fixed_base]
//                                          # (or [base_motion]) instead of [data]:
//   [markers]  file = "markers.trc"  axes = "xyz"
//   [[markers.marker]]  name = "F1"  trc = "F1"  body = "skull"  position_m = [0.1, 0.06, 0.02]
//   [head_load]  file = "load.csv"  force_x = "Fx"  force_y = "Fy"  torque_z = "Tz"  torque_unit = "N*mm"
//                frame = "head"  point_m = [0.12, 0.065, 0.0]
//   [fixed_base]  pose = [0.0, 0.0, 1.5708]   # x m, y m, pitch rad
//   [[parameters]]
//   name = "stiffness"  lower = 0.5  upper = 20.0  starts = [2.0, 4.0, 6.0]   # sd = … for sweeps
//   [fit]  max_iterations = 100  central_differences = false  relative_step = 1e-3  threads = 0
//   [sensitivity]  kind = "standard_score"  steps = [-2, -1, 0, 1, 2]  parameters = ["stiffness"]
//   [synthetic]  truth = { stiffness = 3.81, damping = 0.073 }  rate_hz = 250  seed = 1  ...   # every number required (docs/identification.md)
//
// Checked here: the structure, types, unknown keys (typos), lower < upper, every start within
// its bounds, a consistent number of starts, a positive window, positive σ. Checked when the
// problem is prepared (identify/simulation_objective.h), before anything runs or is written:
// the model and the parameter names, the data files and their columns.
#include <string>

#include "ahtsim/identify/identification.h"

namespace ahtsim::io {

identify::Identification parse_identification(const std::string& toml_text, const std::string& origin);

class TomlTable;
/// One [[parameters]] entry (name, lower, upper, starts, sd), checked as in identification
/// files; shared with calibration files (io/calibration_file.h).
identify::FreeParameter read_free_parameter(TomlTable& table);
/// The [fit] section into `fit`, checked as in identification files.
void read_fit_section(TomlTable& table, identify::FitOptions& fit);
identify::Identification read_identification_file(const std::string& path);

}  // namespace ahtsim::io
