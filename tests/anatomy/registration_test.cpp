// Rigid registration (anatomy/registration, SPEC §10) against known truths: the shared C3
// mesh and its rigidly moved copy (same vertex order, so Kabsch gives the true placement),
// meshes moved by a chosen transform with noise added, and closed-form Kabsch cases.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "ahtsim/anatomy/mesh_geometry.h"
#include "ahtsim/anatomy/registration.h"
#include "ahtsim/io/mesh_file.h"
#include "io/temp_file.h"

namespace {

using namespace ahtsim::anatomy;
using ahtsim_test::error_of;

const std::string kGeometry = std::string(AHTSIM_SHARED_DATA_DIR) + "/opensim-models/Geometry/";
#define REQUIRE_GEOMETRY()                                                                          \
  if (!std::filesystem::exists(kGeometry)) GTEST_SKIP() << "shared meshes not found at " << kGeometry

double rotation_error_deg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() * 180 / M_PI;
}
// Largest distance between the images of the mesh's vertices under a and b (m).
double vertex_error_m(const TriangleMesh& m, const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return ((a * m.vertices_m) - (b * m.vertices_m)).colwise().norm().maxCoeff();
}

TEST(Registration, IcpOfCerv3OntoCerv3smRecoversTheKabschPlacement) {
  REQUIRE_GEOMETRY();
  const TriangleMesh c3 = ahtsim::io::read_mesh(kGeometry + "cerv3.vtp");
  const TriangleMesh c3sm = ahtsim::io::read_mesh(kGeometry + "cerv3sm.vtp");
  const RegistrationResult truth = register_known_correspondences(c3.vertices_m, c3sm.vertices_m);
  // The files give 6 decimals (m): the copy matches to rounding (≤ 0.5 µm per coordinate),
  // and the placement is a pure translation (data README).
  EXPECT_LT(truth.rms_distance_m, 1e-6);
  EXPECT_LT(rotation_error_deg(truth.transform, Eigen::Isometry3d::Identity()), 1e-3);
  for (auto metric : {IcpMetric::kPointToPoint, IcpMetric::kPointToPlane}) {
    IcpOptions o;
    o.metric = metric;
    const RegistrationResult r = register_icp(c3, c3sm, o);
    EXPECT_TRUE(r.converged) << r.reason;
    EXPECT_LT(vertex_error_m(c3, r.transform, truth.transform), 1e-6);
  }
}

// The mesh moved by a known placement, with Gaussian noise of sd sigma on every coordinate.
TriangleMesh moved_noisy_copy(const TriangleMesh& m, const Eigen::Isometry3d& T, double sigma_m, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma_m);
  TriangleMesh out = transformed(m, T);
  for (Eigen::Index i = 0; i < out.vertices_m.size(); ++i) out.vertices_m(i) += noise(rng);
  return out;
}

struct Case {
  Eigen::Vector3d axis;
  double angle_deg;
  Eigen::Vector3d translation_m;
};

// Truth: fixed = T·(mesh + noise), noise N(0, (0.1 mm)²) per coordinate; ICP from identity.
// Tolerances (the accuracy asked of ICP): rotation within 0.2°, translation within 0.1 mm and no
// vertex placed more than 0.2 mm (2 noise sd) from where the true placement puts it; the
// achieved errors are about 0.01–0.08° and ≤ 0.03 mm (cerv4, 142 vertices) and ≤ 0.007°,
// ≤ 0.01 mm (skull, 3305 vertices).
TEST(Registration, IcpRecoversAKnownPlacementUnderNoise) {
  REQUIRE_GEOMETRY();
  const std::vector<Case> cases = {{{0, 0, 1}, 30, {0.010, 0, 0}},
                                   {{1, 0, 0}, -30, {0, -0.006, 0.008}},
                                   {{1, 2, -1}, 25, {-0.005, 0.005, 0.005}},
                                   {{-2, 1, 3}, 30, {0.004, 0.008, -0.003}}};
  for (const std::string bone : {"cerv4", "skull"}) {
    const TriangleMesh mesh = ahtsim::io::read_mesh(kGeometry + bone + ".vtp");
    for (std::size_t c = 0; c < cases.size(); ++c) {
      const Eigen::Isometry3d truth = Eigen::Translation3d(cases[c].translation_m) *
                                      Eigen::AngleAxisd(cases[c].angle_deg * M_PI / 180, cases[c].axis.normalized());
      const TriangleMesh fixed = moved_noisy_copy(mesh, truth, 1e-4, 11 + c);
      for (auto metric : {IcpMetric::kPointToPoint, IcpMetric::kPointToPlane}) {
        IcpOptions o;
        o.metric = metric;
        const RegistrationResult r = register_icp(mesh, fixed, o);
        SCOPED_TRACE(bone + " case " + std::to_string(c) + " " + r.method);
        EXPECT_TRUE(r.converged) << r.reason;
        EXPECT_LT(rotation_error_deg(r.transform, truth), 0.2);
        EXPECT_LT((r.transform.translation() - truth.translation()).norm(), 1e-4);
        EXPECT_LT(vertex_error_m(mesh, r.transform, truth), 2e-4);
        // The residual is the noise: RMS of nearest-vertex distances ≈ sqrt(3)·0.1 mm.
        EXPECT_NEAR(r.rms_distance_m, std::sqrt(3.0) * 1e-4, 0.3e-4);
      }
    }
  }
}

