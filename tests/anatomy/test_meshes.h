#pragma once
// Closed, outward-oriented triangle meshes of simple solids for the anatomy tests.
#include <cmath>

#include "ahtsim/anatomy/mesh.h"

namespace ahtsim_test {

/// Box of `sides` centred on the origin, 8 vertices, 12 triangles.
inline ahtsim::anatomy::TriangleMesh box_mesh(const Eigen::Vector3d& sides) {
  ahtsim::anatomy::TriangleMesh m;
  m.vertices_m.resize(3, 8);
  for (int i = 0; i < 8; ++i)
    m.vertices_m.col(i) = 0.5 * Eigen::Vector3d((i & 1) ? sides.x() : -sides.x(),
                                                (i & 2) ? sides.y() : -sides.y(),
                                                (i & 4) ? sides.z() : -sides.z());
  // Faces as quads (a, b, c, d) counter-clockwise seen from outside.
  const int quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  m.triangles.resize(3, 12);
  for (int f = 0; f < 6; ++f) {
    m.triangles.col(2 * f) << quads[f][0], quads[f][1], quads[f][2];
    m.triangles.col(2 * f + 1) << quads[f][0], quads[f][2], quads[f][3];
  }
  m.source = "test box";
  return m;
}

/// Prism over an ellipse inscribed n-gon (semi-axes a along x, b along z), height h along y,
/// centred on the origin: vertex k of each ring at (a cos θ_k, ±h/2, b sin θ_k), θ_k = 2πk/n.
inline ahtsim::anatomy::TriangleMesh elliptic_prism_mesh(double a, double b, double h, int n) {
  ahtsim::anatomy::TriangleMesh m;
  m.vertices_m.resize(3, 2 * n + 2);
  for (int k = 0; k < n; ++k) {
    const double t = 2 * M_PI * k / n;
    m.vertices_m.col(k) << a * std::cos(t), -h / 2, b * std::sin(t);      // bottom ring
    m.vertices_m.col(n + k) << a * std::cos(t), h / 2, b * std::sin(t);   // top ring
  }
  const int cb = 2 * n, ct = 2 * n + 1;
  m.vertices_m.col(cb) << 0, -h / 2, 0;
  m.vertices_m.col(ct) << 0, h / 2, 0;
  m.triangles.resize(3, 4 * n);
  for (int k = 0; k < n; ++k) {
    const int k1 = (k + 1) % n;
    m.triangles.col(4 * k) << k, n + k, n + k1;
    m.triangles.col(4 * k + 1) << k, n + k1, k1;
    m.triangles.col(4 * k + 2) << cb, k, k1;
    m.triangles.col(4 * k + 3) << ct, n + k1, n + k;
  }
  m.source = "test prism";
  return m;
}

/// The mesh moved rigidly: x → R x + p.
inline ahtsim::anatomy::TriangleMesh moved(ahtsim::anatomy::TriangleMesh m,
                                           const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  m.vertices_m = (R * m.vertices_m).colwise() + p;
  return m;
}

}  // namespace ahtsim_test
