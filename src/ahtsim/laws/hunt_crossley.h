#pragma once
// Hunt–Crossley point contact between two spheres or a half-space and a sphere, exactly as
// Simbody 3.7's HuntCrossleyForce computes it (SPEC §4; Simbody/src/HuntCrossleyForce.cpp,
// HuntCrossleyForceImpl::calcForce, and SimTKmath/Geometry/src/CollisionDetectionAlgorithm.cpp).
// Surface 1 and 2 are the two surfaces of a pair; the unit normal n points from surface 1
// into surface 2 (for a half-space, which is always surface 1, its outward normal).
//
//   Per surface i: stiffness E_i (Pa), dissipation c_i (s/m), friction μs_i, μd_i, μv_i (s/m).
//   s = E₂^(2/3)/(E₁^(2/3)+E₂^(2/3)),  E = (s E₁^(2/3))^(3/2),  c = c₁ s + c₂ (1 − s)
//   u = 2u₁u₂/(u₁+u₂) for each friction coefficient (0 if both are 0)
//   R = R₁R₂/(R₁+R₂)  (R₂ = ∞ for a half-space: R = R₁)
//   f  = (4/3) √R E x^(3/2) (1 + 1.5 c ẋ)          x penetration, ẋ = (v₁ − v₂)·n
//   normal force on surface 2:  max(f, 0) n,  on surface 1 the opposite.
//   Friction (Hollars), only while f > 0 (see below):
//     f_t = f [min(v_s/v_t, 1)(μd + 2(μs − μd)/(1 + (v_s/v_t)²)) + μv v_s]
//   along the tangential part of v₁ − v₂, on surface 2 (v_t = 0.01 m/s by default).
//   Contact point: the overlap's midpoint shifted by x(½ − s) along n, i.e. surface 1 takes
//   the fraction s of the penetration: point = (surface 1's undeformed surface) − s x n.
//
// Where f ≤ 0 (separating faster than 1/(1.5c)), Simbody 3.7 as shipped by Debian applies
// NO force at all, normal or friction: its calcForce has `if (f <= 0) return;` before the
// friction term (the 3.7-era source, e.g. antoinefalisse/simbody and gilserrancoli/simbody
// Simbody/src/HuntCrossleyForce.cpp; measured against libSimTKsimbody 3.7 by
// tests/laws/hunt_crossley_test.cpp). So friction always sees the clamped (positive) force;
// that is what is implemented here. Current Simbody master instead clamps only the normal
// part (`f > 0 ? f*normal : 0`) and applies friction with the unclamped, negative f.
// Caution for engines that use SimTK::HuntCrossleyForce itself: because 3.7 `return`s
// rather than `continue`s, one contact with f ≤ 0 also suppresses every contact after it
// in the same contact set for that evaluation; this law has no such coupling.
//
// Both the force and the contact point are symmetric under swapping surfaces 1 and 2
// (s ↔ 1 − s, n ↔ −n), so Simbody's choice of order (its sweep-and-prune sort, not the
// order surfaces were added) does not matter for sphere–sphere pairs.
#include <Eigen/Core>

