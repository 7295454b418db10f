// OpenSim GCVSpline elements in a .osim CustomJoint: read as OpenSim's properties, the joint
// placed and moved as the closed form of the function says, energy conserved in a free
// swing (which fails if the spline's derivative disagrees with its value), kept through
// export → import, and clear errors (file, line, element) for malformed splines.
#include <gtest/gtest.h>

#include <cmath>

#include <Simbody.h>

#include "ahtsim/engine/simbody/simbody_system.h"
#include "ahtsim/error.h"
#include "ahtsim/io/osim/osim_reader.h"
#include "ahtsim/io/osim/osim_writer.h"

namespace ahtsim {
namespace {

// f(q) = 0.02 + 0.01 q − 0.03 q², sampled at the knots below: the quintic GCV spline through
// those samples is f itself (tests/numerics/gcv_spline_function_test.cpp says why).
double f(double q) { return 0.02 + 0.01 * q - 0.03 * q * q; }
double df(double q) { return 0.01 - 0.06 * q; }
const std::vector<double> kKnots = {-2.0, -1.4, -0.9, -0.1, 0.3, 0.8, 1.5, 1.6, 2.2};

std::string numbers(const std::vector<double>& v) {
  std::string s;
  for (double x : v) s += " " + std::to_string(x);
  return s;
}

// The line of the GCVSpline element is 9 in every document made here.
std::string document(const std::string& gcv_body) {
  std::vector<double> y;
  for (double q : kKnots) y.push_back(f(q));
  return std::string(R"(<OpenSimDocument Version="40000"><Model name="gcv"><gravity>0 -9.80665 0</gravity>
<BodySet><objects><Body name="b"><mass>1.5</mass><mass_center>0.1 -0.3 0</mass_center><inertia>0.02 0.01 0.03 0 0 0</inertia></Body></objects></BodySet>
<JointSet><objects>
<CustomJoint name="knee">
<socket_parent_frame>/ground</socket_parent_frame><socket_child_frame>/bodyset/b</socket_child_frame>
<coordinates><Coordinate name="q"><default_value>0.4</default_value><default_speed_value>1.3</default_speed_value></Coordinate></coordinates>
<SpatialTransform>
<TransformAxis name="rotation1"><coordinates>q</coordinates><axis>0 0 1</axis><LinearFunction name="function"><coefficients>1 0</coefficients></LinearFunction></TransformAxis><TransformAxis name="rotation2"><axis>1 0 0</axis><Constant name="function"><value>0</value></Constant></TransformAxis><TransformAxis name="rotation3"><axis>0 1 0</axis><Constant name="function"><value>0</value></Constant></TransformAxis><TransformAxis name="translation1"><axis>1 0 0</axis><Constant name="function"><value>0</value></Constant></TransformAxis><TransformAxis name="translation3"><axis>0 0 1</axis><Constant name="function"><value>0</value></Constant></TransformAxis>
<TransformAxis name="translation2"><coordinates>q</coordinates><axis>0 1 0</axis><GCVSpline name="function">)") +
         (gcv_body.empty() ? "<half_order>3</half_order><x>" + numbers(kKnots) + "</x><y>" + numbers(y) +
                                 "</y><weights>" + numbers(std::vector<double>(kKnots.size(), 1.0)) + "</weights>"
                           : gcv_body) +
         R"(</GCVSpline></TransformAxis>
</SpatialTransform></CustomJoint>
</objects></JointSet></Model></OpenSimDocument>
)";
}

const ScalarFunction& translation_y(const Model& m) { return m.joints.at(m.find_joint("knee")).spatial_transform.at(4).function; }

TEST(OsimGcvSpline, ReadAsOpenSimsProperties) {
  const Model m = io::parse_osim(document(""), "gcv.osim").model;
  const ScalarFunction& g = translation_y(m);
  EXPECT_EQ(g.kind, FunctionKind::kGcvSpline);
  EXPECT_EQ(g.half_order, 3);
  EXPECT_EQ(g.error_variance, 0.0);  // OpenSim's default
  EXPECT_EQ(g.x.size(), kKnots.size());
  EXPECT_DOUBLE_EQ(g.y[2], std::stod(std::to_string(f(-0.9))));
  EXPECT_TRUE(g.coefficients.empty());
  EXPECT_EQ(g.weights, std::vector<double>(kKnots.size(), 1.0));
}

TEST(OsimGcvSpline, CustomJointPlacesAndMovesTheBodyAsTheFunctionSays) {
  const Model m = io::parse_osim(document(""), "gcv.osim").model;
  FixedBaseMotion still;
  SimbodySystem sys(m, still);
  SimTK::State s = sys.make_state(m, 0.0);
  sys.system.realize(s, SimTK::Stage::Velocity);
  const SimTK::MobilizedBody& b = sys.mobods[static_cast<size_t>(m.find_body("b"))];
  // Closed form: the body frame is rotated by q about z and moved by f(q) along the ground's y
  // (OpenSim's CustomJoint: translations in the parent frame); its origin moves at f'(q) q̇.
  const double q = 0.4, u = 1.3;
  const SimTK::Vec3 p = b.getBodyOriginLocation(s), v = b.getBodyOriginVelocity(s);
  EXPECT_NEAR(p[0], 0.0, 1e-12);
  EXPECT_NEAR(p[1], f(q), 1e-10);
  EXPECT_NEAR(v[1], df(q) * u, 1e-10);
  EXPECT_NEAR(b.getBodyRotation(s).convertRotationToBodyFixedXYZ()[2], q, 1e-12);
  EXPECT_NEAR(b.getBodyAngularVelocity(s)[2], u, 1e-12);

  // Free swing under gravity for 1 s: the energy is conserved only if the mobilizer's
  // velocity map (the spline's derivative) matches its position map (the spline).
  const double e0 = sys.system.calcEnergy(s);
  SimTK::RungeKuttaMersonIntegrator integ(sys.system);
  integ.setAccuracy(1e-10);
  SimTK::TimeStepper ts(sys.system, integ);
  ts.initialize(s);
  double swing = 0;
  for (int k = 1; k <= 10; ++k) {
    ts.stepTo(0.1 * k);
    swing = std::max(swing, std::abs(ts.getState().getQ()[0] - q));
  }
  EXPECT_GT(swing, 0.1);  // it did move
  const double drift = std::abs(sys.system.calcEnergy(ts.getState()) - e0);
  EXPECT_LT(drift, 1e-7 * std::max(1.0, std::abs(e0)));
  RecordProperty("energy_drift_J", ::testing::PrintToString(drift) + " of " + ::testing::PrintToString(e0));
}

TEST(OsimGcvSpline, ExportThenImportKeepsIt) {
  for (const std::string& variant : {std::string(""),
                                     "<half_order>2</half_order><error_variance>-1</error_variance><x>" + numbers(kKnots) +
                                         "</x><coefficients>" + numbers({1, 2, 3, 4, 5, 6, 7, 8, 9}) + "</coefficients>"}) {
    const Model first = io::parse_osim(document(variant), "gcv.osim").model;
    const std::string once = io::format_osim(first);
    EXPECT_NE(once.find("<GCVSpline name=\"function\">"), std::string::npos);
    const Model second = io::parse_osim(once, "gcv-again.osim").model;
    EXPECT_EQ(translation_y(second), translation_y(first)) << variant;
    EXPECT_EQ(io::format_osim(second), once);
  }
}

std::string error_of(const std::string& gcv_body) {
  try {
    io::parse_osim(document(gcv_body), "bad.osim");
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(OsimGcvSpline, MalformedSplinesNameTheFileLineAndElement) {
  const std::string where = "bad.osim:9: <GCVSpline name=\"function\">: ";
  const std::string x = "<x>" + numbers(kKnots) + "</x>";
  std::string e = error_of("<half_order>3</half_order>" + x + "<coefficients>1 2 3 4</coefficients>");
  EXPECT_NE(e.find(where + "<coefficients> holds 4 values for 9 <x> values"), std::string::npos) << e;
  e = error_of("<half_order>3</half_order>" + x + "<y>1 2 3</y>");
  EXPECT_NE(e.find(where + "<y> holds 3 values for 9 <x> values"), std::string::npos) << e;
  e = error_of("<half_order>5</half_order>" + x + "<y>" + numbers(kKnots) + "</y>");
  EXPECT_NE(e.find(where + "<half_order> must be 1 (linear), 2 (cubic), 3 (quintic) or 4 (heptic), not 5"),
            std::string::npos)
      << e;
  e = error_of(x + "<y>" + numbers(kKnots) + "</y>");  // no half_order: OpenSim's default 0
  EXPECT_NE(e.find(where + "<half_order> must be"), std::string::npos) << e;
  e = error_of("<half_order>4</half_order><x>0 1 2 3 4 5</x><y>0 1 2 3 4 5</y>");
  EXPECT_NE(e.find(where + "a GCVSpline of half_order 4 needs at least 8 <x> values, the file gives 6"), std::string::npos) << e;
  e = error_of("<half_order>1</half_order><x>0 1 1</x><y>0 1 2</y>");
  EXPECT_NE(e.find(where + "<x> must increase strictly (value 3)"), std::string::npos) << e;
  e = error_of("<half_order>2</half_order>" + x);
  EXPECT_NE(e.find(where + "a GCVSpline needs its data points <y> or its <coefficients>"), std::string::npos) << e;
}

}  // namespace
}  // namespace ahtsim
