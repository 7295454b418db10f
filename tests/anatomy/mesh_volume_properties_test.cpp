// Volume mass properties of meshed solids against their closed forms (SPEC §10).
#include "ahtsim/anatomy/mesh_volume_properties.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ahtsim/error.h"
#include "ahtsim/numerics/euler_xyz.h"
#include "test_meshes.h"

namespace {

using ahtsim::anatomy::mesh_volume_properties;
using ahtsim::anatomy::VolumeOptions;

double relative_error(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return (a - b).norm() / b.norm();
}

// A box 40 x 20 x 30 mm of acrylic (1180 kg/m³), turned by a general rotation and placed
// 0.5 m from the origin: mass ρabc, COM at the placement, inertia R·diag(m(b²+c²)/12, …)·Rᵀ
// (so the products of inertia are exercised too). The mesh is exact: 1e-9 relative.
TEST(MeshVolumeProperties, RotatedBoxMatchesTheClosedForm) {
  const Eigen::Vector3d sides(0.040, 0.020, 0.030);
  const double rho = 1180.0;
  const Eigen::Matrix3d R = ahtsim::numerics::rotation_from_xyz_body_fixed({0.3, -0.5, 1.2});
  const Eigen::Vector3d p(0.5, -0.2, 0.3);
  const auto props = mesh_volume_properties(ahtsim_test::moved(ahtsim_test::box_mesh(sides), R, p),
                                            VolumeOptions{rho, false});
  const double m = rho * sides.prod();
  const Eigen::Vector3d s2 = sides.cwiseProduct(sides);
  const Eigen::Matrix3d I0 =
      (m / 12 * Eigen::Vector3d(s2.y() + s2.z(), s2.z() + s2.x(), s2.x() + s2.y())).asDiagonal();
  EXPECT_NEAR(props.mass_kg / m, 1.0, 1e-9);
  EXPECT_LT((props.com_m - p).norm() / sides.norm(), 1e-9);
  EXPECT_LT(relative_error(props.inertia_kgm2, R * I0 * R.transpose()), 1e-9);
  EXPECT_LT(relative_error(props.inertia_kgm2, R * I0 * R.transpose()), 1e-6);  // the bar for "the same inertia"
}

// A regular n-gon prism has exact closed forms: area A = (n/2) r² sin(2π/n), polar moment
// J = n r⁴ sin(2π/n)(2 + cos(2π/n))/12 (sum of the n triangles' polar moments), isotropic in
// the plane for n ≥ 3. Against those the method is exact (1e-9). Against the circular
// cylinder (m = ρπr²h, I_yy = mr²/2, I_xx = I_zz = m(3r² + h²)/12) the mesh's own
// discretisation error is the relative area deficit 1 − sin(2π/n)/(2π/n) ≈ (2π/n)²/6, and
// about twice that for the second moments: with n = 8192 segments, 1e-7 and 2e-7, so the
// circular closed form is met within 1e-6 relative as well.
TEST(MeshVolumeProperties, FineCylinderMatchesPolygonAndCircleClosedForms) {
  const double r = 0.0105, h = 0.020, rho = 2700.0;  // a phantom collar (SPEC §11.4)
  const int n = 8192;
  const Eigen::Vector3d p(0.01, 0.104, -0.02);
  const auto props = mesh_volume_properties(
      ahtsim_test::moved(ahtsim_test::elliptic_prism_mesh(r, r, h, n), Eigen::Matrix3d::Identity(), p),
      VolumeOptions{rho, false});
  const double t = 2 * M_PI / n;
  const double area = n / 2.0 * r * r * std::sin(t);
  const double polar = n * std::pow(r, 4) * std::sin(t) * (2 + std::cos(t)) / 12;
  const double m_poly = rho * area * h;
  const Eigen::Matrix3d I_poly =
      Eigen::Vector3d(rho * h * polar / 2 + m_poly * h * h / 12, rho * h * polar,
                      rho * h * polar / 2 + m_poly * h * h / 12).asDiagonal();
  EXPECT_NEAR(props.mass_kg / m_poly, 1.0, 1e-9);
  EXPECT_LT((props.com_m - p).norm(), 1e-12);
  EXPECT_LT(relative_error(props.inertia_kgm2, I_poly), 1e-9);

  const double m = rho * M_PI * r * r * h;
  const Eigen::Matrix3d I =
      Eigen::Vector3d(m * (3 * r * r + h * h) / 12, m * r * r / 2, m * (3 * r * r + h * h) / 12)
          .asDiagonal();
  const double area_deficit = 1 - std::sin(t) / t;
  EXPECT_NEAR(props.mass_kg / m, 1.0, 1.01 * area_deficit);
  EXPECT_LT(std::abs(props.inertia_kgm2(1, 1) / I(1, 1) - 1), 2.1 * area_deficit);
  EXPECT_LT(relative_error(props.inertia_kgm2, I), 1e-6);
}

TEST(MeshVolumeProperties, InwardOrientedMeshIsFlippedAndSaysSo) {
  auto mesh = ahtsim_test::box_mesh({0.01, 0.02, 0.03});
  mesh.triangles.row(1).swap(mesh.triangles.row(2));
  const auto props = mesh_volume_properties(mesh, VolumeOptions{1000.0, false});
  EXPECT_NEAR(props.mass_kg, 1000.0 * 6e-6, 1e-15);
  EXPECT_NE(props.source.find("flipped"), std::string::npos);
}

TEST(MeshVolumeProperties, OpenMeshIsAnErrorNamingTheMeshAndAnEdge) {
  auto mesh = ahtsim_test::box_mesh({0.01, 0.02, 0.03});
  mesh.source = "broken.obj";
  mesh.triangles.conservativeResize(3, 11);  // one triangle missing: a hole
  try {
    mesh_volume_properties(mesh, VolumeOptions{1000.0, false});
    FAIL() << "no error for an open mesh";
  } catch (const ahtsim::Error& e) {
    EXPECT_NE(std::string(e.what()).find("broken.obj"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("3 defective edges"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(mesh_volume_properties(mesh, VolumeOptions{1000.0, true}));
  EXPECT_THROW(mesh_volume_properties(ahtsim_test::box_mesh({1, 1, 1}), VolumeOptions{0.0, false}),
               ahtsim::Error);
}

TEST(MeshVolumeProperties, BadVertexIndexIsAnError) {
  auto mesh = ahtsim_test::box_mesh({0.01, 0.02, 0.03});
  mesh.triangles(2, 5) = 8;
  EXPECT_THROW(mesh_volume_properties(mesh, VolumeOptions{1000.0, false}), ahtsim::Error);
}

}  // namespace
