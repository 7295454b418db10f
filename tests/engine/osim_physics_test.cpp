// Imported OpenSim models move as physics says: the double pendulum of point masses
// conserves energy and swings at its closed-form small-angle normal-mode frequency; the
// bouncing block's heel presses on the platform with the Hunt–Crossley force of SPEC §4;
// a CustomJoint rotates about its own (oblique) axis and moves along a spline coupling;
// locked and prescribed coordinates follow their constraints.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <Eigen/Geometry>

#include "ahtsim/engine/engine.h"
#include "ahtsim/engine/simbody/simbody_system.h"
#include "ahtsim/io/osim/osim_reader.h"
#include "ahtsim/model/validate.h"

namespace ahtsim {
namespace {

constexpr double kG = 9.80665;

std::string shared(const std::string& name) {
  return std::string(AHTSIM_SHARED_DATA_DIR) + "/opensim-models/" + name;
}
#define SKIP_WITHOUT(file) \
  if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " is absent (shared data)"

const std::vector<double>& column(const TimeSeries& s, const std::string& name) {
  const int i = s.find(name);
  EXPECT_GE(i, 0) << name;
  return s.columns.at(i).values;
}

RunResult free_run(const Model& m, double duration_s, const std::string& engine, double accuracy = 1e-8) {
  Protocol p = Protocol::for_model(m, duration_s);
  p.output_step_s = 1e-3;
  SolverOptions o;
  o.accuracy = accuracy;
  FixedBaseMotion still;
  return make_engine(engine)->run(m, still, p, o);
}

// Point masses m on massless links of length L (file: rods 0.5 m, masses 1 kg at the rod
// origins, pin1 1.1 m above ground's origin): absolute angles θ1 = q1, θ2 = q1 + q2 from
// the downward vertical.
double pendulum_energy(double q1, double q2, double u1, double u2, double m, double L) {
  const double a1 = q1, a2 = q1 + q2, w1 = u1, w2 = u1 + u2;
  const double y1 = -L * std::cos(a1), y2 = y1 - L * std::cos(a2);
  const double v1x = L * std::cos(a1) * w1, v1y = L * std::sin(a1) * w1;
  const double v2x = v1x + L * std::cos(a2) * w2, v2y = v1y + L * std::sin(a2) * w2;
  return 0.5 * m * (v1x * v1x + v1y * v1y + v2x * v2x + v2y * v2y) + m * kG * (y1 + y2);
}

TEST(OsimDoublePendulum, FreeSwingConservesEnergyOnBothEngines) {
  const std::string path = shared("double_pendulum.osim");
  SKIP_WITHOUT(path);
  const Model m = io::read_osim_file(path).model;  // from q1 = −45°, q2 = −60° at rest
  for (const char* engine : {"simbody", "chain"}) {
    const RunResult r = free_run(m, 3.0, engine);
    ASSERT_TRUE(r.ok) << r.failure;
    const auto &q1 = column(r.series, "q1"), &q2 = column(r.series, "q2");
    const auto &u1 = column(r.series, "q1_rate"), &u2 = column(r.series, "q2_rate");
    const double e0 = pendulum_energy(-0.78539816, -1.04719755, 0, 0, 1.0, 0.5);
    double worst = 0, swing = 0;
    for (size_t k = 0; k < q1.size(); ++k) {
      worst = std::max(worst, std::abs(pendulum_energy(q1[k], q2[k], u1[k], u2[k], 1.0, 0.5) - e0));
      swing = std::max(swing, std::abs(q2[k] + 1.04719755));
    }
    EXPECT_GT(swing, 0.5) << engine;  // it really swings
    EXPECT_LT(worst, 1e-5 * std::abs(e0)) << engine << ": energy drift " << worst << " J of " << e0 << " J";
  }
}

TEST(OsimDoublePendulum, SmallSwingInTheSlowModeHasTheClosedFormPeriod) {
  const std::string path = shared("double_pendulum.osim");
  SKIP_WITHOUT(path);
  Model m = io::read_osim_file(path).model;
  // Equal masses and lengths: ω² = (2 ∓ √2) g/L; the slow mode has θ2/θ1 = √2 (absolute
  // angles), i.e. q2 = (√2 − 1) q1. Started in that shape it stays a pure cosine.
  const double L = 0.5, A = 0.01;
  m.joints[m.find_joint("pin1")].coordinates[0].default_value = A;
  m.joints[m.find_joint("pin2")].coordinates[0].default_value = (std::sqrt(2.0) - 1.0) * A;
  validate(m, "test");
  const double omega = std::sqrt((2.0 - std::sqrt(2.0)) * kG / L);
  const RunResult r = free_run(m, 6.0, "simbody", 1e-9);
  ASSERT_TRUE(r.ok) << r.failure;
  const auto& q1 = column(r.series, "q1");
  const auto& t = r.series.time_s;
  std::vector<double> downward;  // q1 crossing zero downward, interpolated
  for (size_t k = 1; k < q1.size(); ++k)
    if (q1[k - 1] > 0 && q1[k] <= 0) downward.push_back(t[k - 1] + (t[k] - t[k - 1]) * q1[k - 1] / (q1[k - 1] - q1[k]));
  ASSERT_GE(downward.size(), 3u);
  const double period = (downward.back() - downward.front()) / (downward.size() - 1);
  EXPECT_NEAR(period, 2 * M_PI / omega, 1e-4 * 2 * M_PI / omega) << "closed form " << 2 * M_PI / omega << " s";
}

TEST(OsimBouncingBlock, HeelContactForceIsTheHuntCrossleyLawOfSpec4) {
  const std::string path = shared("bouncing_block.osim");
  SKIP_WITHOUT(path);
  Model m = io::read_osim_file(path).model;
  // Upright: every coordinate zero except the block's height, so the heel (R = 0.05 m, on
  // link2's origin, 1.0 m below the block) penetrates the platform (normal +y) by x,
  // sinking at speed v.
  const double R = 0.05, x = 1e-3, v = 0.2;
  for (auto& j : m.joints)
    for (auto& q : j.coordinates) q.default_value = q.default_speed = 0.0;
  Coordinate& height = m.joints[m.find_joint("ground_block")].coordinates[4];
  height.default_value = 1.0 + R - x;
  height.default_speed = -v;
  validate(m, "test");
  FixedBaseMotion still;
  SimbodySystem sys(m, still);
  SimTK::State s = sys.make_state(m, 0.0);
  sys.system.realize(s, SimTK::Stage::Dynamics);
  SimTK::Vector_<SimTK::SpatialVec> body_forces(sys.matter.getNumBodies(), SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
  SimTK::Vector_<SimTK::Vec3> particle_forces(0);
  SimTK::Vector mobility(s.getNU(), 0.0);
  int found = 0;
  for (int i = 0; i < sys.forces.getNumForces(); ++i) {
    const SimTK::Force& f = sys.forces.getForce(SimTK::ForceIndex(i));
    if (!SimTK::HuntCrossleyForce::isInstanceOf(f)) continue;
    f.calcForceContribution(s, body_forces, particle_forces, mobility);
    ++found;
  }
  ASSERT_EQ(found, 1);
  // SPEC §4 by hand: both surfaces E = 1e8 Pa, c = 0.5 s/m → s = ½, E = 1e8/2^(3/2).
  const double E = 1e8 / std::pow(2.0, 1.5), c = 0.5;
  const double expected = 4.0 / 3.0 * std::sqrt(R) * E * std::pow(x, 1.5) * (1 + 1.5 * c * v);
  const SimTK::Vec3 f_heel = body_forces[sys.mobods[m.find_body("link2")].getMobilizedBodyIndex()][1];
  EXPECT_NEAR(f_heel[1], expected, 1e-9 * expected);
  // The file's −1.57079633 rad is π/2 to 3e-9 rad: the platform's normal tilts by that, the
  // heel slides along it at 7e-10 m/s, and Hollars friction (v_t = 0.01 m/s) answers with
  // ~2e-5 N — negligible, but not zero.
  EXPECT_NEAR(f_heel[0], 0.0, 1e-6 * expected);
}

TEST(OsimCustomJoint, ArmRotatesAboutTheObliqueShoulderAxis) {
  const std::string path = shared("arm26.osim");
  SKIP_WITHOUT(path);
  Model m = io::read_osim_file(path).model;
  const double angle = 0.7;
  m.joints[m.find_joint("r_shoulder")].coordinates[0].default_value = angle;
  validate(m, "test");
  FixedBaseMotion still;
  SimbodySystem sys(m, still);
  SimTK::State s = sys.make_state(m, 0.0);
  sys.system.realize(s, SimTK::Stage::Position);
  // Rodrigues: the epicondyle marker (on the humerus) turns by the angle about the unit
  // axis through the shoulder centre, ground → base (0, 0.8, 0) → (−0.017545, −0.007, 0.17).
  const Marker& k = m.markers[1];
  const Eigen::Vector3d centre(-0.017545, 0.8 - 0.007, 0.17), r(k.position_m[0], k.position_m[1], k.position_m[2]);
  const Eigen::Vector3d axis = Eigen::Vector3d(-0.05889802, 0.0023, 0.99826136).normalized();
  const Eigen::Vector3d expected = centre + Eigen::AngleAxisd(angle, axis) * r;
  const SimTK::Vec3 got = sys.mobods[m.find_body(k.body)].findStationLocationInGround(
      s, SimTK::Vec3(k.position_m[0], k.position_m[1], k.position_m[2]));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], expected[i], 1e-12);
}

constexpr const char* kCoupledKnee = R"(<OpenSimDocument Version="40000"><Model name="knee">
<BodySet><objects>
<Body name="shank"><mass>1</mass><mass_center>0 -0.2 0</mass_center><inertia>0.01 0.001 0.01 0 0 0</inertia></Body>
</objects></BodySet>
<JointSet><objects>
<CustomJoint name="knee"><socket_parent_frame>/ground</socket_parent_frame><socket_child_frame>/bodyset/shank</socket_child_frame>
<coordinates><Coordinate name="knee_angle"><default_value>-0.5</default_value></Coordinate>
<Coordinate name="slide"><default_value>0</default_value><locked>true</locked></Coordinate></coordinates>
<SpatialTransform>
<TransformAxis name="rotation1"><coordinates>knee_angle</coordinates><axis>0 0 1</axis><LinearFunction name="function"><coefficients>1 0</coefficients></LinearFunction></TransformAxis>
<TransformAxis name="rotation2"><coordinates></coordinates><axis>1 0 0</axis><Constant name="function"><value>0</value></Constant></TransformAxis>
<TransformAxis name="rotation3"><coordinates></coordinates><axis>0 1 0</axis><Constant name="function"><value>0</value></Constant></TransformAxis>
<TransformAxis name="translation1"><coordinates>knee_angle</coordinates><axis>1 0 0</axis>
<SimmSpline name="function"><x>-2 -1 0 1</x><y>-0.004 -0.002 0 0.001</y></SimmSpline></TransformAxis>
<TransformAxis name="translation2"><coordinates>slide</coordinates><axis>0 1 0</axis><Sine name="function"><amplitude>0.01</amplitude><omega>1</omega><phase>0</phase><offset>0</offset></Sine></TransformAxis>
<TransformAxis name="translation3"><coordinates></coordinates><axis>0 0 1</axis><Constant name="function"><value>0</value></Constant></TransformAxis>
</SpatialTransform></CustomJoint>
</objects></JointSet></Model></OpenSimDocument>)";

