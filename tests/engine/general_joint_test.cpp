// A general joint (translations, then X-Y-Z body-fixed rotations, SPEC §1 / OpenSim
// CustomJoint) is placed by the Simbody engine exactly as the closed-form transform says,
// and CPodes and Runge–Kutta–Merson agree on a reference shake.
#include <cmath>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "ahtsim/engine/simbody/simbody_system.h"
#include "ahtsim/tools/simulate_tool.h"
#include "engine/test_models.h"

namespace ahtsim {
namespace {

TEST(GeneralJoint, SixCoordinatesPlaceTheChildAsTranslationThenXyzRotation) {
  Model m = testing::hanging_chain(1, 0.5, 0.2, 0.003);
  Joint& j = m.joints[0];
  j.frame_in_parent = {{0.01, 0.02, 0.03}, {0.1, -0.2, 0.3}};
  j.frame_in_child = {{0.0, 0.05, 0.0}, {0.0, 0.0, 0.2}};
  j.coordinates.clear();
  const double q[6] = {0.3, -0.5, 0.7, 0.04, -0.02, 0.06};  // rx, ry, rz, tx, ty, tz
  const Axis axes[6] = {Axis::kTranslationY, Axis::kRotationZ, Axis::kRotationX,
                        Axis::kTranslationX, Axis::kRotationY, Axis::kTranslationZ};
  const int which[6] = {4, 2, 0, 3, 1, 5};  // value of each coordinate (deliberately unordered)
  for (int i = 0; i < 6; ++i) j.coordinates.push_back({"c" + std::to_string(i), axes[i], q[which[i]], 0, -1e30, 1e30});
  validate(m, "test");
  FixedBaseMotion still;
  SimbodySystem sys(m, still);
  SimTK::State s = sys.make_state(m, 0.0);
  sys.system.realize(s, SimTK::Stage::Position);
  const SimTK::Transform X_GB = sys.mobods[1].getBodyTransform(s);

  // Closed form: X_GB = X_PF · X_FM(q) · X_BM⁻¹ with X_FM = (R_x(rx) R_y(ry) R_z(rz), (tx, ty, tz)).
  auto rot = [](const Vec3& a) {
    return Eigen::Matrix3d((Eigen::AngleAxisd(a[0], Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(a[1], Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(a[2], Eigen::Vector3d::UnitZ())).toRotationMatrix());
  };
  Eigen::Isometry3d X_PF = Eigen::Isometry3d::Identity(), X_FM = X_PF, X_BM = X_PF;
  X_PF.linear() = rot(j.frame_in_parent.orientation_rad);
  X_PF.translation() = Eigen::Vector3d(0.01, 0.02, 0.03);
  X_FM.linear() = rot({q[0], q[1], q[2]});
  X_FM.translation() = Eigen::Vector3d(q[3], q[4], q[5]);
  X_BM.linear() = rot(j.frame_in_child.orientation_rad);
  X_BM.translation() = Eigen::Vector3d(0.0, 0.05, 0.0);
  const Eigen::Isometry3d expected = X_PF * X_FM * X_BM.inverse();
  for (int r = 0; r < 3; ++r) {
    EXPECT_NEAR(X_GB.p()[r], expected.translation()[r], 1e-12);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(X_GB.R()[r][c], expected.linear()(r, c), 1e-12);
  }
}

TEST(Integrators, CpodesAndRungeKuttaMersonAgreeOnTheArcShake) {
  tools::SimulateOptions s;
  s.duration_s = 1.0;  // contains the first chest impact and extension swing (peaks at 0.69 s, 0.81 s)
  s.output_step_s = 0.01;
  s.solver.accuracy = 1e-6;
  const Peaks a = tools::run_simulate(s).result.peaks;
  s.solver.integrator = IntegratorKind::kRungeKuttaMerson;
  const Peaks b = tools::run_simulate(s).result.peaks;
  EXPECT_NEAR(a[PeakId::kAngularVelocity].value, b[PeakId::kAngularVelocity].value, 0.005 * b[PeakId::kAngularVelocity].value);
  EXPECT_NEAR(a[PeakId::kAngularAcceleration].value, b[PeakId::kAngularAcceleration].value, 0.005 * b[PeakId::kAngularAcceleration].value);
  EXPECT_NEAR(a[PeakId::kContactForce].value, b[PeakId::kContactForce].value, 0.005 * b[PeakId::kContactForce].value);
}

}  // namespace
}  // namespace ahtsim
