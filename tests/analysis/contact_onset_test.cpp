// Contact onset angles of the infant model (SPEC §11.1): with every joint rotated by the
// same angle, the head first touches the chest at −6.647° per joint (head −53.18°) and the
// back at +8.804° per joint (head +70.43°).
#include "ahtsim/analysis/contact_onset.h"

#include <cmath>

#include <gtest/gtest.h>

#include "ahtsim/io/model_file.h"

namespace ahtsim::analysis {
namespace {

constexpr double kDeg = 180.0 / M_PI;

TEST(ContactOnset, InfantModelsMatchSpec) {
  for (const char* name : {"infant-4.5mo", "infant-newborn", "infant-12mo"}) {  // same geometry
    const auto onsets = contact_onsets(io::load_model(name));
    ASSERT_EQ(onsets.size(), 2u);
    const ContactOnset& flex = onsets[0].pair == "flexion" ? onsets[0] : onsets[1];
    const ContactOnset& ext = onsets[0].pair == "extension" ? onsets[0] : onsets[1];
    ASSERT_FALSE(flex.touching_at_neutral);
    ASSERT_TRUE(flex.flexion_joint_angle_rad.has_value());
    ASSERT_TRUE(ext.extension_joint_angle_rad.has_value());
    EXPECT_NEAR(*flex.flexion_joint_angle_rad * kDeg, -6.647, 0.0005) << name;
    EXPECT_NEAR(*ext.extension_joint_angle_rad * kDeg, 8.804, 0.0005) << name;
    EXPECT_NEAR(*flex.flexion_joint_angle_rad * kDeg * flex.rotational_joints, -53.18, 0.005);
    EXPECT_NEAR(*ext.extension_joint_angle_rad * kDeg * ext.rotational_joints, 70.43, 0.005);
    // Wrapping all the way round, the head would reach the chest in extension only after
    // the back (and vice versa): each pair is the first hit in its own direction.
    if (flex.extension_joint_angle_rad) EXPECT_GT(*flex.extension_joint_angle_rad, *ext.extension_joint_angle_rad);
    if (ext.flexion_joint_angle_rad) EXPECT_LT(*ext.flexion_joint_angle_rad, *flex.flexion_joint_angle_rad);
  }
}

}  // namespace
}  // namespace ahtsim::analysis
