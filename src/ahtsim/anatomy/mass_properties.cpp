#include "ahtsim/anatomy/mass_properties.h"

#include <Eigen/Eigenvalues>

namespace ahtsim::anatomy {

Eigen::Vector3d MassProperties::principal_moments_kgm2() const {
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia_kgm2, Eigen::EigenvaluesOnly)
      .eigenvalues();
}

MassProperties expressed_in_frame(const MassProperties& p, const Eigen::Matrix3d& axes_in_old,
                                  const Eigen::Vector3d& origin_m) {
  MassProperties out = p;
  out.com_m = axes_in_old.transpose() * (p.com_m - origin_m);
  out.inertia_kgm2 = axes_in_old.transpose() * p.inertia_kgm2 * axes_in_old;
  return out;
}

}  // namespace ahtsim::anatomy
