#pragma once
// The thesis's inertia method (Lintern 2013 §4.2.1, Eqs. 4.1–4.2, after Balafoutis & Patel
// 1991; SPEC §10): the unit-mass inertia tensor of a point cloud (the vertices of a bone's
// surface mesh) from its mass-weighted covariance about the centroid,
//
//     c = Σ w_i p_i,   C = Σ w_i (p_i − c)(p_i − c)ᵀ  (Σ w_i = 1),   J = tr(C)·𝟙 − C   (m²),
//
// then scaled by a prescribed mass: I = m J about the COM c. For points that sample a solid
// uniformly this estimates the solid's inertia; for the vertices of a surface mesh it is the
// thesis's approximation (the vertices lie on the surface, so it overestimates a solid's
// inertia, and it depends on how evenly the mesh is sampled): mesh_volume_properties() is the
// exact alternative.
#include <Eigen/Core>

#include "ahtsim/anatomy/mass_properties.h"

namespace ahtsim::anatomy {

/// Centroid and unit-mass inertia J (m², about the centroid) of equally weighted points.
struct UnitMassInertia {
  Eigen::Vector3d centroid_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_m2 = Eigen::Matrix3d::Zero();
};

/// Eqs. 4.1–4.2 with equal weights 1/N. Throws ahtsim::Error for an empty cloud.
UnitMassInertia point_cloud_unit_inertia(const Eigen::Matrix3Xd& points_m);

/// Eqs. 4.1–4.2 with weights w_i ≥ 0 (normalised to sum 1; e.g. vertex masses).
UnitMassInertia point_cloud_unit_inertia(const Eigen::Matrix3Xd& points_m,
                                         const Eigen::VectorXd& weights);

/// m·J about the centroid, as MassProperties (source names the method and `origin`).
MassProperties point_cloud_mass_properties(const Eigen::Matrix3Xd& points_m, double mass_kg,
                                           const std::string& origin);

}  // namespace ahtsim::anatomy
