// The applied head load (motion/head_load.h), checked against closed forms on a one-joint,
// phantom-like model: an upright head on a pin with a linear spring (SPEC §3.1), COM a
// distance L above the joint. At rest under a constant load the joint angle θ* satisfies
//     −k θ* + m g L sin θ* + τ_load(θ*) = 0
// (gravity's moment about the pin is m g L sin θ: the COM at L(−sin θ, cos θ)). The load is
// chosen from θ* in closed form and the run must settle there, on both engines:
//   torque τ about z:                       τ_load = τ
//   force F x̂_head at (0, d) in the head:   τ_load = −d F (the lever stays perpendicular)
//   force F x̂_ground at (0, d) in the head: τ_load = −d F cos θ
// and the base then carries the load too: load_on_base = (F_x, F_y − m g) in ground.
#include <cmath>

#include <gtest/gtest.h>

#include "ahtsim/engine/engine.h"
#include "ahtsim/engine/recorder.h"
#include "ahtsim/error.h"
#include "ahtsim/model/validate.h"

namespace ahtsim {
namespace {

constexpr double kG = 9.80665;
constexpr double kMass = 0.26, kL = 0.05, kIzz = 7e-5, kK = 3.81, kC = 0.2;

Model upright_head() {
  Model m;
  m.name = "one-joint head";
  m.base_body = "base";
  m.head_body = "head";
  m.bodies.push_back({"base", 1.0, {0, 0, 0}, {1, 1, 1, 0, 0, 0}});
  m.bodies.push_back({"head", kMass, {0, kL, 0}, {kIzz, kIzz, kIzz, 0, 0, 0}});
  Joint j;
  j.name = "neck";
  j.parent = "base";
  j.child = "head";
  Coordinate q;
  q.name = "theta";
  q.axis = Axis::kRotationZ;
  j.coordinates.push_back(q);
  m.joints.push_back(j);
  JointLaw law;
  law.name = "spring";
  law.coordinate = "theta";
  law.law = LinearLaw{kK, 0.0, kC};
  m.laws.push_back(law);
  validate(m, "test model");
  return m;
}

std::shared_ptr<HeadLoad> constant_load(LoadFrame frame, Vec3 point, double fx, double fy, double tz) {
  auto l = std::make_shared<HeadLoad>();
  l->frame = frame;
  l->point_m = point;
  l->time_s = {0.0};
  l->force_x_N = {fx}, l->force_y_N = {fy}, l->torque_z_Nm = {tz};
  l->source = "test load";
  return l;
}

struct Settled {
  double theta, base_fx, base_fy;
};

Settled settle(const std::string& engine, std::shared_ptr<HeadLoad> load, double settle_s = 0.0, double duration_s = 2.0) {
  const Model m = upright_head();
  Protocol p;
  p.settle_duration_s = settle_s;
  p.duration_s = duration_s;
  p.output_step_s = duration_s / 100;
  p.window_end_s = duration_s;
  p.head_load = std::move(load);
  SolverOptions o;
  o.accuracy = 1e-9;
  const RunResult r = make_engine(engine)->run(m, FixedBaseMotion{}, p, o);
  EXPECT_TRUE(r.ok) << r.failure;
  const TimeSeries& s = r.series;
  return {s.columns[s.find("theta")].values.back(), s.columns[s.find(kColumnLoadOnBaseForceX)].values.back(),
          s.columns[s.find(kColumnLoadOnBaseForceY)].values.back()};
}

double gravity_moment(double theta) { return kMass * kG * kL * std::sin(theta); }

class HeadLoadOnEngine : public ::testing::TestWithParam<std::string> {};

TEST_P(HeadLoadOnEngine, TorqueSettlesWhereTheSpringBalancesTorqueAndGravity) {
  for (double theta : {0.3, -0.2}) {
    const double tau = kK * theta - gravity_moment(theta);
    const Settled s = settle(GetParam(), constant_load(LoadFrame::kGround, {0, 0, 0}, 0, 0, tau));
    EXPECT_NEAR(s.theta, theta, 1e-6) << "tau = " << tau;
    EXPECT_NEAR(s.base_fx, 0.0, 1e-6);
    EXPECT_NEAR(s.base_fy, -kMass * kG, 1e-6);
  }
}

TEST_P(HeadLoadOnEngine, HeadFrameForceKeepsItsLever) {
  const double theta = 0.25, d = 0.08;
  const double fx = (gravity_moment(theta) - kK * theta) / d;  // −k θ + m g L sin θ − d F = 0
  const Settled s = settle(GetParam(), constant_load(LoadFrame::kHead, {0, d, 0}, fx, 0, 0));
  EXPECT_NEAR(s.theta, theta, 1e-6);
  EXPECT_NEAR(s.base_fx, fx * std::cos(theta), 1e-6);          // the force turned with the head
  EXPECT_NEAR(s.base_fy, fx * std::sin(theta) - kMass * kG, 1e-6);
}

TEST_P(HeadLoadOnEngine, GroundFrameForceLeverShortensWithTheAngle) {
  const double theta = -0.3, d = 0.08;
  const double fx = (gravity_moment(theta) - kK * theta) / (d * std::cos(theta));
  const Settled s = settle(GetParam(), constant_load(LoadFrame::kGround, {0, d, 0}, fx, 0, 0));
  EXPECT_NEAR(s.theta, theta, 1e-6);
  EXPECT_NEAR(s.base_fx, fx, 1e-6);
  EXPECT_NEAR(s.base_fy, -kMass * kG, 1e-6);
}

TEST_P(HeadLoadOnEngine, SettlingHoldsTheFirstSample) {
  // Two samples: τ₁ at t = 0, τ₂ from t = 1 s. After 2 s of settling the run starts (t = 0)
  // at the equilibrium of τ₁, whatever comes later.
  const double theta1 = 0.2, theta2 = 0.4;
  auto load = constant_load(LoadFrame::kGround, {0, 0, 0}, 0, 0, kK * theta1 - gravity_moment(theta1));
  load->time_s.push_back(1.0);
  load->force_x_N.push_back(0), load->force_y_N.push_back(0);
  load->torque_z_Nm.push_back(kK * theta2 - gravity_moment(theta2));
  EXPECT_NEAR(settle(GetParam(), load, 2.0, 1e-3).theta, theta1, 1e-6);
  EXPECT_NEAR(settle(GetParam(), load, 2.0, 3.0).theta, theta2, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(BothEngines, HeadLoadOnEngine, ::testing::Values("chain", "simbody"));

TEST(HeadLoad, InterpolatesAndHoldsBeyondTheSamples) {
  HeadLoad l;
  l.time_s = {0.0, 2.0};
  l.force_x_N = {1.0, 3.0}, l.force_y_N = {0.0, -2.0}, l.torque_z_Nm = {0.5, 0.5};
  l.source = "test";
  EXPECT_DOUBLE_EQ(l.at(1.0).force_x_N, 2.0);
  EXPECT_DOUBLE_EQ(l.at(0.5).force_y_N, -0.5);
  EXPECT_DOUBLE_EQ(l.at(-1.0).force_x_N, 1.0);
  EXPECT_DOUBLE_EQ(l.at(5.0).force_x_N, 3.0);
  l.time_s = {0.0, 0.0};
  EXPECT_THROW(l.validate(), Error);
}

}  // namespace
}  // namespace ahtsim
