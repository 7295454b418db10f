// Building model parts from bones (SPEC §10) and the axial scaling fit, on synthetic bones:
// box "vertebrae" with landmarks at known places in known frames.
#include "ahtsim/anatomy/model_builder.h"

#include <gtest/gtest.h>

#include "ahtsim/anatomy/axial_scaling.h"
#include "ahtsim/error.h"
#include "ahtsim/numerics/euler_xyz.h"
#include "test_meshes.h"

namespace {

using namespace ahtsim::anatomy;
using ahtsim::numerics::rotation_from_xyz_body_fixed;

/// A box vertebra 16 × 14 × 20 mm whose ISB frame is X (landmarks on its faces).
BoneSpec box_vertebra(const std::string& name, const RigidTransform& X) {
  BoneSpec b;
  b.name = name;
  b.mesh = ahtsim_test::moved(ahtsim_test::box_mesh({0.016, 0.014, 0.020}), X.linear(), X.translation());
  b.mesh->source = name + " box";
  b.landmarks = {{"superior_endplate", X * Eigen::Vector3d(0, 0.007, 0)},
                 {"inferior_endplate", X * Eigen::Vector3d(0, -0.007, 0)},
                 {"left_superior_articular_process", X * Eigen::Vector3d(-0.008, 0.007, -0.01)},
                 {"right_superior_articular_process", X * Eigen::Vector3d(-0.008, 0.007, 0.01)}};
  b.density_kg_per_m3 = 1400;
  return b;
}

std::vector<RigidTransform> stacked_frames() {
  const RigidTransform ct = rigid_transform(rotation_from_xyz_body_fixed({0.1, 0.3, -0.2}), {0.05, 0.3, -0.1});  // "CT" pose
  std::vector<RigidTransform> X{ct};
  for (int i = 1; i < 4; ++i)
    X.push_back(X.back() * rigid_transform(rotation_from_xyz_body_fixed({0, 0, 0.05 * i}), {0.001 * i, 0.018, 0}));
  return X;
}

TEST(ModelBuilder, FramesMassAndJointsOfStackedBoxes) {
  const auto X = stacked_frames();
  std::vector<BoneSpec> bones;
  for (int i = 0; i < 4; ++i) bones.push_back(box_vertebra("V" + std::to_string(i), X[i]));
  const AnatomyBuild build = build_anatomy(bones, BuildOptions{true});
  ASSERT_EQ(build.joints.size(), 3u);
  for (int i = 0; i < 4; ++i) {
    const BuiltBone& b = build.bones[i];
    EXPECT_LT((b.frame.linear() - X[i].linear()).norm(), 1e-12);
    EXPECT_NEAR(b.mass.mass_kg, 1400 * 0.016 * 0.014 * 0.020, 1e-12);
    EXPECT_LT(b.mass.com_m.norm(), 1e-12);  // box centred on its frame
    // box: I_zz = m(x² + y²)/12 in the bone frame
    EXPECT_NEAR(b.mass.inertia_kgm2(2, 2), b.mass.mass_kg * (0.016 * 0.016 + 0.014 * 0.014) / 12, 1e-15);
    ASSERT_TRUE(b.comparison);
    // 8 corner points: the point cloud puts all mass at the corners, 3× the solid's moments
    EXPECT_NEAR(b.comparison->moment_ratio.z(), 3.0, 1e-9);
  }
  EXPECT_EQ(build.joints[1].name, "V1V2");
  EXPECT_NEAR(build.joints[1].used.euler_xyz_rad.z(), 0.10, 1e-12);
  EXPECT_NEAR(build.joints[1].used.translation_m.x(), 0.002, 1e-12);
  EXPECT_NEAR(build.joints[1].used.translation_m.y(), 0.018, 1e-12);
}

TEST(ModelBuilder, PrimitivesAndBadInputs) {
  auto X = stacked_frames();
  std::vector<BoneSpec> bones{box_vertebra("A", X[0]), box_vertebra("B", X[1])};
  bones[1].inertia = InertiaMethod::kEllipticCylinder;
  bones[1].shape_m = {0.0425, 0.020, 0.030};
  bones[1].density_kg_per_m3 = 1000;
  const AnatomyBuild build = build_anatomy(bones, BuildOptions{});
  EXPECT_NEAR(build.bones[1].mass.mass_kg, 0.0801106, 1e-6);  // the lamb segment, SPEC §11.3
  EXPECT_LT(build.bones[1].mass.com_m.norm(), 1e-12);
  EXPECT_NEAR(build.bones[1].mass.inertia_kgm2(2, 2), 3.88453e-5, 1e-9);
  bones[1].shape_m = {0.0, 0.02, 0.03};
  EXPECT_THROW(build_anatomy(bones, BuildOptions{}), ahtsim::Error);
  bones[1].inertia = InertiaMethod::kMeshVolume;
  bones[1].mesh->triangles.conservativeResize(3, 11);  // open
  try {
    build_anatomy(bones, BuildOptions{});
    FAIL();
  } catch (const ahtsim::Error& e) {
    EXPECT_NE(std::string(e.what()).find("B box"), std::string::npos) << e.what();
  }
}

// The subject is the model with known stretches, measured in a different (scanner) pose:
// the fit recovers them; with one shared amount and only the top bone measured it recovers
// an equal stretch exactly.
TEST(AxialScaling, RecoversKnownStretches) {
  const auto X = stacked_frames();
  std::vector<BoneSpec> bones;
  for (int i = 0; i < 4; ++i) bones.push_back(box_vertebra("V" + std::to_string(i), X[i]));
  const std::vector<double> truth{0.001, 0.003, 0.002};
  const RigidTransform scanner = rigid_transform(rotation_from_xyz_body_fixed({-0.3, 0.2, 0.9}), {0.4, -0.1, 0.2});
  auto subject = [&](const std::vector<double>& s, bool all) {
    ScalingInput in;
    in.equal_stretch = !all;
    RigidTransform pose = scanner;  // subject base placed in the scanner
    for (int i = 0; i < 4; ++i) {
      if (i > 0) {
        RigidTransform step = X[i - 1].inverse() * X[i];
        step.translation() += s[i - 1] * Eigen::Vector3d::UnitY();
        pose = pose * step;
      }
      if (all || i == 0 || i == 3)
        for (const auto& [n, x] : bones[i].landmarks)
          in.measured["V" + std::to_string(i)][n] = pose * (X[i].inverse() * x);
    }
    return in;
  };
  AnatomyBuild per_joint = build_anatomy(bones, BuildOptions{false});
  const ScalingResult r = fit_axial_stretch(per_joint, FrameRule::kVertebra, subject(truth, true));
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(r.stretch_m[j], truth[j], 1e-12);
  EXPECT_LT(r.rms_after_m, 1e-12);
  EXPECT_GT(r.rms_before_m, 1e-3);
  EXPECT_NEAR(per_joint.joints[1].joint.frame_in_parent.position_m[1],
              per_joint.joints[1].used.translation_m.y() / 2, 1e-15);

  AnatomyBuild equal = build_anatomy(bones, BuildOptions{false});
  const ScalingResult e = fit_axial_stretch(equal, FrameRule::kVertebra, subject({0.002, 0.002, 0.002}, false));
  for (double s : e.stretch_m) EXPECT_NEAR(s, 0.002, 1e-12);
  // per-joint stretches from the top bone alone are not determined
  AnatomyBuild again = build_anatomy(bones, BuildOptions{false});
  auto in = subject(truth, false);
  in.equal_stretch = false;
  EXPECT_THROW(fit_axial_stretch(again, FrameRule::kVertebra, in), ahtsim::Error);
}

}  // namespace
