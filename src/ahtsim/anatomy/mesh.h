#pragma once
// A triangle surface mesh of a bone (or any rigid part), the common currency of the
// anatomy toolset (SPEC §10): readers (.obj, .vtp) produce it, registration, averaging,
// landmarks and inertia consume it. Plain data, SI units (metres) after reading.
#include <string>

#include <Eigen/Core>

namespace ahtsim::anatomy {

struct TriangleMesh {
  /// Vertex positions, one column per vertex (m).
  Eigen::Matrix3Xd vertices_m;
  /// Vertex indices of each triangle, one column per triangle, counter-clockwise seen from
  /// outside for a closed surface (outward normals by the right-hand rule).
  Eigen::Matrix3Xi triangles;
  /// Where the mesh came from (file path and any unit scaling applied), for provenance.
  std::string source;

  Eigen::Index vertex_count() const { return vertices_m.cols(); }
  Eigen::Index triangle_count() const { return triangles.cols(); }
};

}  // namespace ahtsim::anatomy
