// OpenSim's function types against closed forms: the FMM cubic spline reproduces any
// cubic (its end conditions match the end points' cubic), extrapolates linearly with the
// end slopes; polynomial, sine and multiplier derivatives are the analytic ones.
#include "ahtsim/numerics/scalar_function.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ahtsim/error.h"

namespace ahtsim::numerics {
namespace {

TEST(ScalarFunction, SimmSplineReproducesACubicAndItsDerivatives) {
  auto cubic = [](double x) { return 0.3 * x * x * x - 1.2 * x * x + 0.5 * x - 2.0; };
  ScalarFunction f;
  f.kind = FunctionKind::kSimmSpline;
  f.x = {-1.0, -0.2, 0.5, 1.7, 2.0, 3.4};  // uneven spacing
  for (double x : f.x) f.y.push_back(cubic(x));
  const FunctionEvaluator s(f);
  for (double x : {-1.0, -0.7, 0.0, 0.5, 1.1, 2.0, 2.9, 3.4}) {
    EXPECT_NEAR(s(x), cubic(x), 1e-12) << x;
    EXPECT_NEAR(s(x, 1), 0.9 * x * x - 2.4 * x + 0.5, 1e-11) << x;
    EXPECT_NEAR(s(x, 2), 1.8 * x - 2.4, 1e-10) << x;
  }
  // Outside: the end value plus the end slope times the distance; curvature zero.
  const double slope = 0.9 * 3.4 * 3.4 - 2.4 * 3.4 + 0.5;
  EXPECT_NEAR(s(4.0), cubic(3.4) + slope * 0.6, 1e-11);
  EXPECT_NEAR(s(4.0, 1), slope, 1e-11);
  EXPECT_EQ(s(4.0, 2), 0.0);
  f.kind = FunctionKind::kNaturalCubicSpline;  // OpenSim's NaturalCubicSpline: same algorithm
  EXPECT_NEAR(FunctionEvaluator(f)(1.1), cubic(1.1), 1e-12);
}

TEST(ScalarFunction, TwoPointSplineIsTheLine) {
  ScalarFunction f;
  f.kind = FunctionKind::kSimmSpline;
  f.x = {0.0, 2.0};
  f.y = {1.0, 2.0};
  const FunctionEvaluator s(f);
  EXPECT_DOUBLE_EQ(s(1.0), 1.5);
  EXPECT_DOUBLE_EQ(s(-2.0), 0.0);
  EXPECT_DOUBLE_EQ(s(0.3, 1), 0.5);
}

TEST(ScalarFunction, PolynomialSineMultiplierAndLinearDerivatives) {
  ScalarFunction p;
  p.kind = FunctionKind::kPolynomial;
  p.coefficients = {2.0, -1.0, 0.5, 3.0};  // 2x³ − x² + 0.5x + 3
  const FunctionEvaluator P(p);
  EXPECT_DOUBLE_EQ(P(2.0), 16 - 4 + 1 + 3);
  EXPECT_DOUBLE_EQ(P(2.0, 1), 24 - 4 + 0.5);
  EXPECT_DOUBLE_EQ(P(2.0, 2), 24 - 2);
  EXPECT_DOUBLE_EQ(P(2.0, 3), 12);
  ScalarFunction sine;
  sine.kind = FunctionKind::kSine;
  sine.coefficients = {0.4, 3.0, 0.2, 1.0};
  const FunctionEvaluator S(sine);
  EXPECT_NEAR(S(0.7), 0.4 * std::sin(2.3) + 1.0, 1e-15);
  EXPECT_NEAR(S(0.7, 1), 1.2 * std::cos(2.3), 1e-14);
  EXPECT_NEAR(S(0.7, 2), -3.6 * std::sin(2.3), 1e-14);
  ScalarFunction mult;
  mult.kind = FunctionKind::kMultiplier;
  mult.coefficients = {-2.0};
  mult.inner = {sine};
  EXPECT_NEAR(FunctionEvaluator(mult)(0.7, 1), -2.4 * std::cos(2.3), 1e-14);
  const FunctionEvaluator L(ScalarFunction::linear(2.0, -1.0));
  EXPECT_DOUBLE_EQ(L(3.0), 5.0);
  EXPECT_DOUBLE_EQ(L(3.0, 1), 2.0);
  EXPECT_DOUBLE_EQ(L(3.0, 2), 0.0);
}

TEST(ScalarFunction, IllFormedFunctionsAreErrors) {
  ScalarFunction f;
  f.kind = FunctionKind::kSimmSpline;
  f.x = {0.0, 1.0, 1.0};
  f.y = {0.0, 1.0, 2.0};
  EXPECT_THROW(FunctionEvaluator{f}, Error);
  f.kind = FunctionKind::kMultiplier;
  f.coefficients = {1.0};
  EXPECT_THROW(FunctionEvaluator{f}, Error);
}

}  // namespace
}  // namespace ahtsim::numerics
