// OpenSim's CoordinateLimitForce as ahtsim evaluates it, and expressions in q and qdot.
#include <gtest/gtest.h>

#include <cmath>

#include "ahtsim/error.h"
#include "ahtsim/laws/coordinate_limit.h"
#include "ahtsim/laws/expression_force.h"

namespace ahtsim::laws {
namespace {

CoordinateLimitForce knee() {
  CoordinateLimitForce f;
  f.upper_stiffness = 100, f.upper_limit = 0.5, f.lower_stiffness = 50, f.lower_limit = -1.0;
  f.damping = 2.0, f.transition = 0.1;
  return f;
}

TEST(CoordinateLimit, ZeroBetweenTheLimitsFullSpringBeyondTheTransition) {
  const CoordinateLimitForce f = knee();
  EXPECT_EQ(coordinate_limit_force(f, 0.0, 3.0), 0.0);
  EXPECT_EQ(coordinate_limit_force(f, 0.5, 3.0), 0.0);
  EXPECT_DOUBLE_EQ(coordinate_limit_force(f, 0.7, 0.0), -100 * 0.2);
  EXPECT_DOUBLE_EQ(coordinate_limit_force(f, 0.7, 1.5), -100 * 0.2 - 2.0 * 1.5);
  EXPECT_DOUBLE_EQ(coordinate_limit_force(f, -1.3, -1.0), 50 * 0.3 + 2.0);
  // Midway through the transition the quintic step is exactly ½.
  EXPECT_NEAR(coordinate_limit_force(f, 0.55, 0.0), -50 * 0.05, 1e-12);
  EXPECT_NEAR(coordinate_limit_force(f, -1.05, 0.0), 25 * 0.05, 1e-12);
}

TEST(CoordinateLimit, StepIsSmooth) {
  // C² at both ends of the transition: finite-difference slopes match from both sides.
  const double h = 1e-7;
  for (double x : {0.0, 1.0}) {
    const double left = (quintic_step(x, 0, 1, 0, 1) - quintic_step(x - h, 0, 1, 0, 1)) / h;
    const double right = (quintic_step(x + h, 0, 1, 0, 1) - quintic_step(x, 0, 1, 0, 1)) / h;
    EXPECT_NEAR(left, right, 1e-6);
  }
}

TEST(ExpressionForce, EvaluatesQAndQdotWithLeptonStep) {
  CompiledExpression f("-10*(q-0.1)-0.5*qdot + 2*step(q-1)", "test");
  EXPECT_DOUBLE_EQ(f(0.3, 2.0), -10 * 0.2 - 1.0);
  EXPECT_DOUBLE_EQ(f(1.0, 0.0), -9.0 + 2.0);  // step(0) = 1, as Lepton defines it
  CompiledExpression g("exp(min(q,40))*max(qdot,0)^2", "test");
  EXPECT_DOUBLE_EQ(g(0.0, -3.0), 0.0);
  EXPECT_DOUBLE_EQ(g(0.0, 3.0), 9.0);
}

TEST(ExpressionForce, BadExpressionsNameTheProblem) {
  try {
    CompiledExpression("-k*q", "forces.neck");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("forces.neck: expression \"-k*q\""), std::string::npos) << e.what();
  }
  EXPECT_THROW(CompiledExpression("q*(1+", "x"), Error);
}

}  // namespace
}  // namespace ahtsim::laws
