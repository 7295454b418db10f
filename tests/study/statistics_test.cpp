// Tests of the Monte Carlo statistics (SPEC §8, thesis §6.3 and Appendix D) against
// independent truth: published Clopper–Pearson values, the binomial tail equations that
// define the exact interval (summed here, not through a Beta quantile), Wilson's closed
// form, population correlations of a linear model derived from its variances, hand-worked
// empirical CDFs, and the sampling law of the Appendix D convergence statistic.
#include "ahtsim/study/statistics.h"

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "ahtsim/error.h"

namespace ahtsim::study {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Portable random numbers: std::mt19937_64 is fully specified by the standard, whereas the
// standard distributions are not, so uniforms and normals are made here from its raw bits.
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>((engine_() >> 11) + 1) * 0x1.0p-53; }  // (0, 1]
  double normal() {  // Box–Muller, one value per call
    const double u1 = uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
  }

 private:
  std::mt19937_64 engine_;
};

// P[Bin(n, p) ≤ x], summed term by term in logs (independent of any Beta function).
double binomial_cdf(long x, long n, double p) {
  if (x < 0) return 0.0;
  double sum = 0;
  for (long k = 0; k <= x; ++k)
    sum += std::exp(std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0) + k * std::log(p) +
                    (n - k) * std::log1p(-p));
  return sum;
}

// ---------------------------------------------------------------------------------------
// Empirical CDF

TEST(StatisticsEcdf, ProbabilityAtMostOnHandExample) {
  const Ecdf e = make_ecdf({3, 1, 2, 2});
  EXPECT_EQ(e.sorted, (std::vector<double>{1, 2, 2, 3}));
  EXPECT_DOUBLE_EQ(e.probability_at_most(0.5), 0.0);
  EXPECT_DOUBLE_EQ(e.probability_at_most(1.0), 0.25);  // ≤, not <
  EXPECT_DOUBLE_EQ(e.probability_at_most(1.5), 0.25);
  EXPECT_DOUBLE_EQ(e.probability_at_most(2.0), 0.75);  // both tied values count
  EXPECT_DOUBLE_EQ(e.probability_at_most(2.9), 0.75);
  EXPECT_DOUBLE_EQ(e.probability_at_most(3.0), 1.0);
  EXPECT_DOUBLE_EQ(e.probability_at_most(INFINITY), 1.0);
  EXPECT_DOUBLE_EQ(e.probability_at_most(-INFINITY), 0.0);
}

TEST(StatisticsEcdf, QuantileIsLeftContinuousInverseOnHandExample) {
  const Ecdf e = make_ecdf({3, 1, 2, 2});  // F jumps to 0.25 at 1, 0.75 at 2, 1 at 3
  EXPECT_EQ(e.quantile(0.0), 1.0);
  EXPECT_EQ(e.quantile(0.1), 1.0);
  EXPECT_EQ(e.quantile(0.25), 1.0);  // F(1) = 0.25 ≥ 0.25
  EXPECT_EQ(e.quantile(0.26), 2.0);
  EXPECT_EQ(e.quantile(0.5), 2.0);
  EXPECT_EQ(e.quantile(0.75), 2.0);
  EXPECT_EQ(e.quantile(0.76), 3.0);
  EXPECT_EQ(e.quantile(1.0), 3.0);
}

TEST(StatisticsEcdf, QuantileHitsExactOrderStatisticDespiteRounding) {
  std::vector<double> v;
  for (int i = 100; i >= 1; --i) v.push_back(i);
  const Ecdf e = make_ecdf(v);
  // In doubles 0.55·100 = 55.00000000000001: the 55th value, not the 56th.
  EXPECT_EQ(e.quantile(0.55), 55.0);
  EXPECT_EQ(e.quantile(0.07), 7.0);
  EXPECT_EQ(e.quantile(0.555), 56.0);
  // F(Q(p)) ≥ p for every p (no ties: equality up to 1/N).
  for (int i = 0; i <= 1000; ++i) {
    const double p = i / 1000.0;
    const double F = e.probability_at_most(e.quantile(p));
    EXPECT_GE(F, p - 1e-12);
    EXPECT_LT(F, p + 0.01 + 1e-12);
  }
}

