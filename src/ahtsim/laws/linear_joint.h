#pragma once
// Linear torsional spring-damper of the phantom's joints (SPEC §3.1; thesis Eq. 3.1):
//     τ = −k (θ − θ₀) − c θ̇.
#include "ahtsim/model/model.h"

namespace ahtsim::laws {

/// Generalized torque on the child coordinate (N·m).
inline double linear_joint_torque(const LinearLaw& law, double angle_rad, double rate_rad_per_s) {
  return -law.stiffness_Nm_per_rad * (angle_rad - law.zero_angle_rad) -
         law.damping_Nms_per_rad * rate_rad_per_s;
}

}  // namespace ahtsim::laws
