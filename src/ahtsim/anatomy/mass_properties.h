#pragma once
// Mass properties of a rigid part (SPEC §10): mass, centre of mass and the inertia tensor
// about the COM, all in the frame the geometry was given in. The result type of every
// inertia method of the anatomy toolset (point cloud, mesh volume, solid primitives).
#include <string>

#include <Eigen/Core>

namespace ahtsim::anatomy {

struct MassProperties {
  double mass_kg = 0.0;
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();
  /// Inertia tensor about the COM (kg·m²): diagonal = moments, off-diagonal = the tensor's
  /// elements -∫xy dm etc. (the convention of OpenSim and ahtsim model files).
  Eigen::Matrix3d inertia_kgm2 = Eigen::Matrix3d::Zero();
  /// How the numbers were obtained (method and inputs), for the model's source annotations.
  std::string source;

  /// Principal moments (kg·m²), ascending.
  Eigen::Vector3d principal_moments_kgm2() const;
};

/// The same mass properties expressed in another frame F, given F's axes (columns of
/// `axes_in_old`) and origin (`origin_m`) in the old frame: x_F = axes_in_oldᵀ (x_old − origin_m),
/// I_F = axes_in_oldᵀ I_old axes_in_old (inertia stays about the COM).
MassProperties expressed_in_frame(const MassProperties& properties, const Eigen::Matrix3d& axes_in_old,
                                  const Eigen::Vector3d& origin_m);

}  // namespace ahtsim::anatomy