TEST(StatisticsEcdf, RejectsNanEmptyAndBadProbability) {
  EXPECT_THROW(make_ecdf({}), Error);
  EXPECT_THROW(make_ecdf({1.0, NAN, 2.0}), Error);
  const Ecdf e = make_ecdf({1.0, 2.0});
  EXPECT_THROW(e.quantile(-0.01), Error);
  EXPECT_THROW(e.quantile(1.01), Error);
  EXPECT_THROW(e.quantile(NAN), Error);
  EXPECT_THROW(e.probability_at_most(NAN), Error);
  EXPECT_THROW(Ecdf{}.quantile(0.5), Error);
}

// ---------------------------------------------------------------------------------------
// Proportions

TEST(StatisticsProportion, ClopperPearsonMatchesPublishedValues) {
  // 0 of 10: upper = 1 − 0.025^(1/10) = 0.30849710781876083 (closed form for x = 0).
  Proportion p = clopper_pearson_interval(0, 10);
  EXPECT_EQ(p.successes, 0);
  EXPECT_EQ(p.trials, 10);
  EXPECT_EQ(p.estimate, 0.0);
  EXPECT_EQ(p.lower, 0.0);
  EXPECT_NEAR(p.upper, 1 - std::pow(0.025, 0.1), 1e-12);
  EXPECT_NEAR(p.upper, 0.3085, 5e-5);  // the often-quoted rounded value
  // 10 of 10: the mirror image.
  p = clopper_pearson_interval(10, 10);
  EXPECT_EQ(p.upper, 1.0);
  EXPECT_NEAR(p.lower, std::pow(0.025, 0.1), 1e-12);
  // 5 of 10: the often-quoted [0.1871, 0.8129]; the full digits below were found
  // independently by bisection on the binomial sums (as in the next test), in Python.
  p = clopper_pearson_interval(5, 10);
  EXPECT_EQ(p.estimate, 0.5);
  EXPECT_NEAR(p.lower, 0.18708602844739824, 1e-10);
  EXPECT_NEAR(p.upper, 0.8129139715526013, 1e-10);
  // 1 of 3000: lower = 1 − 0.975^(1/3000) (closed form for x = 1 lower bound, the
  // Beta(1, n) quantile); upper from (1 − p)^n + n p (1 − p)^(n−1) = 0.025 → 0.0018557999945.
  p = clopper_pearson_interval(1, 3000);
  EXPECT_NEAR(p.lower, 1 - std::pow(0.975, 1.0 / 3000), 1e-14);
  EXPECT_NEAR(p.upper, 0.001855799994491893, 1e-12);
}

TEST(StatisticsProportion, ClopperPearsonSolvesBinomialTailEquations) {
  // The exact interval is defined by P[Bin(n, lower) ≥ x] = a/2 and P[Bin(n, upper) ≤ x] = a/2.
  struct Case { long x, n; double confidence; };
  for (const Case c : {Case{1, 3000, 0.95}, Case{30, 3000, 0.95}, Case{150, 3000, 0.95}, Case{3, 17, 0.95},
                       Case{7, 40, 0.90}, Case{2999, 3000, 0.99}}) {
    SCOPED_TRACE(::testing::Message() << c.x << " of " << c.n << " at " << c.confidence);
    const Proportion p = clopper_pearson_interval(c.x, c.n, c.confidence);
    const double half_a = (1 - c.confidence) / 2;
    EXPECT_NEAR(1 - binomial_cdf(c.x - 1, c.n, p.lower), half_a, 1e-9);
    EXPECT_NEAR(binomial_cdf(c.x, c.n, p.upper), half_a, 1e-9);
    EXPECT_LT(p.lower, p.estimate);
    EXPECT_GT(p.upper, p.estimate);
  }
}

TEST(StatisticsProportion, WilsonEqualsClosedForm) {
  const double z = 1.959963984540054;  // Φ⁻¹(0.975)
  for (const auto& [x, n] : {std::pair<long, long>{5, 10}, {0, 10}, {1, 3000}, {150, 3000}, {10, 10}}) {
    SCOPED_TRACE(::testing::Message() << x << " of " << n);
    const double N = static_cast<double>(n), ph = x / N;
    const double centre = (ph + z * z / (2 * N)) / (1 + z * z / N);
    const double half = z / (1 + z * z / N) * std::sqrt(ph * (1 - ph) / N + z * z / (4 * N * N));
    const Proportion p = wilson_interval(x, n);
    EXPECT_EQ(p.estimate, ph);
    EXPECT_NEAR(p.lower, std::max(0.0, centre - half), 1e-13);
    EXPECT_NEAR(p.upper, std::min(1.0, centre + half), 1e-13);
  }
  // The often-quoted rounded 95 % Wilson intervals 5/10 → [0.2366, 0.7634] and
  // 0/10 → [0, 0.2775] (the closed form gives 0.236593, 0.763407, 0.277533).
  EXPECT_NEAR(wilson_interval(5, 10).lower, 0.2366, 5e-5);
  EXPECT_NEAR(wilson_interval(5, 10).upper, 0.7634, 5e-5);
  EXPECT_NEAR(wilson_interval(0, 10).upper, 0.2775, 5e-5);
  EXPECT_EQ(wilson_interval(0, 10).lower, 0.0);
  // 90 %: z = Φ⁻¹(0.95) = 1.6448536269514722, so the interval is narrower.
  EXPECT_LT(wilson_interval(5, 10, 0.90).upper, wilson_interval(5, 10).upper);
}

