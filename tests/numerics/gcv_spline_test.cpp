// The quintic GCV spline (Simbody's GCVSPL port) with error variance 0, as OpenSim's
// InverseDynamicsTool uses it: it interpolates, reproduces quadratics with their exact
// derivatives (a natural spline of half-order 3 reproduces polynomials of degree < 3), and
// differentiates a smooth signal accurately away from the ends.
#include "ahtsim/numerics/gcv_spline.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ahtsim/error.h"

using ahtsim::GcvSpline;

TEST(GcvSpline, ReproducesQuadraticsExactly) {
  std::vector<double> t, y;
  for (int i = 0; i <= 40; ++i) t.push_back(0.025 * i), y.push_back(1 + 2 * t.back() - 3 * t.back() * t.back());
  const GcvSpline s(t, y);
  for (double x : {0.0, 0.0125, 0.3, 0.77, 1.0}) {
    EXPECT_NEAR(s.value(x), 1 + 2 * x - 3 * x * x, 1e-9) << x;
    EXPECT_NEAR(s.derivative(x, 1), 2 - 6 * x, 1e-7) << x;
    EXPECT_NEAR(s.derivative(x, 2), -6, 1e-5) << x;
  }
}

TEST(GcvSpline, InterpolatesAndDifferentiatesSmoothSignals) {
  std::vector<double> t, y;
  const double w = 2 * M_PI * 1.5;
  for (int i = 0; i <= 240; ++i) t.push_back(i / 240.0), y.push_back(std::sin(w * t.back()));
  const GcvSpline s(t, y);
  for (size_t i = 0; i < t.size(); i += 17) EXPECT_NEAR(s.value(t[i]), y[i], 1e-9);
  for (double x = 0.2; x <= 0.8; x += 0.01) {
    EXPECT_NEAR(s.derivative(x, 1), w * std::cos(w * x), 1e-6 * w);
    EXPECT_NEAR(s.derivative(x, 2), -w * w * std::sin(w * x), 1e-5 * w * w);
  }
}

TEST(GcvSpline, RejectsBadInput) {
  EXPECT_THROW(GcvSpline({0, 1, 2}, {0, 1, 2}), ahtsim::Error);  // too few for degree 5
  EXPECT_THROW(GcvSpline({0, 1, 1, 2, 3, 4}, {0, 1, 2, 3, 4, 5}), ahtsim::Error);
  EXPECT_THROW(GcvSpline({0, 1, 2, 3, 4, 5}, {0, 1, NAN, 3, 4, 5}), ahtsim::Error);
  EXPECT_THROW(GcvSpline({0, 1, 2, 3, 4, 5}, {0, 1, 2, 3, 4, 5}, 4), ahtsim::Error);
}
