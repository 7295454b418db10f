#include "ahtsim/anatomy/mesh_geometry.h"

#include <algorithm>
#include <map>
#include <utility>

namespace ahtsim::anatomy {

Eigen::Matrix3Xd vertex_normals(const TriangleMesh& mesh) {
  Eigen::Matrix3Xd n = Eigen::Matrix3Xd::Zero(3, mesh.vertex_count());
  for (Eigen::Index t = 0; t < mesh.triangle_count(); ++t) {
    const auto& v = mesh.vertices_m;
    const int a = mesh.triangles(0, t), b = mesh.triangles(1, t), c = mesh.triangles(2, t);
    // Cross product = twice the area times the unit normal: area weighting for free.
    const Eigen::Vector3d w = (v.col(b) - v.col(a)).cross(v.col(c) - v.col(a));
    n.col(a) += w;
    n.col(b) += w;
    n.col(c) += w;
  }
  for (Eigen::Index i = 0; i < n.cols(); ++i) {
    const double len = n.col(i).norm();
    if (len > 0) n.col(i) /= len;
  }
  return n;
}

std::map<std::pair<int, int>, int> directed_edge_counts(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> count;
  for (Eigen::Index t = 0; t < mesh.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) ++count[{mesh.triangles(k, t), mesh.triangles((k + 1) % 3, t)}];
  return count;
}

Eigen::Index edges_not_shared_by_two_triangles(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> uses;
  for (const auto& [edge, n] : directed_edge_counts(mesh))
    uses[{std::min(edge.first, edge.second), std::max(edge.first, edge.second)}] += n;
  return std::count_if(uses.begin(), uses.end(), [](const auto& e) { return e.second != 2; });
}

TriangleMesh transformed(const TriangleMesh& mesh, const Eigen::Isometry3d& T) {
  TriangleMesh out = mesh;
  out.vertices_m = (T.linear() * mesh.vertices_m).colwise() + T.translation();
  return out;
}

}  // namespace ahtsim::anatomy