TEST(StatisticsProportion, RejectsBadArguments) {
  EXPECT_THROW(clopper_pearson_interval(0, 0), Error);
  EXPECT_THROW(clopper_pearson_interval(-1, 10), Error);
  EXPECT_THROW(clopper_pearson_interval(11, 10), Error);
  EXPECT_THROW(clopper_pearson_interval(5, 10, 1.0), Error);
  EXPECT_THROW(clopper_pearson_interval(5, 10, 0.0), Error);
  EXPECT_THROW(wilson_interval(5, 10, NAN), Error);
  EXPECT_THROW(wilson_interval(5, 0), Error);
}

// ---------------------------------------------------------------------------------------
// Sensitivity factors

TEST(StatisticsSensitivity, LinearModelRecoversPopulationCorrelations) {
  // y = a x1 + b x2 + c e with x1 ~ N(0, 2²), x2 ~ N(5, 3), e ~ N(0, 1) independent:
  //   Var y = a²·4 + b²·3 + c², ρ(x1, y) = a·2/σ_y, ρ(x2, y) = b·√3/σ_y.
  // a = −1.5, b = 2, c = 1.5: Var y = 9 + 12 + 2.25 = 23.25, ρ1 = −0.622171, ρ2 = 0.718421.
  // Jointly normal, so the sample ρ has standard error (1 − ρ²)/√N (Fisher); x4 is an
  // unrelated normal (ρ = 0, s.e. 1/√N) and x3 a Deterministic input (ρ ≡ 0).
  const long N = 20000;
  const double a = -1.5, b = 2.0, c = 1.5;
  Random rng(20240611);
  Eigen::MatrixXd inputs(N, 4), outputs(N, 2);
  for (long i = 0; i < N; ++i) {
    const double x1 = 2.0 * rng.normal(), x2 = 5.0 + std::sqrt(3.0) * rng.normal();
    const double y = a * x1 + b * x2 + c * rng.normal();
    inputs.row(i) << x1, x2, 0.1, rng.normal();
    outputs.row(i) << y, -y;
  }
  const double sy = std::sqrt(a * a * 4 + b * b * 3 + c * c);
  const double rho1 = a * 2 / sy, rho2 = b * std::sqrt(3.0) / sy;
  const double se1 = (1 - rho1 * rho1) / std::sqrt(double(N)), se2 = (1 - rho2 * rho2) / std::sqrt(double(N));
  const double se0 = 1 / std::sqrt(double(N));

  const Eigen::MatrixXd rho = correlation_matrix(inputs, outputs);
  ASSERT_EQ(rho.rows(), 4);
  ASSERT_EQ(rho.cols(), 2);
  EXPECT_NEAR(rho(0, 0), rho1, 3 * se1);
  EXPECT_NEAR(rho(1, 0), rho2, 3 * se2);
  EXPECT_EQ(rho(2, 0), 0.0);  // constant column: exactly 0, not NaN
  EXPECT_NEAR(rho(3, 0), 0.0, 3 * se0);
  for (int j = 0; j < 4; ++j) EXPECT_NEAR(rho(j, 1), -rho(j, 0), 1e-14);  // output −y flips the sign

  const Eigen::MatrixXd s = sensitivity_factors(inputs, outputs);
  EXPECT_NEAR(s(0, 0), -rho1, 3 * se1);
  EXPECT_NEAR(s(0, 1), -rho1, 3 * se1);
  EXPECT_NEAR(s(1, 1), rho2, 3 * se2);
  EXPECT_EQ(s(2, 0), 0.0);
  EXPECT_FALSE(s.hasNaN());
  EXPECT_GE(s.minCoeff(), 0.0);
}