// From a start 170° away ICP falls into a local minimum (the bone matched turned round):
// it must say so (converged = false) rather than return a wrong placement as a result.
TEST(Registration, IcpReportsFailureFromABadStart) {
  REQUIRE_GEOMETRY();
  for (const std::string bone : {"cerv4", "skull"}) {
    const TriangleMesh mesh = ahtsim::io::read_mesh(kGeometry + bone + ".vtp");
    // Four axes on the small vertebra, two on the skull (whose stalls take longer).
    std::vector<Eigen::Vector3d> axes = {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 1, 1)};
    if (bone == "cerv4") axes.insert(axes.end(), {Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 1)});
    for (const Eigen::Vector3d& axis : axes) {
      const Eigen::Isometry3d truth(Eigen::AngleAxisd(170 * M_PI / 180, axis.normalized()));
      const TriangleMesh fixed = moved_noisy_copy(mesh, truth, 1e-4, 5);
      for (auto metric : {IcpMetric::kPointToPoint, IcpMetric::kPointToPlane}) {
        IcpOptions o;
        o.metric = metric;
        o.max_iterations = 150;
        const RegistrationResult r = register_icp(mesh, fixed, o);
        SCOPED_TRACE(bone + " " + r.method);
        ASSERT_GT(vertex_error_m(mesh, r.transform, truth), 0.01);  // it really failed ...
        EXPECT_FALSE(r.converged);                                   // ... and says so
        EXPECT_GT(r.rms_distance_m, r.acceptable_rms_m);
        EXPECT_FALSE(r.reason.empty());
      }
    }
  }
}

// Trimmed ICP: 5 % of the moving vertices displaced 30 mm (outliers the fixed mesh does not
// have). Keeping all pairs misplaces the skull by up to 0.57 mm; keeping the closest 90 % of
// pairs recovers the noiseless placement exactly; rejecting pairs beyond 5 mm leaves a
// small error (measured 0.019 mm: some displaced vertices land within 5 mm of other parts
// of the skull's surface and stay paired).
TEST(Registration, TrimmingRejectsOutliers) {
  REQUIRE_GEOMETRY();
  const TriangleMesh mesh = ahtsim::io::read_mesh(kGeometry + "skull.vtp");
  const Eigen::Isometry3d truth = Eigen::Translation3d(0.004, -0.003, 0.002) * Eigen::AngleAxisd(0.2, Eigen::Vector3d(1, 1, 0).normalized());
  const TriangleMesh fixed = transformed(mesh, truth);
  TriangleMesh moving = mesh;
  for (Eigen::Index i = 0; i < moving.vertex_count(); i += 20) moving.vertices_m(1, i) += 0.030;
  IcpOptions all, fraction, distance;
  fraction.keep_fraction = 0.9;
  distance.max_pair_distance_m = 0.005;
  EXPECT_GT(vertex_error_m(mesh, register_icp(moving, fixed, all).transform, truth), 3e-4);
  for (const IcpOptions& o : {fraction, distance}) {
    const RegistrationResult r = register_icp(moving, fixed, o);
    EXPECT_TRUE(r.converged) << r.reason;
    EXPECT_LT(vertex_error_m(mesh, r.transform, truth), o.keep_fraction < 1 ? 1e-9 : 5e-5);
    EXPECT_LT(r.pairs_kept, r.pairs_total);
  }
}

TEST(Registration, KabschIsExactForKnownCorrespondencesAndChecksItsInput) {
  const Eigen::Matrix3Xd p = Eigen::Matrix3Xd::Random(3, 50);
  const Eigen::Isometry3d truth = placement_from_translation_euler({0.1, -0.2, 0.3}, {0.5, -1.1, 2.0});
  const RegistrationResult r = register_known_correspondences(p, truth * p);
  EXPECT_LT((r.matrix() - truth.matrix()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((r.xyz_euler_rad() - Eigen::Vector3d(0.5, -1.1, 2.0)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((r.translation_m() - Eigen::Vector3d(0.1, -0.2, 0.3)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(r.rms_distance_m, 1e-12);
  EXPECT_EQ(error_of([&] { register_known_correspondences(p, p.leftCols(10)); }),
            "known-correspondence registration: 50 moving and 10 fixed points (vertex i must match vertex i)");
  Eigen::Matrix3Xd line(3, 4);
  line << 0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3;
  EXPECT_EQ(error_of([&] { register_known_correspondences(line, line); }),
            "known-correspondence registration: the moving points are collinear (rotation undetermined)");
  IcpOptions bad;
  bad.keep_fraction = 0;
  TriangleMesh m;
  m.vertices_m = p;
  EXPECT_EQ(error_of([&] { register_icp(m, m, bad); }), "ICP: keep_fraction 0 must lie in (0, 1]");
  IcpOptions plane;
  plane.metric = IcpMetric::kPointToPlane;
  m.source = "cloud.obj";
  EXPECT_EQ(error_of([&] { register_icp(m, m, plane); }), "ICP point-to-plane: the fixed mesh 'cloud.obj' has no triangles (normals needed)");
}

}  // namespace