namespace ahtsim::laws {

/// Material of one contact surface, as given to Simbody's HuntCrossleyForce::setBodyParameters.
struct HuntCrossleySurface {
  double stiffness_Pa = 0.0;              ///< E_i (plane-strain modulus)
  double dissipation_s_per_m = 0.0;       ///< c_i
  double static_friction = 0.0;           ///< μs_i
  double dynamic_friction = 0.0;          ///< μd_i
  double viscous_friction_s_per_m = 0.0;  ///< μv_i
};

/// Combined parameters of an ordered pair (surface 1, surface 2).
struct HuntCrossleyPairParameters {
  double effective_stiffness_Pa = 0.0;  ///< E
  double dissipation_s_per_m = 0.0;     ///< c
  double stiffness_fraction = 0.5;      ///< s: fraction of the penetration taken by surface 1
  double mu_s = 0.0, mu_d = 0.0, mu_v = 0.0;  ///< μs, μd, μv (μv in s/m)
};

/// Simbody's combination rules (header comment). Order matters only for s (s ↔ 1 − s).
HuntCrossleyPairParameters combine(const HuntCrossleySurface& surface1,
                                   const HuntCrossleySurface& surface2);

/// R = R₁R₂/(R₁+R₂); an infinite radius (half-space) gives the other radius.
double effective_radius(double radius1_m, double radius2_m);

/// f = (4/3)√R E x^(3/2)(1 + 1.5 c ẋ) without the clamp, 0 where x ≤ 0 (N); may be negative.
double hunt_crossley_unclamped_normal_force(const HuntCrossleyPairParameters& pair,
                                            double effective_radius_m, double penetration_m,
                                            double penetration_rate_mps);

/// max(f, 0): the normal force Simbody applies (N).
double hunt_crossley_normal_force(const HuntCrossleyPairParameters& pair,
                                  double effective_radius_m, double penetration_m,
                                  double penetration_rate_mps);

constexpr double kDefaultTransitionVelocity_mps = 0.01;  ///< Simbody's default v_t

/// Hollars friction: normal_force_N · [min(v_s/v_t,1)(μd + 2(μs−μd)/(1+(v_s/v_t)²)) + μv v_s]
/// (N), for slip speed v_s ≥ 0. Simbody 3.7 passes the (positive) normal force.
double hollars_friction_force(const HuntCrossleyPairParameters& pair, double slip_speed_mps,
                              double normal_force_N,
                              double transition_velocity_mps = kDefaultTransitionVelocity_mps);

/// A sphere and its rigid-body velocity (all in ground).
struct ContactSphere {
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();
  double radius_m = 0.0;
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();  ///< velocity of the centre
  Eigen::Vector3d angular_velocity_radps = Eigen::Vector3d::Zero();
};

/// A half-space {p : (p − point)·outward_normal < 0} and its rigid-body velocity (in ground).
struct ContactHalfSpace {
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();  ///< a point on the boundary plane
  Eigen::Vector3d outward_normal = Eigen::Vector3d::UnitY();  ///< need not be unit length
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();  ///< velocity of point_m
  Eigen::Vector3d angular_velocity_radps = Eigen::Vector3d::Zero();
};

/// Kinematics of one contact, in ground.
struct ContactKinematics {
  bool in_contact = false;           ///< penetration > 0 (Simbody's test); the rest is 0 if not
  double penetration_m = 0.0;        ///< x
  /// x whether or not in contact (negative: the surfaces' gap), set in every case.
  double signed_penetration_m = 0.0;
  double penetration_rate_mps = 0.0; ///< ẋ = (v₁ − v₂)·n at the contact point
  double effective_radius_m = 0.0;   ///< R
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();    ///< unit, from surface 1 into surface 2
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();   ///< contact point (force application)
  Eigen::Vector3d slip_velocity_mps = Eigen::Vector3d::Zero();  ///< tangential part of v₁ − v₂
};

/// Sphere 1 – sphere 2: n = (c₂ − c₁)/|c₂ − c₁|, x = R₁ + R₂ − |c₂ − c₁|,
/// point = c₁ + (R₁ − x/2)n + x(½ − s)n. Coincident centres give no contact (as Simbody).
ContactKinematics sphere_sphere_contact(const ContactSphere& sphere1, const ContactSphere& sphere2,
                                        double stiffness_fraction);

/// Half-space (surface 1) – sphere (surface 2): n = outward normal,
/// x = R − (c − p₀)·n, point = c − (R − x/2)n + x(½ − s)n.
ContactKinematics half_space_sphere_contact(const ContactHalfSpace& half_space,
                                            const ContactSphere& sphere,
                                            double stiffness_fraction);

/// Total force on surface 2 (N, ground), applied at contact.point_m; surface 1 receives the
/// opposite force at the same point. Simbody 3.7's behaviour: zero if f ≤ 0 or not in
/// contact, else f n plus Hollars friction with f along the slip velocity (none if v_s = 0).
Eigen::Vector3d hunt_crossley_force_on_surface2(
    const HuntCrossleyPairParameters& pair, const ContactKinematics& contact,
    double transition_velocity_mps = kDefaultTransitionVelocity_mps);

}  // namespace ahtsim::laws
