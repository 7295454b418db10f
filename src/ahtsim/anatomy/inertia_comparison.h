#pragma once
// The two mesh inertia methods side by side, to say how much they differ: exact
// volume integrals of the closed surface (mesh_volume_properties.h) and the thesis's
// point-cloud approximation of its vertices (Eqs. 4.1–4.2) given the same mass.
#include <Eigen/Core>

#include "ahtsim/anatomy/mass_properties.h"
#include "ahtsim/anatomy/mesh.h"

namespace ahtsim::anatomy {

struct MethodComparison {
  MassProperties volume;       ///< exact
  MassProperties point_cloud;  ///< thesis Eqs. 4.1–4.2 with the volume's mass
  double density_kg_per_m3 = 0.0;  ///< of the volume result (given, or implied by a given mass)
  double com_distance_m = 0.0;
  Eigen::Vector3d moment_ratio = Eigen::Vector3d::Ones();     ///< point cloud / volume: xx yy zz
  Eigen::Vector3d principal_ratio = Eigen::Vector3d::Ones();  ///< of the ascending principal moments
};

/// Both methods on one mesh; the volume's mass is `mass_kg` when positive, else ρ·V.
MethodComparison compare_inertia_methods(const TriangleMesh& mesh, double density_kg_per_m3,
                                         double mass_kg = 0.0, bool allow_open_mesh = false);

/// The comparison re-expressed in a frame (axes as columns and origin in the mesh's system).
MethodComparison expressed_in_frame(const MethodComparison& c, const Eigen::Matrix3d& axes,
                                    const Eigen::Vector3d& origin_m);

}  // namespace ahtsim::anatomy