TEST(StatisticsSensitivity, ExactRelationsAndConstantOutputs) {
  Eigen::MatrixXd x(5, 2), y(5, 3);
  x << 1, 7, 2, 7, 3, 7, 4, 7, 5, 7;  // second input Deterministic
  for (int i = 0; i < 5; ++i) y.row(i) << 1e6 + 3.0 * x(i, 0), -0.5 * x(i, 0), 0.3;  // third output constant
  const Eigen::MatrixXd rho = correlation_matrix(x, y);
  EXPECT_NEAR(rho(0, 0), 1.0, 1e-12);
  EXPECT_LE(rho(0, 0), 1.0);
  EXPECT_NEAR(rho(0, 1), -1.0, 1e-12);
  EXPECT_GE(rho(0, 1), -1.0);
  EXPECT_EQ(rho(0, 2), 0.0);
  EXPECT_EQ(rho(1, 0), 0.0);
  EXPECT_EQ(rho(1, 2), 0.0);
  // A hand value: x = (1, 2, 3), y = (1, 3, 2): dx = (−1, 0, 1), dy = (−1, 1, 0):
  // Σdx·dy = 1, Σdx² = 2, Σdy² = 2 → ρ = 0.5.
  Eigen::MatrixXd x3(3, 1), y3(3, 1);
  x3 << 1, 2, 3;
  y3 << 1, 3, 2;
  EXPECT_NEAR(correlation_matrix(x3, y3)(0, 0), 0.5, 1e-15);
}

TEST(StatisticsSensitivity, RejectsBadShapesAndNonFinite) {
  Eigen::MatrixXd x(3, 1), y(2, 1);
  x << 1, 2, 3;
  y << 1, 2;
  EXPECT_THROW(correlation_matrix(x, y), Error);
  Eigen::MatrixXd one(1, 1);
  one << 1;
  EXPECT_THROW(correlation_matrix(one, one), Error);
  Eigen::MatrixXd bad(3, 1);
  bad << 1, NAN, 3;
  EXPECT_THROW(correlation_matrix(x, bad), Error);
  bad << 1, INFINITY, 3;
  EXPECT_THROW(sensitivity_factors(bad, x), Error);
}

// ---------------------------------------------------------------------------------------
// Convergence (thesis Appendix D)

TEST(StatisticsConvergence, HandExample) {
  // Sorted all = 1..6: z = Q(0.15) = v_(1) = 1, Q(0.5) = v_(3) = 3, Q(0.9) = v_(6) = 6.
  // First 2 {5, 1}: F(1) = 1/2, F(3) = 1/2, F(6) = 1; first 4 {5, 1, 4, 2}: 1/4, 1/2, 1;
  // all 6: 1/6, 1/2, 1. Last change = |1/6 − 1/4| = 1/12.
  const ConvergenceTrace t = convergence_trace({5, 1, 4, 2, 3, 6}, 2, 0.1);
  EXPECT_EQ(t.n, (std::vector<long>{2, 4, 6}));
  EXPECT_EQ(t.response_levels, (std::array<double, 3>{1, 3, 6}));
  ASSERT_EQ(t.levels.size(), 3u);
  EXPECT_EQ(t.levels[0], (std::array<double, 3>{0.5, 0.5, 1.0}));
  EXPECT_EQ(t.levels[1], (std::array<double, 3>{0.25, 0.5, 1.0}));
  EXPECT_NEAR(t.levels[2][0], 1.0 / 6, 1e-15);
  EXPECT_NEAR(t.last_change, 1.0 / 12, 1e-15);
  EXPECT_TRUE(t.converged);
  // Quantiles of the first 2, sorted {1, 5}: v_(⌈0.3⌉) = 1, v_(1) = 1, v_(⌈1.8⌉) = 5.
  EXPECT_EQ(t.quantiles[0], (std::array<double, 3>{1, 1, 5}));
  EXPECT_FALSE(convergence_trace({5, 1, 4, 2, 3, 6}, 2, 0.05).converged);
  // N not a multiple of the step: the trace ends at N and steps back from it.
  EXPECT_EQ(convergence_trace({5, 1, 4, 2, 3, 6, 7}, 3).n, (std::vector<long>{1, 4, 7}));
  // Nothing to compare.
  const ConvergenceTrace single = convergence_trace({1, 2, 3}, 500);
  EXPECT_EQ(single.n, (std::vector<long>{3}));
  EXPECT_FALSE(single.converged);
  EXPECT_TRUE(std::isinf(single.last_change));
}

