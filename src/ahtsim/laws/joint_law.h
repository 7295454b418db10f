#pragma once
// Dispatch over the passive joint laws (PassiveLaw, model/schema.h) by std::visit: each law
// has law_torque(law, θ, θ̇, h), law_state_count(law), law_state_derivative(law, θ, θ̇, h, ḣ)
// and law_elastic_energy(law, θ) here, so a law added to the variant without them does not
// compile. (They have names of their own: a law converts to PassiveLaw, so an overload of
// joint_torque itself would quietly call the variant's.)
//
// Internal states (SPEC §14.4): the rate-dependent laws (qlv, standard-linear-solid) carry
// law_state_count(law) states h (N·m) that an engine integrates with the model (ḣ from
// law_state_derivative); the elastic laws carry none. Every state is 0 in the relaxed
// state, where an engine starts them (at the start of the settling phase, SPEC §11.1).
#include <variant>

#include "ahtsim/laws/exponential_joint.h"
#include "ahtsim/laws/linear_joint.h"
#include "ahtsim/laws/qlv_joint.h"
#include "ahtsim/laws/standard_linear_solid.h"
#include "ahtsim/model/schema.h"

namespace ahtsim::laws {

inline double law_torque(const ExponentialLaw& law, double angle_rad, double rate_rad_per_s, const double*) {
  return exponential_joint_torque(law, angle_rad, rate_rad_per_s);
}
inline double law_elastic_energy(const ExponentialLaw& law, double angle_rad) {
  return exponential_elastic_energy(law, angle_rad - law.zero_angle_rad);
}

inline double law_torque(const LinearLaw& law, double angle_rad, double rate_rad_per_s, const double*) {
  return linear_joint_torque(law, angle_rad, rate_rad_per_s);
}
/// k (θ − θ₀)² / 2 (SPEC §3.1).
inline double law_elastic_energy(const LinearLaw& law, double angle_rad) {
  const double d = angle_rad - law.zero_angle_rad;
  return 0.5 * law.stiffness_Nm_per_rad * d * d;
}

inline double law_torque(const QlvLaw& law, double angle_rad, double rate_rad_per_s, const double* h) {
  return qlv_joint_torque(law, angle_rad, rate_rad_per_s, h);
}
/// G∞ ∫₀^φ T: the relaxed law's energy (the states' share needs the states).
inline double law_elastic_energy(const QlvLaw& law, double angle_rad) {
  return qlv_relaxed_energy(law, angle_rad - law.zero_angle_rad);
}

inline double law_torque(const StandardLinearSolidLaw& law, double angle_rad, double rate_rad_per_s, const double* h) {
  return sls_joint_torque(law, angle_rad, rate_rad_per_s, h[0]);
}
/// k₁ φ²/2: the relaxed law's energy (the Maxwell arm's share needs the state).
inline double law_elastic_energy(const StandardLinearSolidLaw& law, double angle_rad) {
  return sls_stored_energy(law, angle_rad, 0.0);
}

inline int law_state_count(const ExponentialLaw&) { return 0; }
inline int law_state_count(const LinearLaw&) { return 0; }
inline int law_state_count(const QlvLaw& law) { return qlv_state_count(law); }
inline int law_state_count(const StandardLinearSolidLaw&) { return 1; }

inline void law_state_derivative(const ExponentialLaw&, double, double, const double*, double*) {}
inline void law_state_derivative(const LinearLaw&, double, double, const double*, double*) {}
inline void law_state_derivative(const QlvLaw& law, double angle_rad, double rate_rad_per_s, const double* h, double* hdot) {
  qlv_state_derivative(law, angle_rad, rate_rad_per_s, h, hdot);
}
inline void law_state_derivative(const StandardLinearSolidLaw& law, double, double rate_rad_per_s, const double* h, double* hdot) {
  hdot[0] = sls_state_derivative(law, rate_rad_per_s, h[0]);
}

/// The number of internal states of any passive law (0 for the elastic laws).
inline int joint_state_count(const PassiveLaw& law) {
  return std::visit([](const auto& l) { return law_state_count(l); }, law);
}

/// Generalized torque of any passive law (N·m), τ(θ, θ̇, h), h its joint_state_count states.
inline double joint_torque(const PassiveLaw& law, double angle_rad, double rate_rad_per_s, const double* h) {
  return std::visit([&](const auto& l) { return law_torque(l, angle_rad, rate_rad_per_s, h); }, law);
}
/// τ(θ, θ̇) of a law without internal states; a rate-dependent law with every state relaxed (0).
inline double joint_torque(const PassiveLaw& law, double angle_rad, double rate_rad_per_s) {
  static constexpr double kRelaxed[64] = {};
  return joint_torque(law, angle_rad, rate_rad_per_s, kRelaxed);
}
inline double joint_torque(const JointLaw& law, double angle_rad, double rate_rad_per_s) {
  return joint_torque(law.law, angle_rad, rate_rad_per_s);
}

/// An exponential law's blend ends (exponential_blend_ends), zero for any other law: what
/// the joint_torque below takes to spare an exponential law's evaluations their exp() inside
/// the blend. Engines compute it once per law when they compile a model.
inline ExponentialBlendEnds blend_ends(const PassiveLaw& law) {
  const auto* e = std::get_if<ExponentialLaw>(&law);
  return e ? exponential_blend_ends(*e) : ExponentialBlendEnds{};
}
/// joint_torque of `law` with its blend_ends: the same numbers, bit for bit.
inline double joint_torque(const PassiveLaw& law, const ExponentialBlendEnds& ends, double angle_rad, double rate_rad_per_s,
                           const double* h) {
  if (const auto* e = std::get_if<ExponentialLaw>(&law)) return exponential_joint_torque(*e, ends, angle_rad, rate_rad_per_s);
  return joint_torque(law, angle_rad, rate_rad_per_s, h);
}
inline double joint_torque(const PassiveLaw& law, const ExponentialBlendEnds& ends, double angle_rad, double rate_rad_per_s) {
  if (const auto* e = std::get_if<ExponentialLaw>(&law)) return exponential_joint_torque(*e, ends, angle_rad, rate_rad_per_s);
  return joint_torque(law, angle_rad, rate_rad_per_s);
}

/// ḣ of any passive law's internal states into hdot (nothing for the elastic laws).
inline void joint_state_derivative(const PassiveLaw& law, double angle_rad, double rate_rad_per_s, const double* h, double* hdot) {
  std::visit([&](const auto& l) { law_state_derivative(l, angle_rad, rate_rad_per_s, h, hdot); }, law);
}

/// Elastic energy stored by any passive law at angle θ (J), zero at θ₀ (for a
/// rate-dependent law, with its states relaxed).
inline double joint_elastic_energy(const PassiveLaw& law, double angle_rad) {
  return std::visit([&](const auto& l) { return law_elastic_energy(l, angle_rad); }, law);
}

}  // namespace ahtsim::laws
