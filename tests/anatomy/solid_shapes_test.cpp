// Solid primitives (SPEC §10, §11.3, §11.4) against published numbers and two independent
// methods: exact volume integrals of a fine prism mesh and Monte Carlo samples (Eqs. 4.1–4.2).
#include "ahtsim/anatomy/solid_shapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ahtsim/anatomy/mesh_volume_properties.h"
#include "ahtsim/anatomy/point_cloud_inertia.h"
#include "ahtsim/error.h"
#include "test_meshes.h"

namespace {

using namespace ahtsim::anatomy;

// The lamb's vertebra segment (thesis §4.2.2, SPEC §10/§11.3): a = 42.5 mm, b = 30 mm,
// h = 20 mm, water density → 0.080 kg (the thesis's "80 g"). Eq. 4.4 evaluated by hand
// (m = 1000·π·0.0425·0.030·0.020 = 0.0801106 kg):
//   I_xx = m(3·0.03² + 0.02²)/12 = 2.06952e-5, I_yy = m(0.0425² + 0.03²)/4 = 5.41998e-5,
//   I_zz = m(3·0.0425² + 0.02²)/12 = 3.88453e-5 kg·m².
TEST(SolidShapes, LambEllipticCylinderVertebra) {
  const auto p = elliptic_cylinder(0.0425, 0.030, 0.020, MassSpec{1000.0, 0.0});
  EXPECT_NEAR(p.mass_kg, 0.080, 0.0005);
  EXPECT_NEAR(p.inertia_kgm2(0, 0), 2.06952e-5, 1e-10);
  EXPECT_NEAR(p.inertia_kgm2(1, 1), 5.41998e-5, 1e-10);
  EXPECT_NEAR(p.inertia_kgm2(2, 2), 3.88453e-5, 1e-10);
  EXPECT_EQ(p.inertia_kgm2(0, 1), 0.0);
  EXPECT_TRUE(p.com_m.isZero());
}

// Eq. 4.4 against the exact volume integrals of an inscribed 8192-gon elliptic prism (its
// discretisation error is ≈ (2π/n)²/6 ≈ 1e-7, see mesh_volume_properties_test) and against
// 200000 uniform samples of the elliptic cylinder (rejection sampling; 5σ with
// σ ≈ 0.9/√N relative per moment, as in point_cloud_inertia_test: 1 %).
TEST(SolidShapes, EllipticCylinderMatchesMeshAndMonteCarlo) {
  const double a = 0.0425, b = 0.030, h = 0.020;
  const auto p = elliptic_cylinder(a, b, h, MassSpec{1000.0, 0.0});
  const auto mesh = mesh_volume_properties(ahtsim_test::elliptic_prism_mesh(a, b, h, 8192),
                                           VolumeOptions{1000.0, false});
  EXPECT_NEAR(mesh.mass_kg / p.mass_kg, 1.0, 1e-6);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(mesh.inertia_kgm2(k, k) / p.inertia_kgm2(k, k), 1, 1e-6);

  std::mt19937_64 rng(44);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int N = 200000;
  Eigen::Matrix3Xd pts(3, N);
  for (int i = 0; i < N;) {
    const double x = u(rng), z = u(rng), y = u(rng);
    if (x * x + z * z <= 1) pts.col(i++) << a * x, h / 2 * y, b * z;
  }
  const auto J = point_cloud_unit_inertia(pts);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(p.mass_kg * J.inertia_m2(k, k) / p.inertia_kgm2(k, k), 1, 5 * 0.9 / std::sqrt(N));
}

// Phantom parts (SPEC §11.4): a steel mass Ø30 × 18 mm of 0.100 kg: I_yy = m r²/2 =
// 1.125e-5, I_xx = m(3r² + h²)/12 = 8.325e-6 kg·m²; the acrylic block 40 × 20 × 40 mm at
// 1180 kg/m³: m = 0.03776 kg, I_xx = m(0.02² + 0.04²)/12 = 6.29333e-6 kg·m².
TEST(SolidShapes, PhantomCylinderAndBox) {
  const auto steel = solid_cylinder(0.015, 0.018, MassSpec{0.0, 0.100});
  EXPECT_NEAR(steel.inertia_kgm2(1, 1), 1.125e-5, 1e-12);
  EXPECT_NEAR(steel.inertia_kgm2(0, 0), 8.325e-6, 1e-12);
  EXPECT_NEAR(steel.inertia_kgm2(2, 2), 8.325e-6, 1e-12);
  const auto block = box({0.040, 0.020, 0.040}, MassSpec{1180.0, 0.0});
  EXPECT_NEAR(block.mass_kg, 0.03776, 1e-12);
  EXPECT_NEAR(block.inertia_kgm2(0, 0), 6.29333e-6, 1e-11);
  EXPECT_NEAR(block.inertia_kgm2(1, 1), 0.03776 * (0.0016 + 0.0016) / 12, 1e-15);
  EXPECT_THROW(box({0.0, 1, 1}, MassSpec{1000.0, 0.0}), ahtsim::Error);
  EXPECT_THROW(box({1, 1, 1}, MassSpec{1000.0, 1.0}), ahtsim::Error);  // both given
  EXPECT_THROW(box({1, 1, 1}, MassSpec{}), ahtsim::Error);             // neither
}

}  // namespace
