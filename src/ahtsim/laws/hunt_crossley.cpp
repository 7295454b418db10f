#include "ahtsim/laws/hunt_crossley.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace ahtsim::laws {
namespace {

// Simbody's pair friction coefficient: harmonic-mean style, 0 when both are 0.
double combine_friction(double u1, double u2) {
  return (u1 != 0 || u2 != 0) ? 2 * u1 * u2 / (u1 + u2) : 0.0;
}

Eigen::Vector3d station_velocity(const Eigen::Vector3d& reference_m,
                                 const Eigen::Vector3d& velocity_mps,
                                 const Eigen::Vector3d& angular_velocity_radps,
                                 const Eigen::Vector3d& point_m) {
  return velocity_mps + angular_velocity_radps.cross(point_m - reference_m);
}

// Fills the rate and slip from the two surfaces' velocities at the contact point.
void set_relative_velocity(ContactKinematics& k, const Eigen::Vector3d& v1,
                           const Eigen::Vector3d& v2) {
  const Eigen::Vector3d v = v1 - v2;
  k.penetration_rate_mps = v.dot(k.normal);
  k.slip_velocity_mps = v - k.penetration_rate_mps * k.normal;
}

}  // namespace

HuntCrossleyPairParameters combine(const HuntCrossleySurface& surface1,
                                   const HuntCrossleySurface& surface2) {
  // Simbody stores each stiffness as E^(2/3) (HuntCrossleyForceImpl::Parameters).
  const double k1 = std::pow(surface1.stiffness_Pa, 2.0 / 3.0);
  const double k2 = std::pow(surface2.stiffness_Pa, 2.0 / 3.0);
  HuntCrossleyPairParameters pair;
  pair.stiffness_fraction = k2 / (k1 + k2);
  pair.effective_stiffness_Pa = std::pow(pair.stiffness_fraction * k1, 1.5);
  pair.dissipation_s_per_m = surface1.dissipation_s_per_m * pair.stiffness_fraction +
                             surface2.dissipation_s_per_m * (1 - pair.stiffness_fraction);
  pair.mu_s = combine_friction(surface1.static_friction, surface2.static_friction);
  pair.mu_d = combine_friction(surface1.dynamic_friction, surface2.dynamic_friction);
  pair.mu_v = combine_friction(surface1.viscous_friction_s_per_m, surface2.viscous_friction_s_per_m);
  return pair;
}

double effective_radius(double radius1_m, double radius2_m) {
  if (std::isinf(radius1_m)) return radius2_m;
  if (std::isinf(radius2_m)) return radius1_m;
  return radius1_m * radius2_m / (radius1_m + radius2_m);
}

double hunt_crossley_unclamped_normal_force(const HuntCrossleyPairParameters& pair,
                                            double effective_radius_m, double penetration_m,
                                            double penetration_rate_mps) {
  if (!(penetration_m > 0)) return 0.0;
  // x^(3/2) as x·√x: the same number, without pow() (hot in the chain engine).
  const double hertz = (4.0 / 3.0) * std::sqrt(effective_radius_m) * pair.effective_stiffness_Pa *
                       penetration_m * std::sqrt(penetration_m);
  return hertz * (1 + 1.5 * pair.dissipation_s_per_m * penetration_rate_mps);
}

double hunt_crossley_normal_force(const HuntCrossleyPairParameters& pair,
                                  double effective_radius_m, double penetration_m,
                                  double penetration_rate_mps) {
  return std::max(0.0, hunt_crossley_unclamped_normal_force(pair, effective_radius_m,
                                                            penetration_m, penetration_rate_mps));
}

double hollars_friction_force(const HuntCrossleyPairParameters& pair, double slip_speed_mps,
                              double normal_force_N, double transition_velocity_mps) {
  const double r = slip_speed_mps / transition_velocity_mps;
  return normal_force_N * (std::min(r, 1.0) * (pair.mu_d + 2 * (pair.mu_s - pair.mu_d) / (1 + r * r)) +
                           pair.mu_v * slip_speed_mps);
}

ContactKinematics sphere_sphere_contact(const ContactSphere& sphere1, const ContactSphere& sphere2,
                                        double stiffness_fraction) {
  ContactKinematics k;
  const Eigen::Vector3d delta = sphere2.centre_m - sphere1.centre_m;
  const double distance = delta.norm();
  const double depth = sphere1.radius_m + sphere2.radius_m - distance;
  k.signed_penetration_m = depth;
  if (distance == 0 || !(depth > 0)) return k;
  k.in_contact = true;
  k.penetration_m = depth;
  k.effective_radius_m = effective_radius(sphere1.radius_m, sphere2.radius_m);
  k.normal = delta / distance;
  k.point_m = sphere1.centre_m + (sphere1.radius_m - depth / 2) * k.normal +
              depth * (0.5 - stiffness_fraction) * k.normal;
  set_relative_velocity(
      k,
      station_velocity(sphere1.centre_m, sphere1.velocity_mps, sphere1.angular_velocity_radps, k.point_m),
      station_velocity(sphere2.centre_m, sphere2.velocity_mps, sphere2.angular_velocity_radps, k.point_m));
  return k;
}

ContactKinematics half_space_sphere_contact(const ContactHalfSpace& half_space,
                                            const ContactSphere& sphere,
                                            double stiffness_fraction) {
  ContactKinematics k;
  const Eigen::Vector3d n = half_space.outward_normal.normalized();
  const double depth = sphere.radius_m - (sphere.centre_m - half_space.point_m).dot(n);
  k.signed_penetration_m = depth;
  if (!(depth > 0)) return k;
  k.in_contact = true;
  k.penetration_m = depth;
  k.effective_radius_m = sphere.radius_m;
  k.normal = n;
  k.point_m = sphere.centre_m - (sphere.radius_m - depth / 2) * n + depth * (0.5 - stiffness_fraction) * n;
  set_relative_velocity(
      k,
      station_velocity(half_space.point_m, half_space.velocity_mps, half_space.angular_velocity_radps, k.point_m),
      station_velocity(sphere.centre_m, sphere.velocity_mps, sphere.angular_velocity_radps, k.point_m));
  return k;
}

Eigen::Vector3d hunt_crossley_force_on_surface2(const HuntCrossleyPairParameters& pair,
                                                const ContactKinematics& contact,
                                                double transition_velocity_mps) {
  if (!contact.in_contact) return Eigen::Vector3d::Zero();
  const double f = hunt_crossley_unclamped_normal_force(
      pair, contact.effective_radius_m, contact.penetration_m, contact.penetration_rate_mps);
  if (!(f > 0)) return Eigen::Vector3d::Zero();  // Simbody 3.7: `if (f <= 0) return;`
  Eigen::Vector3d force = f * contact.normal;
  const double slip = contact.slip_velocity_mps.norm();
  if (slip != 0)
    force += hollars_friction_force(pair, slip, f, transition_velocity_mps) / slip *
             contact.slip_velocity_mps;
  return force;
}

}  // namespace ahtsim::laws
