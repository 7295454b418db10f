#include "ahtsim/anatomy/point_cloud_inertia.h"

#include <string>

#include "ahtsim/error.h"

namespace ahtsim::anatomy {

UnitMassInertia point_cloud_unit_inertia(const Eigen::Matrix3Xd& points_m,
                                         const Eigen::VectorXd& weights) {
  if (points_m.cols() == 0) throw Error("point cloud inertia: the cloud has no points");
  if (weights.size() != points_m.cols())
    throw Error("point cloud inertia: " + std::to_string(weights.size()) + " weights for " +
                std::to_string(points_m.cols()) + " points");
  if ((weights.array() < 0).any() || !(weights.sum() > 0))
    throw Error("point cloud inertia: weights must be non-negative with a positive sum");
  const Eigen::VectorXd w = weights / weights.sum();
  UnitMassInertia out;
  out.centroid_m = points_m * w;  // Eq. 4.1's centroid
  const Eigen::Matrix3Xd d = points_m.colwise() - out.centroid_m;
  const Eigen::Matrix3d C = d * w.asDiagonal() * d.transpose();  // mass-weighted covariance
  out.inertia_m2 = C.trace() * Eigen::Matrix3d::Identity() - C;   // Eq. 4.2
  return out;
}

UnitMassInertia point_cloud_unit_inertia(const Eigen::Matrix3Xd& points_m) {
  return point_cloud_unit_inertia(points_m, Eigen::VectorXd::Ones(points_m.cols()));
}

MassProperties point_cloud_mass_properties(const Eigen::Matrix3Xd& points_m, double mass_kg,
                                           const std::string& origin) {
  if (!(mass_kg > 0)) throw Error("point cloud inertia of " + origin + ": mass must be positive");
  const UnitMassInertia j = point_cloud_unit_inertia(points_m);
  MassProperties out;
  out.mass_kg = mass_kg;
  out.com_m = j.centroid_m;
  out.inertia_kgm2 = mass_kg * j.inertia_m2;
  out.source = "point-cloud inertia (thesis Eqs. 4.1-4.2, " + std::to_string(points_m.cols()) +
               " vertices, COM at their centroid) of " + origin;
  return out;
}

}  // namespace ahtsim::anatomy
