// Convergence of the reference shakes (SPEC §2: arc and linear peaks change < 1 %
// when the accuracy is tightened tenfold), plus the settled pose of SPEC §11.1.
#include <cmath>

#include <gtest/gtest.h>

#include "ahtsim/tools/simulate_tool.h"

namespace ahtsim::tools {
namespace {

SimulateRun shake(ShakeKind kind, double accuracy) {
  SimulateOptions s;
  s.shake = kind;
  s.solver.accuracy = accuracy;
  s.output_step_s = 0.01;  // peaks are taken at every integrator step, not on the grid
  SimulateRun run = run_simulate(s);
  EXPECT_TRUE(run.result.ok) << run.result.failure;
  return run;
}

void expect_converged(ShakeKind kind) {
  const Peaks a = shake(kind, 1e-6).result.peaks, b = shake(kind, 1e-7).result.peaks;
  EXPECT_NEAR(a[PeakId::kAngularVelocity].value, b[PeakId::kAngularVelocity].value, 0.01 * b[PeakId::kAngularVelocity].value);
  EXPECT_NEAR(a[PeakId::kAngularAcceleration].value, b[PeakId::kAngularAcceleration].value, 0.01 * b[PeakId::kAngularAcceleration].value);
  EXPECT_NEAR(a[PeakId::kContactForce].value, b[PeakId::kContactForce].value, 0.01 * b[PeakId::kContactForce].value);
  // The peaks are real shakes, not a head at rest.
  EXPECT_GT(b[PeakId::kAngularVelocity].value, 10.0);
  EXPECT_GT(b[PeakId::kAngularAcceleration].value, 1000.0);
}

TEST(Convergence, ArcShakePeaksStableUnderTenfoldTighterAccuracy) { expect_converged(ShakeKind::kArc); }
TEST(Convergence, LinearShakePeaksStableUnderTenfoldTighterAccuracy) { expect_converged(ShakeKind::kLinear); }

TEST(Settling, HeadRestsOnTheChestNearMinus54Degrees) {
  SimulateOptions s;
  s.duration_s = 0.01;
  s.output_step_s = 0.01;
  const SimulateRun run = run_simulate(s);
  // SPEC §11.1: settled 2 s with the torso still, the head rests on the chest at about −54°;
  // the flexion onset is −53.18°, so resting slightly beyond it means it leans on the chest.
  EXPECT_NEAR(run.result.settled_head_angle_rad * 180 / M_PI, -54.0, 1.0);
  EXPECT_LT(run.result.settled_head_angle_rad * 180 / M_PI, -53.18);
}

}  // namespace
}  // namespace ahtsim::tools
