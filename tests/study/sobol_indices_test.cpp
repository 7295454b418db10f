// Sobol' indices through OpenTURNS (study/sobol_indices.h) on the Ishigami function
// f = sin X1 + a sin² X2 + b X3⁴ sin X1, X_i ~ U(−π, π), whose indices are known in closed
// form (Ishigami & Homma 1990; Sobol' & Levitan 1999), a = 7, b = 0.1:
//   V = a²/8 + bπ⁴/5 + b²π⁸/18 + 1/2,  V1 = bπ⁴/5 + b²π⁸/50 + 1/2,  V2 = a²/8,  V3 = 0,
//   V13 = 8b²π⁸/225,  T1 = (V1 + V13)/V, T2 = V2/V, T3 = V13/V.
#include "ahtsim/study/sobol_indices.h"

#include <cmath>

#include <gtest/gtest.h>

#include "ahtsim/error.h"

namespace ahtsim::study {
namespace {

constexpr double kPi = 3.141592653589793;

TEST(SobolIndices, IshigamiIndicesLieWithinTheBootstrapIntervals) {
  const double a = 7, b = 0.1, pi4 = std::pow(kPi, 4), pi8 = std::pow(kPi, 8);
  const double v = a * a / 8 + b * pi4 / 5 + b * b * pi8 / 18 + 0.5;
  const double v1 = b * pi4 / 5 + b * b * pi8 / 50 + 0.5, v2 = a * a / 8, v13 = 8 * b * b * pi8 / 225;
  const double s[3] = {v1 / v, v2 / v, 0}, t[3] = {(v1 + v13) / v, v2 / v, v13 / v};
  Distribution u;
  u.kind = DistributionKind::kUniform;
  u.lower = -kPi;
  u.upper = kPi;
  Distribution fixed;
  fixed.kind = DistributionKind::kDeterministic;
  fixed.mean = 2.0;
  const std::vector<Distribution> variables = {u, u, fixed, u};  // a fixed variable in between
  BatchModel f = [&](const std::vector<std::vector<double>>& points) {
    std::vector<std::vector<double>> out;
    for (const auto& x : points) {
      const double y = std::sin(x[0]) + a * std::pow(std::sin(x[1]), 2) + b * std::pow(x[3], 4) * std::sin(x[0]);
      out.push_back({y, 2.0 * y + x[2]});  // a second output with the same indices
    }
    return out;
  };
  for (SobolEstimator e : {SobolEstimator::kSaltelli, SobolEstimator::kJansen, SobolEstimator::kMartinez}) {
    SCOPED_TRACE(to_string(e));
    SobolOptions o;
    o.estimator = e;
    o.base_size = 20000;
    o.bootstrap_size = 100;
    o.seed = 5;
    const SobolResult r = sobol_indices(variables, f, 2, o);
    EXPECT_EQ(r.simulations, 20000 * (3 + 2));
    for (int k = 0; k < 2; ++k) {
      const int position[3] = {0, 1, 3};
      for (int i = 0; i < 3; ++i) {
        const SobolIndex& fi = r.first_order[k][position[i]];
        const SobolIndex& ti = r.total_order[k][position[i]];
        // Within the interval, widened by 0.02 for the bootstrap's own sampling noise.
        EXPECT_LE(fi.lower - 0.02, s[i]) << "S" << i + 1;
        EXPECT_GE(fi.upper + 0.02, s[i]) << "S" << i + 1;
        EXPECT_LE(ti.lower - 0.02, t[i]) << "T" << i + 1;
        EXPECT_GE(ti.upper + 0.02, t[i]) << "T" << i + 1;
        EXPECT_NEAR(fi.value, s[i], 0.05);
        EXPECT_NEAR(ti.value, t[i], 0.05);
      }
      EXPECT_EQ(r.first_order[k][2].value, 0.0);  // the fixed variable
    }
  }
  EXPECT_THROW(sobol_estimator_from_string("sobol", "s.toml: [sensitivity] estimator"), Error);
}

}  // namespace
}  // namespace ahtsim::study
