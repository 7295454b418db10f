#pragma once
// Monte Carlo statistics of a probabilistic study (SPEC §7, §8; thesis §2.4.4, §6.3,
// Fig. 6.11, Appendix D). Pure functions on the per-trial outputs of the trials that
// succeeded (failed or kinetically filtered trials are removed by the caller).
//
// Empirical CDF of values v_1..v_N (sorted ascending v_(1) ≤ … ≤ v_(N)):
//     F_N(x) = #{i : v_i ≤ x} / N
//     Q_N(p) = inf{x : F_N(x) ≥ p} = v_(⌈pN⌉) for 0 < p ≤ 1, Q_N(0) = v_(1)
// (the left-continuous inverse, Hyndman & Fan 1996 "type 1": no interpolation, so that
// F_N(Q_N(p)) ≥ p always holds and Q_N returns a value that was actually observed).
//
// Proportion x successes in n trials, p̂ = x/n, confidence 1 − a:
//   Clopper & Pearson (1934), exact: with B(q; α, β) the Beta(α, β) quantile
//     lower = B(a/2; x, n − x + 1)   (0 when x = 0)
//     upper = B(1 − a/2; x + 1, n − x) (1 when x = n)
//   equivalently P[Bin(n, lower) ≥ x] = a/2 and P[Bin(n, upper) ≤ x] = a/2.
//   Wilson (1927) score interval, z = Φ⁻¹(1 − a/2):
//     centre = (p̂ + z²/(2n)) / (1 + z²/n)
//     half   = z/(1 + z²/n) · sqrt(p̂(1 − p̂)/n + z²/(4n²))
//   The Beta and normal quantiles come from Boost.Math (Debian: libboost-dev, headers only).
//
// Sensitivity factors (thesis §6.3, Fig. 6.11; Haldar & Mahadevan 2000; Saltelli et al.
// 2004): the absolute Pearson correlation between each sampled input and each output,
//     ρ_jk = Σ_i (x_ij − x̄_j)(y_ik − ȳ_k) / sqrt(Σ_i (x_ij − x̄_j)² · Σ_i (y_ik − ȳ_k)²),
// with ρ = 0 by definition when either column is constant (a Deterministic variable).
//
// Convergence (thesis Appendix D, SPEC §8): "Convergence was assessed by discretising the
// CDF for each performance metric into twenty even probability levels, and measuring the
// probability for the third, tenth, and eighteenth probability levels. For 3000 simulation
// trials, the probability estimated at each level had converged to within 0.002 of the
// probability that was measured for 2500 simulation trials." The compared quantity is a
// probability, so the tolerance is absolute on the CDF scale. Here the three response
// levels are fixed once as the quantiles of all N trials, z_k = Q_N(p_k) with
// p_k = 3/20, 10/20, 18/20, and the probability F_n(z_k) is measured with the first n
// trials (trial order) for n = …, N − 2·step, N − step, N; converged when
// |F_N(z_k) − F_{N−step}(z_k)| < tolerance for k = 1, 2, 3. The thesis text does not say
// which sample fixes z_k (Fig. D.1 exists only as a caption in the text available here);
// fixing them from all N trials is this library's choice.
#include <array>
#include <vector>

#include <Eigen/Core>

namespace ahtsim::study {

/// Empirical CDF of a sample: the values sorted ascending (never empty, no NaN).
struct Ecdf {
  std::vector<double> sorted;

  /// F_N(x) = fraction of values ≤ x. Throws ahtsim::Error on NaN x.
  double probability_at_most(double x) const;
  /// Q_N(p) = smallest value v with F_N(v) ≥ p, for p in [0, 1]; Q_N(0) is the minimum.
  /// Throws ahtsim::Error for p outside [0, 1] or NaN.
  double quantile(double p) const;
};

/// Sorts the values. Throws ahtsim::Error if empty or if any value is NaN (the caller
/// excludes failed trials; a NaN here is a bug to report, not data). ±∞ are kept.
Ecdf make_ecdf(std::vector<double> values);

/// A binomial proportion with a two-sided confidence interval [lower, upper].
struct Proportion {
  long successes = 0;
  long trials = 0;
  double estimate = 0;  ///< successes / trials
  double lower = 0;
  double upper = 0;
};

/// Clopper–Pearson (exact) interval. Throws ahtsim::Error unless 0 ≤ successes ≤ trials,
/// trials > 0 and 0 < confidence < 1.
Proportion clopper_pearson_interval(long successes, long trials, double confidence = 0.95);

/// Wilson score interval, same checks as clopper_pearson_interval.
Proportion wilson_interval(long successes, long trials, double confidence = 0.95);

/// Signed Pearson correlations: element (j, k) is ρ between inputs column j and outputs
/// column k (result is inputs.cols() × outputs.cols()); 0 where either column is
/// constant. Rows are trials. Throws ahtsim::Error if the row counts differ, there are
/// fewer than 2 rows, or any entry is not finite.
Eigen::MatrixXd correlation_matrix(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& outputs);

/// Sensitivity factors |ρ| (thesis Fig. 6.11): the absolute value of correlation_matrix.
Eigen::MatrixXd sensitivity_factors(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& outputs);

/// The probability levels the thesis follows (Appendix D): the 3rd, 10th and 18th of 20.
inline constexpr std::array<double, 3> kConvergenceProbabilityLevels{3.0 / 20, 10.0 / 20, 18.0 / 20};

/// Convergence trace of the Monte Carlo CDF (thesis Appendix D; see the header comment).
struct ConvergenceTrace {
  /// Sample sizes, ascending: N − j·step for j = 0, 1, … while ≥ 1 (ends at N).
  std::vector<long> n;
  /// levels[i][k] = F_{n[i]}(response_levels[k]): the probability measured at the k-th
  /// followed level with the first n[i] trials (what the criterion compares).
  std::vector<std::array<double, 3>> levels;
  /// quantiles[i][k] = Q_{n[i]}(p_k): the value at the k-th probability level with the
  /// first n[i] trials (for plots; not used by the criterion).
  std::vector<std::array<double, 3>> quantiles;
  /// z_k = Q_N(p_k), p_k = kConvergenceProbabilityLevels[k], from all N trials.
  std::array<double, 3> response_levels{};
  /// max_k |F_N(z_k) − F_{N−step}(z_k)| (absolute, probability scale); +∞ when N ≤ step.
  double last_change = 0;
  /// last_change < tolerance; false when N ≤ step (nothing to compare).
  bool converged = false;
};

/// Throws ahtsim::Error on an empty sample, a NaN value, step < 1 or tolerance ≤ 0.
ConvergenceTrace convergence_trace(const std::vector<double>& values_in_trial_order, long step = 500,
                                   double tolerance = 0.002);

}  // namespace ahtsim::study
