#pragma once
// Dispatch over the passive joint laws (PassiveLaw, model/schema.h) by std::visit: each law
// has law_torque(law, θ, θ̇) and law_elastic_energy(law, θ) here, so a law added to the
// variant without them does not compile. (They have names of their own: a law converts to
// PassiveLaw, so an overload of joint_torque itself would quietly call the variant's.)
#include <variant>

#include "ahtsim/laws/exponential_joint.h"
#include "ahtsim/laws/linear_joint.h"
#include "ahtsim/model/schema.h"

namespace ahtsim::laws {

inline double law_torque(const ExponentialLaw& law, double angle_rad, double rate_rad_per_s) {
  return exponential_joint_torque(law, angle_rad, rate_rad_per_s);
}
inline double law_elastic_energy(const ExponentialLaw& law, double angle_rad) {
  return exponential_elastic_energy(law, angle_rad - law.zero_angle_rad);
}

inline double law_torque(const LinearLaw& law, double angle_rad, double rate_rad_per_s) {
  return linear_joint_torque(law, angle_rad, rate_rad_per_s);
}
/// k (θ − θ₀)² / 2 (SPEC §3.1).
inline double law_elastic_energy(const LinearLaw& law, double angle_rad) {
  const double d = angle_rad - law.zero_angle_rad;
  return 0.5 * law.stiffness_Nm_per_rad * d * d;
}

/// Generalized torque of any passive law (N·m), τ(θ, θ̇).
inline double joint_torque(const PassiveLaw& law, double angle_rad, double rate_rad_per_s) {
  return std::visit([&](const auto& l) { return law_torque(l, angle_rad, rate_rad_per_s); }, law);
}
inline double joint_torque(const JointLaw& law, double angle_rad, double rate_rad_per_s) {
  return joint_torque(law.law, angle_rad, rate_rad_per_s);
}

/// Elastic energy stored by any passive law at angle θ (J), zero at θ₀.
inline double joint_elastic_energy(const PassiveLaw& law, double angle_rad) {
  return std::visit([&](const auto& l) { return law_elastic_energy(l, angle_rad); }, law);
}

}  // namespace ahtsim::laws
