#include "ahtsim/anatomy/mesh_volume_properties.h"

#include <array>
#include <cmath>
#include <map>
#include <sstream>
#include <utility>

#include <Eigen/Geometry>

#include "ahtsim/anatomy/mesh_geometry.h"
#include "ahtsim/error.h"

namespace ahtsim::anatomy {
namespace {

/// Eberly's subexpressions for one coordinate w of the triangle's three vertices.
struct Sub {
  double f1, f2, f3, g0, g1, g2;
};
Sub subexpressions(double w0, double w1, double w2) {
  const double t0 = w0 + w1;
  const double t1 = w0 * w0;
  const double t2 = t1 + w1 * t0;
  Sub s;
  s.f1 = t0 + w2;
  s.f2 = t2 + w2 * s.f1;
  s.f3 = w0 * t1 + w1 * t2 + w2 * s.f2;
  s.g0 = s.f2 + w0 * (s.f1 + w0);
  s.g1 = s.f2 + w1 * (s.f1 + w1);
  s.g2 = s.f2 + w2 * (s.f1 + w2);
  return s;
}

/// The ten integrals (1, x, y, z, x², y², z², xy, yz, zx) over the solid, unit density.
std::array<double, 10> volume_integrals(const Eigen::Matrix3Xd& v, const Eigen::Matrix3Xi& tri) {
  std::array<double, 10> in{};
  for (Eigen::Index t = 0; t < tri.cols(); ++t) {
    const Eigen::Vector3d p0 = v.col(tri(0, t)), p1 = v.col(tri(1, t)), p2 = v.col(tri(2, t));
    const Eigen::Vector3d d = (p1 - p0).cross(p2 - p0);  // twice the area times the normal
    const Sub x = subexpressions(p0.x(), p1.x(), p2.x());
    const Sub y = subexpressions(p0.y(), p1.y(), p2.y());
    const Sub z = subexpressions(p0.z(), p1.z(), p2.z());
    in[0] += d.x() * x.f1;
    in[1] += d.x() * x.f2;
    in[2] += d.y() * y.f2;
    in[3] += d.z() * z.f2;
    in[4] += d.x() * x.f3;
    in[5] += d.y() * y.f3;
    in[6] += d.z() * z.f3;
    in[7] += d.x() * (p0.y() * x.g0 + p1.y() * x.g1 + p2.y() * x.g2);
    in[8] += d.y() * (p0.z() * y.g0 + p1.z() * y.g1 + p2.z() * y.g2);
    in[9] += d.z() * (p0.x() * z.g0 + p1.x() * z.g1 + p2.x() * z.g2);
  }
  constexpr std::array<double, 10> mult{1.0 / 6,   1.0 / 24,  1.0 / 24,  1.0 / 24,  1.0 / 60,
                                        1.0 / 60,  1.0 / 60,  1.0 / 120, 1.0 / 120, 1.0 / 120};
  for (int i = 0; i < 10; ++i) in[i] *= mult[i];
  return in;
}

void check_indices(const TriangleMesh& mesh) {
  for (Eigen::Index t = 0; t < mesh.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k)
      if (mesh.triangles(k, t) < 0 || mesh.triangles(k, t) >= mesh.vertex_count())
        throw Error(mesh.source + ": triangle " + std::to_string(t) + " refers to vertex " +
                    std::to_string(mesh.triangles(k, t)) + " of " +
                    std::to_string(mesh.vertex_count()));
}

}  // namespace

MeshClosure check_closure(const TriangleMesh& mesh) {
  const std::map<std::pair<int, int>, int> count = directed_edge_counts(mesh);
  MeshClosure out;
  for (const auto& [edge, n] : count) {
    const auto reverse = count.find({edge.second, edge.first});
    if (n != 1 || reverse == count.end() || reverse->second != 1) {
      if (out.defective_edges++ == 0) {
        out.first_vertex = edge.first;
        out.second_vertex = edge.second;
      }
    }
  }
  return out;
}

double mesh_signed_volume(const TriangleMesh& mesh) {
  check_indices(mesh);
  return volume_integrals(mesh.vertices_m, mesh.triangles)[0];
}

MassProperties mesh_volume_properties(const TriangleMesh& mesh, const VolumeOptions& options) {
  const std::string name = mesh.source.empty() ? std::string("mesh") : mesh.source;
  if (!(options.density_kg_per_m3 > 0) || !std::isfinite(options.density_kg_per_m3))
    throw Error(name + ": density must be positive, got " +
                std::to_string(options.density_kg_per_m3) + " kg/m³");
  if (mesh.triangle_count() == 0) throw Error(name + ": the mesh has no triangles");
  check_indices(mesh);
  const MeshClosure closure = check_closure(mesh);
  if (closure.defective_edges > 0 && !options.allow_defects)
    throw Error(name + ": not a closed, consistently oriented surface (" +
                std::to_string(closure.defective_edges) + " defective edges, e.g. vertex " +
                std::to_string(closure.first_vertex) + " -> " +
                std::to_string(closure.second_vertex) +
                "); its volume is undefined (use the point-cloud method, or allow defects)");
  const Eigen::Vector3d shift = mesh.vertices_m.rowwise().mean();
  const Eigen::Matrix3Xd v = mesh.vertices_m.colwise() - shift;
  std::array<double, 10> in = volume_integrals(v, mesh.triangles);
  const bool flipped = in[0] < 0;
  if (flipped)
    for (double& x : in) x = -x;
  if (!(in[0] > 0)) throw Error(name + ": the mesh encloses zero volume");
  const double rho = options.density_kg_per_m3;
  const double m = rho * in[0];
  const Eigen::Vector3d c(in[1] / in[0], in[2] / in[0], in[3] / in[0]);
  Eigen::Matrix3d I;
  I(0, 0) = rho * (in[5] + in[6]) - m * (c.y() * c.y() + c.z() * c.z());
  I(1, 1) = rho * (in[4] + in[6]) - m * (c.z() * c.z() + c.x() * c.x());
  I(2, 2) = rho * (in[4] + in[5]) - m * (c.x() * c.x() + c.y() * c.y());
  I(0, 1) = I(1, 0) = -(rho * in[7] - m * c.x() * c.y());
  I(1, 2) = I(2, 1) = -(rho * in[8] - m * c.y() * c.z());
  I(0, 2) = I(2, 0) = -(rho * in[9] - m * c.z() * c.x());
  MassProperties out;
  out.mass_kg = m;
  out.com_m = c + shift;
  out.inertia_kgm2 = I;
  std::ostringstream src;
  src << "mesh volume integrals (divergence theorem, Eberly 2002) of " << name << " at "
      << rho << " kg/m³ (volume " << in[0] << " m³";
  if (flipped) src << "; inward-oriented, flipped";
  if (closure.defective_edges > 0) src << "; " << closure.defective_edges << " defective edges";
  src << ")";
  out.source = src.str();
  return out;
}

}  // namespace ahtsim::anatomy
