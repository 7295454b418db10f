// Rare-event estimates through OpenTURNS (study/rare_event.h) against closed forms: a linear
// limit state of independent Gaussians, g = c + Σ a_i X_i, has P(g > 0) = Φ(−β) with
// β = −(c + Σ a_i μ_i) / sqrt(Σ a_i² σ_i²) exactly, FORM's design point is exact there, and a
// lognormal threshold P(X > t) = Φ(−(ln t − μ_ln)/σ_ln) checks the SPEC §8 lognormal convention.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include <boost/math/distributions/normal.hpp>
#include <gtest/gtest.h>

#include "ahtsim/error.h"
#include "ahtsim/study/rare_event.h"

namespace ahtsim::study {
namespace {

double normal_tail(double beta) { return boost::math::cdf(boost::math::complement(boost::math::normal_distribution<double>(), beta)); }

Distribution normal(double mean, double sd) {
  Distribution d;
  d.kind = DistributionKind::kNormal;
  d.mean = mean;
  d.sd = sd;
  return d;
}

// g = 6 + 1.5 X0 − 2 X2 with X0 ~ N(1, 2), X1 = 7 (deterministic, ignored), X2 ~ N(−0.5, 0.5)
//   mean 6 + 1.5 + 1 = 8.5 ... shifted below by the constant so β = 3.
struct Linear {
  std::vector<Distribution> variables;
  double c = 0;
  long largest_batch = 0;
  Linear() {
    Distribution fixed;
    fixed.kind = DistributionKind::kDeterministic;
    fixed.mean = 7.0;
    variables = {normal(1.0, 2.0), fixed, normal(-0.5, 0.5)};
    c = -(1.5 * 1.0 - 2.0 * -0.5) - 3.0 * sd();  // mean of g = −3 sd: β = 3
  }
  double sd() const { return std::hypot(1.5 * 2.0, 2.0 * 0.5); }
  double beta() const { return 3.0; }
  BatchLimitState g() {
    return [this](const std::vector<std::vector<double>>& points) {
      largest_batch = std::max<long>(largest_batch, static_cast<long>(points.size()));
      std::vector<double> out;
      for (const auto& x : points) {
        EXPECT_EQ(x[1], 7.0);  // the deterministic variable is held at its value
        out.push_back(c + 1.5 * x[0] - 2.0 * x[2]);
      }
      return out;
    };
  }
};

RareEventOptions options(RareEventMethod method, long simulations) {
  RareEventOptions o;
  o.method = method;
  o.simulations = simulations;
  o.seed = 20130613;
  return o;
}

TEST(RareEvent, SamplingMethodsCoverTheClosedFormWithinTheirInterval) {
  const double exact = normal_tail(3.0);  // 1.35e-3
  for (RareEventMethod m : {RareEventMethod::kCrude, RareEventMethod::kLhs, RareEventMethod::kSobolSequence}) {
    Linear lin;
    // At 99.9 % (not the default 95 %) so that the test fails by chance once in a thousand runs.
    RareEventOptions o = options(m, 40000);
    o.confidence = 0.999;
    const RareEventResult r = estimate_probability(lin.variables, lin.g(), o);
    SCOPED_TRACE(to_string(m));
    ASSERT_TRUE(r.lower && r.upper);
    EXPECT_LE(*r.lower, exact);
    EXPECT_GE(*r.upper, exact);
    EXPECT_GT(r.probability, 0.0);
    EXPECT_EQ(r.simulations, 40000);
    EXPECT_EQ(lin.largest_batch, 64);  // OpenTURNS hands over whole blocks
  }
}

TEST(RareEvent, CrudeIsReproducibleBySeed) {
  Linear a, b;
  const RareEventResult ra = estimate_probability(a.variables, a.g(), options(RareEventMethod::kCrude, 5000));
  const RareEventResult rb = estimate_probability(b.variables, b.g(), options(RareEventMethod::kCrude, 5000));
  EXPECT_EQ(ra.events, rb.events);
  EXPECT_EQ(ra.probability, rb.probability);
  RareEventOptions other = options(RareEventMethod::kCrude, 5000);
  other.seed = 1;
  Linear c;
  EXPECT_NE(estimate_probability(c.variables, c.g(), other).probability, ra.probability);
}

TEST(RareEvent, FormAndSormGiveTheExactReliabilityIndexAndDesignPoint) {
  for (const bool cobyla : {false, true})
  for (RareEventMethod m : {RareEventMethod::kForm, RareEventMethod::kSorm}) {
    Linear lin;
    RareEventOptions o = options(m, 1);
    o.design_point_search_cobyla = cobyla;
    const RareEventResult r = estimate_probability(lin.variables, lin.g(), o);
    SCOPED_TRACE(to_string(m) + (cobyla ? " cobyla" : " abdo-rackwitz"));
    ASSERT_TRUE(r.reliability_index);
    EXPECT_NEAR(*r.reliability_index, 3.0, 1e-4);
    EXPECT_NEAR(r.probability, normal_tail(3.0), 1e-3 * normal_tail(3.0));
    EXPECT_FALSE(r.lower);
    // The design point u* = β α, α = ∇g/|∇g| in standard space: x_i = μ_i + σ_i β a_i σ_i / sd.
    ASSERT_EQ(r.design_point.size(), 3u);
    EXPECT_NEAR(r.design_point[0], 1.0 + 2.0 * 3.0 * (1.5 * 2.0) / lin.sd(), 1e-3);
    EXPECT_EQ(r.design_point[1], 7.0);
    EXPECT_NEAR(r.design_point[2], -0.5 + 0.5 * 3.0 * (-2.0 * 0.5) / lin.sd(), 1e-3);
    // Importance factors α_i²: 9/10 and 1/10, none for the deterministic variable.
    EXPECT_NEAR(r.importance_factors[0], 9.0 / 10.0, 1e-3);
    EXPECT_EQ(r.importance_factors[1], 0.0);
    EXPECT_NEAR(r.importance_factors[2], 1.0 / 10.0, 1e-3);
  }
}

// A two-sided event |X0 − 1| / 2 > 3 (X0 ~ N(1, 2)) has two design points, u0 = ±3, and no
// gradient at the mean: the search goes to the one on the side of its start (β = 3 both).
TEST(RareEvent, DesignPointSearchStartsWhereTheOptionsSay) {
  Linear lin;
  const BatchLimitState g = [](const std::vector<std::vector<double>>& points) {
    std::vector<double> out;
    for (const auto& x : points) out.push_back(std::abs(x[0] - 1.0) / 2.0 - 3.0);
    return out;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const double side : {1.0, -1.0})
  for (RareEventMethod m : {RareEventMethod::kForm, RareEventMethod::kSorm}) {
    RareEventOptions o = options(m, 1);
    o.design_point_start = {1.0 + side * 2.0 * 1.5, 7.0, nan};  // u0 = ±1.5; X2 at its mean
    const RareEventResult r = estimate_probability(lin.variables, g, o);
    SCOPED_TRACE(to_string(m) + (side > 0 ? " +" : " -"));
    ASSERT_TRUE(r.reliability_index);
    if (m == RareEventMethod::kForm) EXPECT_NEAR(*r.reliability_index, 3.0, 1e-4);
    ASSERT_EQ(r.design_point.size(), 3u);
    EXPECT_NEAR(r.design_point[0], 1.0 + side * 6.0, 1e-3);
    EXPECT_NEAR(r.design_point[2], -0.5, 1e-6);
  }
  RareEventOptions o = options(RareEventMethod::kForm, 1);
  o.design_point_start = {1.0, 7.0};  // one value short
  EXPECT_THROW(estimate_probability(lin.variables, g, o), Error);
  Distribution u;
  u.kind = DistributionKind::kUniform;
  u.lower = 0.0;
  u.upper = 1.0;
  o.design_point_start = {1.0, 2.0};  // 2 lies outside U(0, 1)
  EXPECT_THROW(estimate_probability({lin.variables[0], u}, g, o), Error);
}

TEST(RareEvent, ImportanceSamplingAndAdaptiveMethodsReachTheClosedForm) {
  const double exact = normal_tail(4.5);  // 3.4e-6: beyond crude Monte Carlo of this budget
  Linear shifted;
  shifted.c -= 1.5 * shifted.sd();  // β = 4.5
  {
    const RareEventResult r = estimate_probability(shifted.variables, shifted.g(), options(RareEventMethod::kImportance, 4000));
    ASSERT_TRUE(r.lower && r.upper);
    EXPECT_LE(*r.lower, exact);
    EXPECT_GE(*r.upper, exact);
    EXPECT_NEAR(*r.reliability_index, 4.5, 1e-4);
  }
  for (RareEventMethod m : {RareEventMethod::kSubset, RareEventMethod::kNais}) {
    SCOPED_TRACE(to_string(m));
    const RareEventResult r = estimate_probability(shifted.variables, shifted.g(), options(m, 4000));
    ASSERT_TRUE(r.coefficient_of_variation);
    EXPECT_GT(*r.coefficient_of_variation, 0.0);
    EXPECT_LT(*r.coefficient_of_variation, 0.5);
    // Within three coefficients of variation of the estimate.
    EXPECT_NEAR(r.probability, exact, 3.0 * *r.coefficient_of_variation * r.probability);
  }
  // Subset simulation with wider MCMC proposals (U(−1.5, 1.5) per standard coordinate, not
  // OpenTURNS's U(−1, 1)): other chains from the same seed, the same closed form.
  RareEventOptions o = options(RareEventMethod::kSubset, 4000);
  const RareEventResult usual = estimate_probability(shifted.variables, shifted.g(), o);
  o.proposal_range = 3.0;
  const RareEventResult wide = estimate_probability(shifted.variables, shifted.g(), o);
  EXPECT_NE(wide.probability, usual.probability);
  EXPECT_NEAR(wide.probability, exact, 3.0 * *wide.coefficient_of_variation * wide.probability);
}

// Subset simulation's spread over seeds against its own CoV, at β = 4.5 (five levels of 1000
// points, OpenTURNS's defaults): over 100 seeds the estimates average the closed form (no bias
// beyond three standard errors of their mean), but they spread about twice as wide as the CoV
// each run reports (which leaves out the correlation between levels), and skewed: most runs lie
// below the exact value, a few far above (docs/rare-events.md, the newborn's α).
TEST(RareEvent, SubsetIsUnbiasedButSpreadsWiderThanItsCov) {
  const double exact = normal_tail(4.5);
  Linear shifted;
  shifted.c -= 1.5 * shifted.sd();
  std::vector<double> ratios;
  double cov = 0;
  for (uint64_t seed = 1; seed <= 100; ++seed) {
    RareEventOptions o = options(RareEventMethod::kSubset, 1000);
    o.seed = seed;
    const RareEventResult r = estimate_probability(shifted.variables, shifted.g(), o);
    ratios.push_back(r.probability / exact);
    cov += *r.coefficient_of_variation / 100;
  }
  double mean = 0, var = 0;
  for (double x : ratios) mean += x / 100;
  for (double x : ratios) var += (x - mean) * (x - mean) / 99;
  const double sd = std::sqrt(var);
  std::sort(ratios.begin(), ratios.end());
  const double median = (ratios[49] + ratios[50]) / 2;
  std::printf("subset at beta 4.5, 100 seeds of 1000 points per level: mean/exact %.3f (se %.3f), median %.3f, sd %.3f, mean CoV %.3f\n",
              mean, sd / 10, median, sd, cov);
  EXPECT_NEAR(mean, 1.0, 3.0 * sd / 10);
  EXPECT_GT(sd, 1.5 * cov);
  EXPECT_LT(median, mean);
}

// The level limit of subset simulation: at β = 4.5 (P = 3.4e-6) three levels of p0 = 0.1 cannot
// reach g = 0, so the result is the bound P(g > γ_3) ≈ 1e-3 with γ_3 < 0 (which must hold the
// exact probability); at β = 3 (P = 1.35e-3) the same limit is enough and the estimate is the
// closed form's within three coefficients of variation, as without a limit.
TEST(RareEvent, SubsetLevelLimitGivesABoundOrTheEstimate) {
  Linear shifted;
  shifted.c -= 1.5 * shifted.sd();  // β = 4.5
  RareEventOptions o = options(RareEventMethod::kSubset, 1000);
  o.max_levels = 3;
  const RareEventResult bound = estimate_probability(shifted.variables, shifted.g(), o);
  ASSERT_TRUE(bound.upper_bound);
  EXPECT_EQ(bound.probability, 0.0);
  ASSERT_EQ(bound.level_thresholds.size(), 3u);
  EXPECT_LT(bound.level_thresholds.back(), 0.0);
  EXPECT_LT(bound.level_thresholds[0], bound.level_thresholds[1]);  // the levels climb towards g = 0
  EXPECT_LT(bound.level_thresholds[1], bound.level_thresholds[2]);
  EXPECT_NEAR(*bound.upper_bound, 1e-3, 0.2e-3);
  EXPECT_GT(*bound.upper_bound, normal_tail(4.5));
  // P(g > γ_3) of the closed form: g ~ N(−4.5 sd, sd), so P(g > γ) = Φ(−(γ/sd + 4.5)).
  const double exact_at_level = normal_tail(bound.level_thresholds.back() / shifted.sd() + 4.5);
  EXPECT_NEAR(*bound.upper_bound, exact_at_level, 3.0 * *bound.coefficient_of_variation * *bound.upper_bound);
  EXPECT_EQ(bound.simulations, 3 * 1024);  // three levels of 16 blocks of 64
  EXPECT_NE(bound.error_measure.find("bound"), std::string::npos);

  Linear lin;  // β = 3
  const RareEventResult r = estimate_probability(lin.variables, lin.g(), o);
  EXPECT_FALSE(r.upper_bound);
  EXPECT_EQ(r.level_thresholds.back(), 0.0);
  ASSERT_TRUE(r.coefficient_of_variation);
  EXPECT_NEAR(r.probability, normal_tail(3.0), 3.0 * *r.coefficient_of_variation * r.probability);
  o.max_levels = 1;
  EXPECT_THROW(estimate_probability(lin.variables, lin.g(), o), Error);
}

TEST(RareEvent, LognormalByItsOwnMeanAndSdFollowsSpecSection8) {
  Distribution d;
  d.kind = DistributionKind::kLogNormal;
  d.mean = 2.0;
  d.sd = 0.5;
  const LogNormalParameters p = lognormal_parameters(2.0, 0.5);
  const double t = 4.0;
  BatchLimitState g = [t](const std::vector<std::vector<double>>& points) {
    std::vector<double> out;
    for (const auto& x : points) out.push_back(x[0] - t);
    return out;
  };
  const RareEventResult r = estimate_probability({d}, g, options(RareEventMethod::kForm, 1));
  EXPECT_NEAR(*r.reliability_index, (std::log(t) - p.mu_ln) / p.sigma_ln, 1e-4);
  EXPECT_NEAR(r.design_point[0], t, 1e-4);
}

TEST(RareEvent, BadOptionsAndNamesAreRefused) {
  Linear lin;
  RareEventOptions o = options(RareEventMethod::kCrude, 0);
  EXPECT_THROW(estimate_probability(lin.variables, lin.g(), o), Error);
  try {
    rare_event_method_from_string("montecarlo", "s.toml: method");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("s.toml: method: method \"montecarlo\" is not one of crude, lhs"), std::string::npos) << e.what();
  }
  EXPECT_EQ(rare_event_method_from_string("sobol-sequence", "x"), RareEventMethod::kSobolSequence);
}

}  // namespace
}  // namespace ahtsim::study
