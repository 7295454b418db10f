#include "ahtsim/engine/arm_drive_record.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace ahtsim {

ArmDriveRecord::ArmDriveRecord(const ArmDrive& d) : arms_(d.arms) {
  outcome_.arms = d.arms;
  for (int j = 0; j < 3; ++j) {
    outcome_.limit_positive_Nm[j] = d.limit_positive_Nm[j];
    outcome_.limit_negative_Nm[j] = d.limit_negative_Nm[j];
  }
}

void ArmDriveRecord::set_static_torque(const std::array<double, 3>& static_Nm) {
  for (int j = 0; j < 3; ++j) outcome_.static_torque_Nm[j] = static_Nm[j] / arms_;
}

void ArmDriveRecord::observe(double t, const std::array<double, 3>& tau, const std::array<bool, 3>& bound,
                             const std::array<double, 3>& angle, const std::array<double, 3>& rate, bool on_grid,
                             double window_start, double window_end) {
  for (int j = 0; j < 3; ++j) {
    const double per_arm = tau[j] / arms_;
    if (t >= window_start && t <= window_end) {
      outcome_.peak_positive_Nm[j] = std::max(outcome_.peak_positive_Nm[j], per_arm);
      outcome_.peak_negative_Nm[j] = std::max(outcome_.peak_negative_Nm[j], -per_arm);
    }
    if (bound[j] && !outcome_.limit_bound[j]) outcome_.limit_bound[j] = true, outcome_.first_bound_time_s[j] = t;
    if (!on_grid) continue;
    angle_[j].push_back(angle[j]);
    rate_[j].push_back(rate[j]);
    torque_[j].push_back(per_arm);
  }
}

void ArmDriveRecord::finish(RunResult& r) {
  const char* names[3] = {"shoulder", "elbow", "wrist"};
  for (int j = 0; j < 3; ++j) {
    for (auto* v : {&angle_[j], &rate_[j], &torque_[j]}) v->resize(r.series.rows(), std::nan(""));
    r.series.columns.push_back({std::string("arm_") + names[j] + "_angle", "rad", std::move(angle_[j])});
    r.series.columns.push_back({std::string("arm_") + names[j] + "_rate", "rad/s", std::move(rate_[j])});
    r.series.columns.push_back({std::string("arm_") + names[j] + "_torque", "N*m", std::move(torque_[j])});
  }
  r.arm_drive = outcome_;
}

}  // namespace ahtsim
