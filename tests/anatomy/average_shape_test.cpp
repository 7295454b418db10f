// Average shapes (anatomy/average_shape, SPEC §10). With known correspondences the mean of
// the shared C2–C6 meshes must equal the plain vertex mean of the meshes after each is
// rigidly aligned to the reference by its least-squares rotation and translation — computed
// here independently (Kabsch's SVD formula, not Eigen::umeyama); with nearest-neighbour
// correspondences, rigid copies of one mesh must average back to it.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include <Eigen/Dense>

#include "ahtsim/anatomy/average_shape.h"
#include "ahtsim/anatomy/mesh_geometry.h"
#include "ahtsim/io/mesh_file.h"
#include "io/temp_file.h"

namespace {

using namespace ahtsim::anatomy;

const std::string kGeometry = std::string(AHTSIM_SHARED_DATA_DIR) + "/opensim-models/Geometry/";
#define REQUIRE_GEOMETRY()                                                                          \
  if (!std::filesystem::exists(kGeometry)) GTEST_SKIP() << "shared meshes not found at " << kGeometry

// Kabsch (1976): R = V diag(1, 1, det(V Uᵀ)) Uᵀ from the SVD H = U S Vᵀ of the cross-
// covariance H = Σ (p − p̄)(q − q̄)ᵀ; t = q̄ − R p̄. Returns R·P + t.
Eigen::Matrix3Xd kabsch_aligned(const Eigen::Matrix3Xd& P, const Eigen::Matrix3Xd& Q) {
  const Eigen::Vector3d pm = P.rowwise().mean(), qm = Q.rowwise().mean();
  const Eigen::Matrix3d H = (P.colwise() - pm) * (Q.colwise() - qm).transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() > 0 ? 1 : -1;
  const Eigen::Matrix3d R = svd.matrixV() * D * svd.matrixU().transpose();
  return (R * P).colwise() + (qm - R * pm);
}

std::vector<TriangleMesh> c2_to_c6() {
  std::vector<TriangleMesh> m;
  for (int c = 2; c <= 6; ++c) m.push_back(ahtsim::io::read_mesh(kGeometry + "cerv" + std::to_string(c) + ".vtp"));
  return m;
}

TEST(AverageShape, KnownCorrespondencesGiveTheVertexMeanOfTheAlignedMeshes) {
  REQUIRE_GEOMETRY();
  const auto meshes = c2_to_c6();
  for (std::size_t reference : {0u, 2u}) {
    AverageShapeOptions o;
    o.reference = reference;
    const AverageShape avg = average_shape(meshes, o);
    Eigen::Matrix3Xd sum = Eigen::Matrix3Xd::Zero(3, 142);
    std::vector<Eigen::Matrix3Xd> aligned;
    for (const auto& m : meshes) aligned.push_back(kabsch_aligned(m.vertices_m, meshes[reference].vertices_m));
    for (const auto& a : aligned) sum += a;
    const Eigen::Matrix3Xd mean = sum / 5.0;
    EXPECT_LT((avg.mean.vertices_m - mean).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_TRUE(avg.mean.triangles == meshes[reference].triangles);
    for (Eigen::Index i = 0; i < 142; ++i) {
      double sq = 0;
      for (const auto& a : aligned) sq += (a.col(i) - mean.col(i)).squaredNorm();
      EXPECT_NEAR(avg.spread_m[i], std::sqrt(sq / 5), 1e-12);
    }
    EXPECT_TRUE(avg.all_aligned());
    EXPECT_EQ(avg.alignments.size(), 5u);
    EXPECT_EQ(edges_not_shared_by_two_triangles(avg.mean), 0);
  }
}

TEST(AverageShape, RigidCopiesAverageBackToTheReference) {
  REQUIRE_GEOMETRY();
  const TriangleMesh c4 = ahtsim::io::read_mesh(kGeometry + "cerv4.vtp");
  std::vector<TriangleMesh> copies{c4};
  for (int k = 1; k <= 3; ++k)
    copies.push_back(transformed(c4, Eigen::Translation3d(0.003 * k, -0.002, 0.001) * Eigen::AngleAxisd(0.1 * k, Eigen::Vector3d(1, k, 2).normalized())));
  for (auto c : {Correspondence::kKnown, Correspondence::kNearestNeighbour}) {
    AverageShapeOptions o;
    o.correspondence = c;
    const AverageShape avg = average_shape(copies, o);
    EXPECT_LT((avg.mean.vertices_m - c4.vertices_m).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT(avg.max_spread_m(), 1e-9);
    EXPECT_TRUE(avg.all_aligned());
  }
}

TEST(AverageShape, RejectsMismatchedTopologyForKnownCorrespondences) {
  REQUIRE_GEOMETRY();
  std::vector<TriangleMesh> m{ahtsim::io::read_mesh(kGeometry + "cerv3.vtp"), ahtsim::io::read_mesh(kGeometry + "cerv7.vtp")};
  const std::string e = ahtsim_test::error_of([&] { average_shape(m); });
  EXPECT_NE(e.find("cerv7.vtp' has 212 vertices, reference"), std::string::npos) << e;
  EXPECT_EQ(ahtsim_test::error_of([&] { average_shape({m[0]}); }), "average shape: 1 mesh(es) given, at least 2 needed");
}

}  // namespace
