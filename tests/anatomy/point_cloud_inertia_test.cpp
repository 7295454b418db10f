// The thesis's point-cloud inertia (Eqs. 4.1–4.2, SPEC §10) on uniform samples of solids.
#include "ahtsim/anatomy/point_cloud_inertia.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ahtsim/error.h"

namespace {

using ahtsim::anatomy::point_cloud_unit_inertia;

// N points uniform in a box of sides (Lx, Ly, Lz): the solid's unit-mass inertia is
// J_xx = (Ly² + Lz²)/12 etc. Sampling error of C_yy = mean(y²) (y uniform on ±L/2):
// Var(y²) = L⁴/80 − L⁴/144 = L⁴/180, so σ(C_yy) = L²/√(180 N) and σ(J_xx) = √(Ly⁴ + Lz⁴)/√(180 N);
// off-diagonal C_xy = mean(xy) has σ = Lx Ly/(12 √N). Bound: 5σ (the centroid's own error
// adds O(1/N), negligible). Fixed seed, so the test is deterministic.
TEST(PointCloudInertia, UniformBoxSamplesMatchTheSolidWithinSamplingError) {
  const Eigen::Vector3d L(0.04, 0.02, 0.03), centre(0.1, -0.2, 0.05);
  const int N = 200000;
  std::mt19937_64 rng(20131);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  Eigen::Matrix3Xd points(3, N);
  for (int i = 0; i < N; ++i)
    points.col(i) = centre + Eigen::Vector3d(u(rng) * L.x(), u(rng) * L.y(), u(rng) * L.z());
  const auto J = point_cloud_unit_inertia(points);
  const Eigen::Vector3d L2 = L.cwiseProduct(L), L4 = L2.cwiseProduct(L2);
  const Eigen::Vector3d expected((L2.y() + L2.z()) / 12, (L2.z() + L2.x()) / 12,
                                 (L2.x() + L2.y()) / 12);
  const Eigen::Vector3d sigma(std::sqrt((L4.y() + L4.z()) / (180.0 * N)),
                              std::sqrt((L4.z() + L4.x()) / (180.0 * N)),
                              std::sqrt((L4.x() + L4.y()) / (180.0 * N)));
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(J.inertia_m2(k, k), expected[k], 5 * sigma[k]) << "axis " << k;
    EXPECT_NEAR(J.centroid_m[k], centre[k], 5 * L[k] / std::sqrt(12.0 * N));
  }
  EXPECT_NEAR(J.inertia_m2(0, 1), 0.0, 5 * L.x() * L.y() / (12 * std::sqrt(N)));
  EXPECT_NEAR(J.inertia_m2(1, 2), 0.0, 5 * L.y() * L.z() / (12 * std::sqrt(N)));
  EXPECT_NEAR(J.inertia_m2(0, 2), 0.0, 5 * L.x() * L.z() / (12 * std::sqrt(N)));
}

// Points exactly at ±d on one axis: C = diag(d², 0, 0), so J = diag(0, d², d²) — the
// definition of Eq. 4.2 checked by hand; weights shift the centroid and the covariance.
TEST(PointCloudInertia, TwoPointsByHandAndWeights) {
  Eigen::Matrix3Xd p(3, 2);
  p << -0.1, 0.1, 0, 0, 0, 0;
  const auto J = point_cloud_unit_inertia(p);
  EXPECT_NEAR(J.inertia_m2(0, 0), 0.0, 1e-18);
  EXPECT_NEAR(J.inertia_m2(1, 1), 0.01, 1e-15);
  EXPECT_NEAR(J.inertia_m2(2, 2), 0.01, 1e-15);
  // Weights 3:1 → centroid at -0.05, C_xx = 0.75·0.05² + 0.25·0.15² = 0.0075.
  const auto W = point_cloud_unit_inertia(p, Eigen::Vector2d(3, 1));
  EXPECT_NEAR(W.centroid_m.x(), -0.05, 1e-15);
  EXPECT_NEAR(W.inertia_m2(1, 1), 0.0075, 1e-15);
  EXPECT_THROW(point_cloud_unit_inertia(Eigen::Matrix3Xd(3, 0)), ahtsim::Error);
  EXPECT_THROW(point_cloud_unit_inertia(p, Eigen::Vector2d(1, -1)), ahtsim::Error);
}

}  // namespace
