#pragma once
// Exponential flexion/extension law of a lumped neck joint (SPEC §3.2; thesis Eqs. 4.6,
// 4.7, 5.1, 6.8). The elastic torque on the child, as a function of φ = θ − θ₀, is −T(φ)
// with
//     T(φ) =  k_e (exp(B_e φ) − 1)      for φ ≥ +δ   (extension)
//     T(φ) = −k_f (exp(−B_f φ) − 1)     for φ ≤ −δ   (flexion)
// and, on [−δ, +δ], two cubic Hermite segments that join the branches with C¹ continuity
// through T(0) = 0 with slope m₀ = (k_f B_f + k_e B_e)/2 at zero. Beyond |Bφ| > 40 each
// branch continues linearly (C¹): no accepted state reaches that regime, but a rejected
// trial step of an explicit integrator can, and exp() would overflow (SPEC §13).
// The full joint torque adds viscous damping: τ = −T(θ − θ₀) − c θ̇.
#include "ahtsim/model/model.h"

namespace ahtsim::laws {

/// Elastic torque magnitude T(φ) (N·m) and its slope dT/dφ (N·m/rad).
struct TorqueAndSlope {
  double torque_Nm;
  double slope_Nm_per_rad;
};

/// T(φ) and T′(φ) of SPEC §3.2 at φ = θ − θ₀ (rad).
TorqueAndSlope exponential_elastic_torque(const ExponentialLaw& law, double phi_rad);

/// Generalized torque on the child coordinate: −T(θ − θ₀) − c θ̇ (N·m).
double exponential_joint_torque(const ExponentialLaw& law, double angle_rad, double rate_rad_per_s);

/// What the blend of SPEC §3.2 takes from the law alone: the branches' values and slopes at
/// ±δ and the slope m₀ at zero. An engine computes them once per law (exponential_blend_ends)
/// and spares every evaluation inside the blend the exp() of its end.
struct ExponentialBlendEnds {
  TorqueAndSlope extension_end{0.0, 0.0};  ///< T(+δ), T′(+δ)
  TorqueAndSlope flexion_end{0.0, 0.0};    ///< g_f(δ), g_f′(δ) of the flexion branch: T(−δ) = −g_f(δ)
  double slope_at_zero_Nm_per_rad = 0.0;   ///< m₀
};
ExponentialBlendEnds exponential_blend_ends(const ExponentialLaw& law);

/// exponential_elastic_torque and exponential_joint_torque with the law's blend ends
/// (exponential_blend_ends of the same law): the same numbers, bit for bit.
TorqueAndSlope exponential_elastic_torque(const ExponentialLaw& law, const ExponentialBlendEnds& ends, double phi_rad);
double exponential_joint_torque(const ExponentialLaw& law, const ExponentialBlendEnds& ends, double angle_rad,
                                double rate_rad_per_s);

/// Elastic energy ∫₀^φ T(s) ds at φ = θ − θ₀ (J).
double exponential_elastic_energy(const ExponentialLaw& law, double phi_rad);

/// Partial derivatives of exponential_joint_torque with respect to θ and θ̇.
struct TorquePartials {
  double d_angle;  ///< ∂τ/∂θ (N·m/rad)
  double d_rate;   ///< ∂τ/∂θ̇ (N·m·s/rad)
};
TorquePartials exponential_joint_torque_partials(const ExponentialLaw& law, double angle_rad);

/// Angle φ > 0 at which the extension branch reaches |T| = torque (low-load range of motion):
/// ln(1 + T/k_e)/B_e (SPEC §3.2), and the flexion counterpart ln(1 + T/k_f)/B_f.
double extension_range_of_motion(const ExponentialLaw& law, double torque_Nm);
double flexion_range_of_motion(const ExponentialLaw& law, double torque_Nm);

}  // namespace ahtsim::laws