TEST(OsimCustomJoint, SplineCouplingMovesTheChildAndLockedCoordinateHolds) {
  Model m = io::parse_osim(kCoupledKnee, "knee.osim").model;
  FixedBaseMotion still;
  SimbodySystem sys(m, still);
  SimTK::State s = sys.make_state(m, 0.0);
  sys.system.realize(s, SimTK::Stage::Position);
  // x(−0.5) of the FMM spline: these four points lie on one cubic, which the spline
  // reproduces exactly (its end conditions match that cubic's third derivatives).
  // Cubic through (−2, −0.004), (−1, −0.002), (0, 0), (1, 0.001): y = a x³ + b x² + c x.
  // From the points: a + b + c = 0.001, −a + b − c = −0.002, −8a + 4b − 2c = −0.004
  // → b = −0.0005, a + c = 0.0015, −8a − 2c = −0.002 → a = −1/6000, c = 0.0015 + 1/6000.
  const double a = -1.0 / 6000, b = -0.0005, c = 0.0015 + 1.0 / 6000, q = -0.5;
  const SimTK::Vec3 origin = sys.mobods[m.find_body("shank")].getBodyOriginLocation(s);
  EXPECT_NEAR(origin[0], a * q * q * q + b * q * q + c * q, 1e-15);
  EXPECT_NEAR(origin[1], 0.0, 1e-15);  // sin(slide = 0)
  // The locked slide stays at 0 under gravity while the knee swings.
  Protocol p = Protocol::for_model(m, 0.5);
  p.output_step_s = 0.01;
  const RunResult r = make_engine("simbody")->run(m, still, p, SolverOptions{});
  ASSERT_TRUE(r.ok) << r.failure;
  for (double v : column(r.series, "slide")) EXPECT_NEAR(v, 0.0, 1e-8);
  EXPECT_GT(std::abs(column(r.series, "knee_angle").back() + 0.5), 0.01);
}

TEST(OsimCoordinates, PrescribedCoordinateFollowsItsFunction) {
  std::string text = kCoupledKnee;
  const std::string locked = "<locked>true</locked>";
  text.replace(text.find(locked), locked.size(),
               "<prescribed>true</prescribed><prescribed_function><Sine name=\"f\"><amplitude>0.3</amplitude>"
               "<omega>6</omega><phase>0</phase><offset>0</offset></Sine></prescribed_function>");
  Model m = io::parse_osim(text, "knee.osim").model;
  ASSERT_TRUE(m.joints[0].coordinates[1].prescribed);
  Protocol p = Protocol::for_model(m, 1.0);
  p.output_step_s = 0.01;
  FixedBaseMotion still;
  const RunResult r = make_engine("simbody")->run(m, still, p, SolverOptions{});
  ASSERT_TRUE(r.ok) << r.failure;
  const auto& slide = column(r.series, "slide");
  for (size_t k = 0; k < slide.size(); ++k) EXPECT_NEAR(slide[k], 0.3 * std::sin(6 * r.series.time_s[k]), 1e-7);
}

}  // namespace
}  // namespace ahtsim