TEST(StatisticsConvergence, IidStreamConverges) {
  // With z fixed at all-N quantiles, F_N(z_k) − F_{N−500}(z_k) = (H − 500 p)/(N − 500) where
  // H ~ Hypergeometric(N, N p, 500): s.d. ≈ √(500 p(1−p))/(N − 500) ≤ 0.00057 at N = 20000,
  // so < 0.002 is a 3.5-s.d. margin on each of the three levels.
  Random rng(7);
  std::vector<double> v(20000);
  for (double& x : v) x = 10 + 3 * rng.normal();
  const ConvergenceTrace t = convergence_trace(v);
  ASSERT_EQ(t.n.size(), 40u);
  EXPECT_EQ(t.n.front(), 500);
  EXPECT_EQ(t.n.back(), 20000);
  EXPECT_TRUE(t.converged) << "last change " << t.last_change;
  EXPECT_LT(t.last_change, 0.002);
  // At N the measured probabilities are the levels themselves (pN is an integer, no ties).
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_DOUBLE_EQ(t.levels.back()[k], kConvergenceProbabilityLevels[k]);
    EXPECT_EQ(t.quantiles.back()[k], t.response_levels[k]);
  }
  // Normal quantiles 10 + 3·Φ⁻¹(p): Φ⁻¹(0.15) = −1.0364, Φ⁻¹(0.9) = 1.2816; s.e. of a
  // sample quantile √(p(1−p)/N)/φ(Φ⁻¹(p)) ≈ 0.011·3 and 0.012·3.
  EXPECT_NEAR(t.response_levels[0], 10 - 3 * 1.0364334, 3 * 0.034);
  EXPECT_NEAR(t.response_levels[1], 10, 3 * 0.027);
  EXPECT_NEAR(t.response_levels[2], 10 + 3 * 1.2815516, 3 * 0.037);
}

TEST(StatisticsConvergence, TrendingStreamDoesNotConverge) {
  // A drifting mean (e.g. a study whose trial order is not random): the first n trials
  // under-represent the late, high values. Pure trend v_i = i: z_3 = Q(0.9) = 18000 and
  // F_19500 − F_20000 = 18000/19500 − 0.9 = 0.0231.
  std::vector<double> trend(20000);
  for (std::size_t i = 0; i < trend.size(); ++i) trend[i] = static_cast<double>(i + 1);
  const ConvergenceTrace t = convergence_trace(trend);
  EXPECT_FALSE(t.converged);
  EXPECT_NEAR(t.last_change, 18000.0 / 19500 - 0.9, 1e-12);
  // The same drift buried in noise (3 s.d. over the run) is still caught.
  Random rng(11);
  std::vector<double> noisy(20000);
  for (std::size_t i = 0; i < noisy.size(); ++i) noisy[i] = rng.normal() + 3.0 * i / noisy.size();
  const ConvergenceTrace tn = convergence_trace(noisy);
  EXPECT_FALSE(tn.converged);
  EXPECT_GT(tn.last_change, 0.01);
}

TEST(StatisticsConvergence, ChangeAtThesisSampleSizeFollowsSamplingLaw) {
  // At the thesis's N = 3000 vs 2500 the change at level p has s.d.
  // √(500 p(1−p)·2500/2999)/2500: 0.002916, 0.004083, 0.002449 for p = 0.15, 0.5, 0.9.
  // The RMS over 400 iid streams must match (relative s.e. of an RMS ≈ 1/√800 = 3.5 %).
  const std::array<double, 3> expected{0.002916, 0.004083, 0.002449};
  std::array<double, 3> sum_sq{};
  Random rng(3000);
  const int streams = 400;
  for (int s = 0; s < streams; ++s) {
    std::vector<double> v(3000);
    for (double& x : v) x = rng.normal();
    const ConvergenceTrace t = convergence_trace(v);
    ASSERT_EQ(t.n.size(), 6u);
    for (std::size_t k = 0; k < 3; ++k) {
      const double d = t.levels[5][k] - t.levels[4][k];
      sum_sq[k] += d * d;
    }
  }
  for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(std::sqrt(sum_sq[k] / streams), expected[k], 0.14 * expected[k]);
}

TEST(StatisticsConvergence, RejectsBadArguments) {
  EXPECT_THROW(convergence_trace({}), Error);
  EXPECT_THROW(convergence_trace({1.0, NAN}), Error);
  EXPECT_THROW(convergence_trace({1.0, 2.0}, 0), Error);
  EXPECT_THROW(convergence_trace({1.0, 2.0}, 1, 0.0), Error);
}

}  // namespace
}  // namespace ahtsim::study
