#include "ahtsim/anatomy/inertia_comparison.h"

#include "ahtsim/anatomy/mesh_volume_properties.h"
#include "ahtsim/anatomy/point_cloud_inertia.h"

namespace ahtsim::anatomy {
namespace {

void fill_ratios(MethodComparison& c) {
  c.com_distance_m = (c.point_cloud.com_m - c.volume.com_m).norm();
  c.moment_ratio = c.point_cloud.inertia_kgm2.diagonal().cwiseQuotient(c.volume.inertia_kgm2.diagonal());
  c.principal_ratio = c.point_cloud.principal_moments_kgm2().cwiseQuotient(c.volume.principal_moments_kgm2());
}

}  // namespace

MethodComparison compare_inertia_methods(const TriangleMesh& mesh, double density_kg_per_m3,
                                         double mass_kg, bool allow_open_mesh) {
  MethodComparison c;
  const double density = density_kg_per_m3 > 0 ? density_kg_per_m3 : 1.0;
  c.volume = mesh_volume_properties(mesh, VolumeOptions{density, allow_open_mesh});
  c.density_kg_per_m3 = density;
  if (mass_kg > 0) {
    const double f = mass_kg / c.volume.mass_kg;
    c.volume.mass_kg = mass_kg;
    c.density_kg_per_m3 = density * f;
    c.volume.inertia_kgm2 *= f;
    c.volume.source += "; rescaled to the given mass (uniform density " + std::to_string(density * f) + " kg/m³)";
  }
  c.point_cloud = point_cloud_mass_properties(mesh.vertices_m, c.volume.mass_kg, mesh.source);
  fill_ratios(c);
  return c;
}

MethodComparison expressed_in_frame(const MethodComparison& c, const Eigen::Matrix3d& axes,
                                    const Eigen::Vector3d& origin_m) {
  MethodComparison out = c;
  out.volume = expressed_in_frame(c.volume, axes, origin_m);
  out.point_cloud = expressed_in_frame(c.point_cloud, axes, origin_m);
  fill_ratios(out);
  return out;
}

}  // namespace ahtsim::anatomy
