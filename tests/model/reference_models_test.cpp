// The phantom and lamb reference models (SPEC §11.3, §11.4): the phantom heads' mass
// properties as SPEC prints them, and the lamb contact onset angles.
#include <cmath>

#include <gtest/gtest.h>

#include "ahtsim/io/model_file.h"
#include "ahtsim/analysis/contact_onset.h"

namespace ahtsim {
namespace {

constexpr double kDeg = 180.0 / M_PI;

struct HeadMassProperties {
  double mass_kg, com_above_joint5_m, izz_about_com_kgm2;
};

// The model's head body is collar 5 and the head as one rigid body (SPEC §11.4). Removing the
// collar (a solid cylinder Ø 21 mm x 20 mm of 0.013 kg centred on the body origin, 13 mm above
// joint 5) must leave the head SPEC prints.
HeadMassProperties head_without_collar5(const Model& m) {
  const Body& b = m.bodies[m.head_index];
  const double collar_kg = 0.013, r = 0.0105, h = 0.020;
  const double collar_izz = collar_kg * (3 * r * r + h * h) / 12;
  const double mass = b.mass_kg - collar_kg;
  const double com_y = b.com_m[1] * b.mass_kg / mass;  // collar COM at y = 0
  // Izz of the body about the body origin, minus the collar's, then to the head's COM.
  const double izz_origin = b.inertia_kgm2[2] + b.mass_kg * b.com_m[1] * b.com_m[1];
  const double head_izz_origin = izz_origin - collar_izz;
  const double joint5_y = m.joints[m.find_joint("joint5")].frame_in_child.position_m[1];
  return {mass, com_y - joint5_y, head_izz_origin - mass * com_y * com_y};
}

TEST(ReferenceModels, PhantomHeadMassPropertiesMatchSpec) {
  const HeadMassProperties h200 = head_without_collar5(io::load_model("phantom-200g"));
  EXPECT_NEAR(h200.mass_kg, 0.24776, 5e-6);
  EXPECT_NEAR(h200.com_above_joint5_m, 0.05766, 5e-6);
  EXPECT_NEAR(h200.izz_about_com_kgm2, 7.2108e-5, 5e-9);
  const HeadMassProperties h400 = head_without_collar5(io::load_model("phantom-400g"));
  EXPECT_NEAR(h400.mass_kg, 0.44776, 5e-6);
  EXPECT_NEAR(h400.com_above_joint5_m, 0.07604, 5e-6);
  EXPECT_NEAR(h400.izz_about_com_kgm2, 2.9520e-4, 5e-8);
}

TEST(ReferenceModels, PhantomGeometryAndImu) {
  for (const char* name : {"phantom-200g", "phantom-400g"}) {
    const Model m = io::load_model(name);
    ASSERT_EQ(m.joints.size(), 5u) << name;
    // Joint j at the gap centre y = 13 + 26 (j - 1) mm of the base frame (SPEC §11.4).
    double y = 0.0;
    for (size_t j = 0; j < m.joints.size(); ++j) {
      y += m.joints[j].frame_in_parent.position_m[1];
      EXPECT_NEAR(y, 0.013 + 0.026 * j, 1e-12) << name << " joint " << j + 1;
      y -= m.joints[j].frame_in_child.position_m[1];
    }
    // IMU 84 mm (200 g) / 120 mm (400 g) above joint 5.
    const double imu_above_joint5 = m.imus[0].frame.position_m[1] - m.joints[4].frame_in_child.position_m[1];
    EXPECT_NEAR(imu_above_joint5, std::string(name) == "phantom-200g" ? 0.084 : 0.120, 1e-12);
    EXPECT_DOUBLE_EQ(std::get<LinearLaw>(m.laws[0].law).stiffness_Nm_per_rad, 3.81);  // Table 3.3
    EXPECT_DOUBLE_EQ(std::get<LinearLaw>(m.laws[4].law).damping_Nms_per_rad, 0.073);
  }
}

TEST(ReferenceModels, LambVertebraeAreEllipticCylinders) {
  // SPEC §10, Eq. 4.4 with a = 42.5 mm, b = 30 mm, h = 20 mm, m = 0.080 kg.
  const Model m = io::load_model("lamb1");
  const Body& c4 = m.bodies[m.find_body("C4")];
  const double a = 0.0425, b = 0.030, h = 0.020, kg = 0.080;
  EXPECT_DOUBLE_EQ(c4.mass_kg, kg);
  EXPECT_NEAR(c4.inertia_kgm2[0], kg * (3 * b * b + h * h) / 12, 1e-10);
  EXPECT_NEAR(c4.inertia_kgm2[1], kg * (a * a + b * b) / 4, 1e-10);
  EXPECT_NEAR(c4.inertia_kgm2[2], kg * (3 * a * a + h * h) / 12, 1e-10);
  EXPECT_NEAR(kg, 1000 * M_PI * a * b * h, 0.001);  // water density
}

TEST(ReferenceModels, LambContactOnsetAnglesMatchSpec) {
  struct Expected { const char* name; double flexion_head_deg, extension_head_deg; };
  for (const Expected& e : {Expected{"lamb1", -87.10, 90.55}, Expected{"lamb2", -96.10, 93.47},
                            Expected{"lamb5", -84.54, 78.31}, Expected{"lamb6", -68.56, 99.79}}) {
    const auto onsets = analysis::contact_onsets(io::load_model(e.name));
    ASSERT_EQ(onsets.size(), 2u);
    const analysis::ContactOnset& flex = onsets[0].pair == "flexion" ? onsets[0] : onsets[1];
    const analysis::ContactOnset& ext = onsets[0].pair == "extension" ? onsets[0] : onsets[1];
    EXPECT_FALSE(flex.touching_at_neutral) << e.name;
    EXPECT_FALSE(ext.touching_at_neutral) << e.name;
    ASSERT_EQ(flex.rotational_joints, 9);
    ASSERT_TRUE(flex.flexion_joint_angle_rad && ext.extension_joint_angle_rad) << e.name;
    EXPECT_NEAR(*flex.flexion_joint_angle_rad * kDeg * 9, e.flexion_head_deg, 0.005) << e.name;
    EXPECT_NEAR(*ext.extension_joint_angle_rad * kDeg * 9, e.extension_head_deg, 0.005) << e.name;
  }
}

}  // namespace
}  // namespace ahtsim
