// ISB frames (SPEC §10) of synthetic bones whose true frame is known: landmarks are placed at
// chosen coordinates in a frame (R, p), and the computed frame must be (R, p) exactly.
#include "ahtsim/anatomy/anatomical_frame.h"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include "ahtsim/error.h"
#include "ahtsim/numerics/euler_xyz.h"

namespace {

using namespace ahtsim::anatomy;

struct Truth {
  Eigen::Matrix3d R = ahtsim::numerics::rotation_from_xyz_body_fixed({0.2, -0.4, 0.7});
  Eigen::Vector3d p{0.01, 0.12, -0.03};
  Eigen::Vector3d at(double x, double y, double z) const { return R * Eigen::Vector3d(x, y, z) + p; }
};

void expect_frame(const RigidTransform& X, const Truth& t) {
  EXPECT_LT((X.linear() - t.R).norm(), 1e-12);
  EXPECT_LT((X.translation() - t.p).norm(), 1e-14);
  EXPECT_NEAR(X.linear().determinant(), 1.0, 1e-12);  // right-handed
  EXPECT_LT((X.linear().transpose() * X.linear() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
}

// A vertebra: endplate centres 7 mm above and below the origin on y, superior articular
// processes 10 mm posterior, 6 mm superior and 12 mm to either side.
TEST(AnatomicalFrame, VertebraFromEndplatesAndArticularProcesses) {
  const Truth t;
  const Landmarks l{{"superior_endplate", t.at(0, 0.007, 0)},
                    {"inferior_endplate", t.at(0, -0.007, 0)},
                    {"left_superior_articular_process", t.at(-0.010, 0.006, -0.012)},
                    {"right_superior_articular_process", t.at(-0.010, 0.006, 0.012)}};
  expect_frame(anatomical_frame(FrameRule::kVertebra, l, "C4"), t);
}

// Real landmarks are not perpendicular: a lateral hint tilted out of the endplate plane still
// gives an orthonormal, right-handed frame whose y axis is exactly the endplate axis.
TEST(AnatomicalFrame, VertebraWithSkewLateralHintKeepsYExact) {
  const Truth t;
  const Landmarks l{{"superior_endplate", t.at(0, 0.007, 0)},
                    {"inferior_endplate", t.at(0, -0.007, 0)},
                    {"left_superior_articular_process", t.at(-0.012, 0.002, -0.012)},
                    {"right_superior_articular_process", t.at(-0.008, 0.009, 0.012)}};
  const RigidTransform X = anatomical_frame(FrameRule::kVertebra, l, "C4");
  EXPECT_LT((X.linear().col(1) - t.R.col(1)).norm(), 1e-12);
  EXPECT_NEAR(X.linear().determinant(), 1.0, 1e-12);
  EXPECT_GT(X.linear().col(2).dot(t.R.col(2)), 0.9);  // still to the right
}

TEST(AnatomicalFrame, AtlasRulesUseTheMeshCentroid) {
  const Truth t;
  const Landmarks lamb{{"superior", t.at(0.003, 0.008, 0)},
                       {"inferior", t.at(0.003, -0.004, 0)},
                       {"left_superior_articular_process", t.at(0.005, 0.006, -0.02)},
                       {"right_superior_articular_process", t.at(0.005, 0.006, 0.02)}};
  expect_frame(anatomical_frame(FrameRule::kAtlas, lamb, "C1", t.p), t);
  const Landmarks infant{{"left_superior_articular_process", t.at(0.005, 0.006, -0.02)},
                         {"right_superior_articular_process", t.at(0.005, 0.006, 0.02)},
                         {"left_posterior_arch_tip", t.at(-0.018, 0.0, -0.004)},
                         {"right_posterior_arch_tip", t.at(-0.018, 0.0, 0.004)}};
  expect_frame(anatomical_frame(FrameRule::kAtlasInfant, infant, "C1", t.p), t);
  EXPECT_THROW(anatomical_frame(FrameRule::kAtlas, lamb, "C1"), ahtsim::Error);  // no mesh
}

TEST(AnatomicalFrame, SkullFromCondylesAndNoseOrFrankfortPlane) {
  const Truth t;
  const Landmarks lamb{{"left_occipital_condyle", t.at(0, 0, -0.015)},
                       {"right_occipital_condyle", t.at(0, 0, 0.015)},
                       {"nose_tip", t.at(0.15, 0, 0)}};
  expect_frame(anatomical_frame(FrameRule::kSkull, lamb, "skull"), t);
  const Landmarks infant{{"left_occipital_condyle", t.at(0, 0, -0.015)},
                         {"right_occipital_condyle", t.at(0, 0, 0.015)},
                         {"left_porion", t.at(-0.01, 0.03, -0.05)},
                         {"right_porion", t.at(-0.01, 0.03, 0.05)},
                         {"left_orbitale", t.at(0.07, 0.03, -0.03)},
                         {"right_orbitale", t.at(0.07, 0.03, 0.03)}};
  expect_frame(anatomical_frame(FrameRule::kSkullInfant, infant, "skull"), t);
}

TEST(AnatomicalFrame, MissingOrDegenerateLandmarksAreErrorsNamingBoneAndLandmark) {
  const Truth t;
  Landmarks l{{"superior_endplate", t.at(0, 0.007, 0)},
              {"inferior_endplate", t.at(0, -0.007, 0)},
              {"left_superior_articular_process", t.at(-0.010, 0.006, -0.012)}};
  try {
    anatomical_frame(FrameRule::kVertebra, l, "C5");
    FAIL();
  } catch (const ahtsim::Error& e) {
    EXPECT_NE(std::string(e.what()).find("'C5'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("right_superior_articular_process"), std::string::npos);
  }
  l["right_superior_articular_process"] = t.at(-0.010, 0.020, -0.012);  // parallel to y
  EXPECT_THROW(anatomical_frame(FrameRule::kVertebra, l, "C5"), ahtsim::Error);
  EXPECT_EQ(frame_rule_from_string("skull_infant"), FrameRule::kSkullInfant);
  EXPECT_FALSE(frame_rule_from_string("pelvis"));
}

}  // namespace
