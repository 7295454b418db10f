// OpenSim's GCVSpline as a ScalarFunction, against closed forms. Woltring's natural spline
// of degree 2m − 1 (half_order m) minimises ∫ s^(m)² among the functions through the data
// (error variance 0), so it is the unique interpolant with s^(m) … s^(2m−2) = 0 at both
// ends: a polynomial of degree < m passes those conditions and is therefore reproduced
// exactly, with its derivatives; any data are interpolated at the knots; and the end
// derivatives m … 2m − 2 vanish. With smoothing (GCV, variance < 0) a polynomial of degree
// < m is still reproduced (zero residual and zero penalty at once).
#include <gtest/gtest.h>

#include <cmath>

#include <SimTKmath.h>

#include "ahtsim/error.h"
#include "ahtsim/numerics/scalar_function.h"

namespace ahtsim::numerics {
namespace {

double quadratic(double x, int order = 0) {
  switch (order) {
    case 0: return 0.02 + 0.01 * x - 0.03 * x * x;
    case 1: return 0.01 - 0.06 * x;
    case 2: return -0.06;
    default: return 0.0;
  }
}

ScalarFunction gcv(int half_order, const std::vector<double>& x, double (*g)(double, int)) {
  ScalarFunction f;
  f.kind = FunctionKind::kGcvSpline;
  f.half_order = half_order;
  f.x = x;
  f.coefficients.clear();
  for (double v : x) f.y.push_back(g(v, 0));
  return f;
}

const std::vector<double> kKnots = {-2.0, -1.4, -0.9, -0.1, 0.3, 0.8, 1.5, 1.6, 2.2};  // uneven

TEST(GcvSplineFunction, QuinticThroughAQuadraticIsTheQuadraticWithItsDerivatives) {
  const FunctionEvaluator s(gcv(3, kKnots, quadratic));
  for (double x : {-2.0, -1.7, -0.5, 0.0, 0.31, 1.55, 2.0, 2.2})
    for (int order = 0; order <= 2; ++order) EXPECT_NEAR(s(x, order), quadratic(x, order), 1e-10) << x << " order " << order;
  EXPECT_NEAR(s(0.7, 3), 0.0, 1e-9);
  EXPECT_EQ(s(0.7, 6), 0.0);  // above the degree
}

TEST(GcvSplineFunction, InterpolatesAnyDataWithNaturalEndConditions) {
  auto wave = [](double x, int) { return std::sin(1.3 * x) + 0.2 * x * x * x; };
  for (int m : {2, 3}) {  // cubic: s'' = 0 at the ends; quintic: s''' = s'''' = 0
    const FunctionEvaluator s(gcv(m, kKnots, wave));
    for (double x : kKnots) EXPECT_NEAR(s(x), wave(x, 0), 1e-10) << "m " << m << " x " << x;
    for (double end : {kKnots.front(), kKnots.back()})
      for (int order = m; order <= 2 * m - 2; ++order)
        EXPECT_NEAR(s(end, order), 0.0, 1e-7) << "m " << m << " end " << end << " order " << order;
    // And it is not a polynomial of low degree: the curvature varies inside.
    EXPECT_GT(std::abs(s(0.0, 2) - s(1.0, 2)), 0.1);
  }
}

TEST(GcvSplineFunction, CrossValidatedSmoothingKeepsALine) {
  auto line = [](double x, int order) { return order == 0 ? 0.5 - 0.25 * x : order == 1 ? -0.25 : 0.0; };
  ScalarFunction f = gcv(2, kKnots, line);
  f.error_variance = -1;  // OpenSim: negative → smoothing chosen by GCV
  const FunctionEvaluator s(f);
  for (double x : {-1.9, 0.0, 1.2})
    for (int order = 0; order <= 2; ++order) EXPECT_NEAR(s(x, order), line(x, order), 1e-8) << x << " order " << order;
}

TEST(GcvSplineFunction, StoredCoefficientsWithoutDataEvaluateTheFittedSpline) {
  // The coefficients as a GCVSPL fit (Simbody's SplineFitter, as OpenSim 4 fills
  // <coefficients>) leaves them; the function holds only x and those coefficients.
  SimTK::Vector x(static_cast<int>(kKnots.size())), y(x.size());
  for (int i = 0; i < x.size(); ++i) x[i] = kKnots[i], y[i] = quadratic(kKnots[i]);
  const SimTK::Vector c = SimTK::SplineFitter<double>::fitFromErrorVariance(5, x, y, 0.0).getSpline().getControlPointValues();
  ScalarFunction f;
  f.kind = FunctionKind::kGcvSpline;
  f.half_order = 3;
  f.x = kKnots;
  f.coefficients.clear();  // (a default ScalarFunction holds {0})
  for (int i = 0; i < c.size(); ++i) f.coefficients.push_back(c[i]);
  const FunctionEvaluator s(f);
  for (double v : {-1.3, 0.05, 1.9})
    for (int order = 0; order <= 2; ++order) EXPECT_NEAR(s(v, order), quadratic(v, order), 1e-10) << v << " order " << order;
}

TEST(GcvSplineFunction, IllFormedSplinesAreErrors) {
  ScalarFunction f = gcv(3, kKnots, quadratic);
  f.half_order = 5;
  EXPECT_THROW(FunctionEvaluator{f}, Error);
  f.half_order = 0;
  EXPECT_THROW(FunctionEvaluator{f}, Error);
  f = gcv(3, {0, 1, 2, 3, 4}, quadratic);  // 5 points, a quintic needs 6
  EXPECT_THROW(FunctionEvaluator{f}, Error);
  f = gcv(3, kKnots, quadratic);
  f.y.pop_back();
  EXPECT_THROW(FunctionEvaluator{f}, Error);
  f.y.clear();  // neither data nor coefficients
  EXPECT_THROW(FunctionEvaluator{f}, Error);
}

TEST(GcvSplineFunction, OutsideTheKnotsIsAnErrorNotAnAbort) {
  // Simbody's SPLDER asserts on t outside [x₀, x_last] (Debian builds keep assertions).
  const FunctionEvaluator s(gcv(3, kKnots, quadratic));
  EXPECT_NEAR(s(kKnots.back()), quadratic(kKnots.back()), 1e-10);
  EXPECT_THROW(s(kKnots.back() + 0.01), Error);
  EXPECT_THROW(s(kKnots.front() - 0.01, 1), Error);
}

}  // namespace
}  // namespace ahtsim::numerics
