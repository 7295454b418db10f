#pragma once
// What a torque-driven run's arm did (SPEC §14.1), recorded the same way by both engines:
// per joint the applied torque's peaks over the analysis window, whether and when its limit
// first bound (at every observation, step ends included), and on the output grid the arm's
// angle, rate and applied torque, all per arm (the modelled arm stands for `arms`).
#include <array>
#include <vector>

#include "ahtsim/engine/run_result.h"
#include "ahtsim/motion/arm_drive.h"

namespace ahtsim {

class ArmDriveRecord {
 public:
  explicit ArmDriveRecord(const ArmDrive& drive);
  /// τ^static of the modelled arm (all arms, N·m), found by the engine's static solve.
  void set_static_torque(const std::array<double, 3>& static_Nm);
  /// One observation at time `time_s` (s): the modelled arm's applied torques (all arms,
  /// N·m), which clamps acted, and the joint angles (rad) and rates (rad/s) of shaker/arm.h.
  void observe(double time_s, const std::array<double, 3>& applied_Nm, const std::array<bool, 3>& bound,
               const std::array<double, 3>& angle_rad, const std::array<double, 3>& rate_rad_per_s, bool on_grid,
               double window_start_s, double window_end_s);
  /// Appends the columns arm_<joint>_angle, _rate, _torque (as long as the series, NaN
  /// beyond a failed run's last row) and sets RunResult::arm_drive.
  void finish(RunResult& result);

 private:
  int arms_;
  std::array<std::vector<double>, 3> angle_, rate_, torque_;
  ArmDriveOutcome outcome_;
};

}  // namespace ahtsim
