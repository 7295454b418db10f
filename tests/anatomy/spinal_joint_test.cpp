// The FSU transform (SPEC §1, §10) round-trips through the body-fixed 1-2-3 Euler convention,
// and the model joint built from it puts the child where the two frames say.
#include "ahtsim/anatomy/spinal_joint.h"

#include <gtest/gtest.h>

#include "ahtsim/numerics/euler_xyz.h"

namespace {

using namespace ahtsim::anatomy;
using ahtsim::numerics::rotation_from_xyz_body_fixed;

Eigen::Vector3d v(const ahtsim::Vec3& a) { return {a[0], a[1], a[2]}; }

/// Child pose in the parent at joint angle θ: X_PF · Rz(θ) · X_BM⁻¹ (Simbody's Pin, SPEC §1).
RigidTransform child_pose(const ahtsim::Joint& j, double theta) {
  const RigidTransform F = rigid_transform(rotation_from_xyz_body_fixed(v(j.frame_in_parent.orientation_rad)),
                                            v(j.frame_in_parent.position_m));
  const RigidTransform M = rigid_transform(rotation_from_xyz_body_fixed(v(j.frame_in_child.orientation_rad)),
                                            v(j.frame_in_child.position_m));
  const RigidTransform Rz = rigid_transform(rotation_from_xyz_body_fixed({0, 0, theta}), Eigen::Vector3d::Zero());
  return F * Rz * M.inverse();
}

const RigidTransform kParent = rigid_transform(rotation_from_xyz_body_fixed({0.1, 0.5, -0.3}), {0.2, 0.4, -0.1});

TEST(SpinalJoint, FsuTransformRoundTripsThroughEulerXyz) {
  for (const Eigen::Vector3d q : {Eigen::Vector3d(0.05, -0.1, 0.2), Eigen::Vector3d(-0.4, 1.2, 2.5),
                                  Eigen::Vector3d(0, 0, -0.3)}) {
    const Eigen::Vector3d t(0.002, 0.018, -0.001);
    const RigidTransform child = kParent * rigid_transform(rotation_from_xyz_body_fixed(q), t);
    const FsuTransform f = functional_spinal_unit(kParent, child);
    EXPECT_LT((f.euler_xyz_rad - q).norm(), 1e-12);
    EXPECT_LT((f.translation_m - t).norm(), 1e-14);
    EXPECT_LT((f.joint_centre_in_parent_m - t / 2).norm(), 1e-14);
    // and back: the angles and translations rebuild the child frame
    const RigidTransform rebuilt = kParent * rigid_transform(rotation_from_xyz_body_fixed(f.euler_xyz_rad), f.translation_m);
    EXPECT_LT((rebuilt.matrix() - child.matrix()).norm(), 1e-12);
  }
}

TEST(SpinalJoint, SagittalJointReproducesTheFsuAtZeroAndPivotsAboutItsCentre) {
  const RigidTransform X = rigid_transform(rotation_from_xyz_body_fixed({0.03, -0.02, 0.15}), {0.003, 0.017, 0.0005});
  const FsuTransform f = functional_spinal_unit(kParent, kParent * X);
  const ahtsim::Joint j = sagittal_joint("C4C3", "C4", "C3", f);
  EXPECT_LT((child_pose(j, 0.0).matrix() - X.matrix()).norm(), 1e-12);
  EXPECT_EQ(j.coordinates.at(0).name, "C4C3_angle");
  // The joint centre (t/2 in the parent) stays put as the joint turns, and the child turns
  // about the parent's z (extension positive).
  const Eigen::Vector3d centre_in_child = X.inverse() * (X.translation() / 2);
  const RigidTransform turned = child_pose(j, 0.3);
  EXPECT_LT((turned * centre_in_child - X.translation() / 2).norm(), 1e-14);
  EXPECT_LT((turned.linear() - rotation_from_xyz_body_fixed({0, 0, 0.3}) * X.linear()).norm(), 1e-12);
}

TEST(SpinalJoint, SagittalProjectionAndAxialStretch) {
  const RigidTransform X = rigid_transform(rotation_from_xyz_body_fixed({0.0, 0.0, 0.15}), {0.003, 0.017, 0.002});
  const FsuTransform p = sagittal_projection(functional_spinal_unit(RigidTransform::Identity(), X));
  EXPECT_NEAR(p.euler_xyz_rad.z(), 0.15, 1e-14);
  EXPECT_EQ(p.translation_m.z(), 0.0);
  ahtsim::Joint j = sagittal_joint("a", "p", "c", p);
  const Eigen::Vector3d before = child_pose(j, 0.0).translation();
  stretch_axially(j, 0.002);
  const RigidTransform after = child_pose(j, 0.0);
  EXPECT_LT((after.translation() - before - Eigen::Vector3d(0, 0.002, 0)).norm(), 1e-15);
  EXPECT_LT((after.linear() - X.linear()).norm(), 1e-12);
  // the centre is still halfway between the origins
  EXPECT_NEAR(v(j.frame_in_parent.position_m).y(), after.translation().y() / 2, 1e-15);
}

}  // namespace
