#pragma once
// Dispatch over the passive joint laws (model.h PassiveLaw) by std::visit: each law's header
// gives joint_torque(law, θ, θ̇) and joint_elastic_energy(law, θ) for its struct, so a law
// in PassiveLaw without them does not compile.
#include <variant>

#include "ahtsim/laws/exponential_joint.h"
#include "ahtsim/laws/linear_joint.h"

namespace ahtsim::laws {

/// Generalized torque of any passive law (N·m), τ(θ, θ̇).
inline double joint_torque(const PassiveLaw& law, double angle_rad, double rate_rad_per_s) {
  return std::visit([&](const auto& l) { return joint_torque(l, angle_rad, rate_rad_per_s); }, law);
}
inline double joint_torque(const JointLaw& law, double angle_rad, double rate_rad_per_s) {
  return joint_torque(law.law, angle_rad, rate_rad_per_s);
}

/// Elastic energy stored by any passive law at angle θ (J), zero at θ₀.
inline double joint_elastic_energy(const PassiveLaw& law, double angle_rad) {
  return std::visit([&](const auto& l) { return joint_elastic_energy(l, angle_rad); }, law);
}

}  // namespace ahtsim::laws
