#pragma once
// Small geometric queries on a TriangleMesh (SPEC §10): vertex normals for point-to-plane
// registration, the topological closedness check, a rigid transform of the vertices.
#include <map>
#include <utility>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ahtsim/anatomy/mesh.h"

namespace ahtsim::anatomy {

/// Unit vertex normals: the area-weighted sum of the normals of the triangles around each
/// vertex (right-hand rule on the stored vertex order). A vertex on no triangle, or whose
/// triangles cancel, gets a zero normal.
Eigen::Matrix3Xd vertex_normals(const TriangleMesh& mesh);

/// How often each directed edge (a → b, in each triangle's stored vertex order) occurs. The one
/// edge count behind both closedness checks: edges_not_shared_by_two_triangles (undirected)
/// and check_closure in mesh_volume_properties (directed, orientation-consistent).
std::map<std::pair<int, int>, int> directed_edge_counts(const TriangleMesh& mesh);

/// Number of undirected edges not shared by exactly two triangles (0 for a closed surface:
/// every edge has one triangle on each side).
Eigen::Index edges_not_shared_by_two_triangles(const TriangleMesh& mesh);

/// The mesh with every vertex mapped by x → T·x (triangles and source unchanged).
TriangleMesh transformed(const TriangleMesh& mesh, const Eigen::Isometry3d& T);

}  // namespace ahtsim::anatomy
