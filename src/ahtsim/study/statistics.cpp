#include "ahtsim/study/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <boost/math/distributions/beta.hpp>
#include <boost/math/distributions/normal.hpp>
#include <fmt/format.h>

#include "ahtsim/error.h"

namespace ahtsim::study {
namespace {

void check_interval_arguments(const char* what, long successes, long trials, double confidence) {
  if (trials <= 0)
    throw Error(fmt::format("{}: trials = {}: must be at least 1", what, trials));
  if (successes < 0 || successes > trials)
    throw Error(fmt::format("{}: successes = {}: must lie in [0, trials = {}]", what, successes, trials));
  if (!(confidence > 0.0 && confidence < 1.0))
    throw Error(fmt::format("{}: confidence = {:g}: must lie strictly between 0 and 1", what, confidence));
}

void check_no_nan(const char* what, const std::vector<double>& values) {
  for (std::size_t i = 0; i < values.size(); ++i)
    if (std::isnan(values[i]))
      throw Error(fmt::format("{}: value [{}] is NaN (exclude failed trials before the statistics)", what, i));
}

// Column j of m is constant (every entry equal): its correlation is 0 by definition.
bool is_constant(const Eigen::MatrixXd& m, Eigen::Index j) {
  return m.col(j).maxCoeff() == m.col(j).minCoeff();
}

// Columns centred on their means, each scaled to unit Euclidean norm (zero if constant).
// Two passes, shifted by the first entry to limit cancellation for large offsets.
Eigen::MatrixXd normalized_deviations(const Eigen::MatrixXd& m) {
  Eigen::MatrixXd d(m.rows(), m.cols());
  for (Eigen::Index j = 0; j < m.cols(); ++j) {
    if (is_constant(m, j)) {
      d.col(j).setZero();
      continue;
    }
    Eigen::VectorXd c = m.col(j).array() - m(0, j);
    c.array() -= c.mean();
    const double norm = c.norm();
    d.col(j) = norm > 0 ? Eigen::VectorXd(c / norm) : Eigen::VectorXd::Zero(m.rows());
  }
  return d;
}

void check_finite_matrix(const char* name, const Eigen::MatrixXd& m) {
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      if (!std::isfinite(m(i, j)))
        throw Error(fmt::format("correlation_matrix: {}({}, {}) = {:g}: must be finite", name, i, j, m(i, j)));
}

}  // namespace

double Ecdf::probability_at_most(double x) const {
  if (sorted.empty()) throw Error("Ecdf::probability_at_most: empty sample");
  if (std::isnan(x)) throw Error("Ecdf::probability_at_most: x is NaN");
  const auto count = std::upper_bound(sorted.begin(), sorted.end(), x) - sorted.begin();
  return static_cast<double>(count) / static_cast<double>(sorted.size());
}

double Ecdf::quantile(double p) const {
  if (sorted.empty()) throw Error("Ecdf::quantile: empty sample");
  if (!(p >= 0.0 && p <= 1.0)) throw Error(fmt::format("Ecdf::quantile: p = {:g}: must lie in [0, 1]", p));
  const double n = static_cast<double>(sorted.size());
  // v_(⌈pN⌉), 1-based. p·N is snapped to the nearest integer when within a few ulps of one:
  // in doubles 0.55·100 = 55.00000000000001, whose ceiling would pick v_(56) instead of v_(55).
  double k = p * n;
  const double nearest = std::round(k);
  if (std::abs(k - nearest) <= 8 * std::numeric_limits<double>::epsilon() * std::max(1.0, k)) k = nearest;
  const auto index = static_cast<std::size_t>(std::max(1.0, std::ceil(k))) - 1;
  return sorted[std::min(index, sorted.size() - 1)];
}

Ecdf make_ecdf(std::vector<double> values) {
  if (values.empty()) throw Error("make_ecdf: empty sample");
  check_no_nan("make_ecdf", values);
  std::sort(values.begin(), values.end());
  return Ecdf{std::move(values)};
}

Proportion clopper_pearson_interval(long successes, long trials, double confidence) {
  check_interval_arguments("clopper_pearson_interval", successes, trials, confidence);
  const double a = 1.0 - confidence;
  const double x = static_cast<double>(successes), n = static_cast<double>(trials);
  Proportion r;
  r.successes = successes;
  r.trials = trials;
  r.estimate = x / n;
  r.lower = successes == 0 ? 0.0 : boost::math::quantile(boost::math::beta_distribution<>(x, n - x + 1), a / 2);
  r.upper = successes == trials ? 1.0
                                : boost::math::quantile(boost::math::beta_distribution<>(x + 1, n - x), 1 - a / 2);
  return r;
}

Proportion wilson_interval(long successes, long trials, double confidence) {
  check_interval_arguments("wilson_interval", successes, trials, confidence);
  const double a = 1.0 - confidence;
  const double z = boost::math::quantile(boost::math::complement(boost::math::normal_distribution<>(), a / 2));
  const double n = static_cast<double>(trials), p = static_cast<double>(successes) / n;
  const double z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z / (1 + z2 / n) * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n));
  Proportion r;
  r.successes = successes;
  r.trials = trials;
  r.estimate = p;
  r.lower = std::max(0.0, centre - half);
  r.upper = std::min(1.0, centre + half);
  return r;
}

Eigen::MatrixXd correlation_matrix(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& outputs) {
  if (inputs.rows() != outputs.rows())
    throw Error(fmt::format("correlation_matrix: {} input rows but {} output rows: one row per trial",
                            inputs.rows(), outputs.rows()));
  if (inputs.rows() < 2)
    throw Error(fmt::format("correlation_matrix: {} trials: need at least 2", inputs.rows()));
  check_finite_matrix("inputs", inputs);
  check_finite_matrix("outputs", outputs);
  const Eigen::MatrixXd dx = normalized_deviations(inputs);
  const Eigen::MatrixXd dy = normalized_deviations(outputs);
  Eigen::MatrixXd rho = dx.transpose() * dy;
  // Rounding can leave |ρ| a few ulps above 1 for exactly collinear columns.
  return rho.cwiseMax(-1.0).cwiseMin(1.0);
}

Eigen::MatrixXd sensitivity_factors(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& outputs) {
  return correlation_matrix(inputs, outputs).cwiseAbs();
}

ConvergenceTrace convergence_trace(const std::vector<double>& values, long step, double tolerance) {
  if (values.empty()) throw Error("convergence_trace: empty sample");
  if (step < 1) throw Error(fmt::format("convergence_trace: step = {}: must be at least 1", step));
  if (!(tolerance > 0.0)) throw Error(fmt::format("convergence_trace: tolerance = {:g}: must be positive", tolerance));
  check_no_nan("convergence_trace", values);

  const long N = static_cast<long>(values.size());
  ConvergenceTrace trace;
  for (long n = N; n >= 1; n -= step) trace.n.push_back(n);
  std::reverse(trace.n.begin(), trace.n.end());

  const Ecdf all = make_ecdf(values);
  for (std::size_t k = 0; k < 3; ++k) trace.response_levels[k] = all.quantile(kConvergenceProbabilityLevels[k]);

  for (long n : trace.n) {
    std::array<double, 3> level{}, q{};
    const Ecdf first = make_ecdf(std::vector<double>(values.begin(), values.begin() + n));
    for (std::size_t k = 0; k < 3; ++k) {
      level[k] = first.probability_at_most(trace.response_levels[k]);
      q[k] = first.quantile(kConvergenceProbabilityLevels[k]);
    }
    trace.levels.push_back(level);
    trace.quantiles.push_back(q);
  }

  if (trace.n.size() < 2) {
    trace.last_change = std::numeric_limits<double>::infinity();
    trace.converged = false;
    return trace;
  }
  const auto& last = trace.levels.back();
  const auto& previous = trace.levels[trace.levels.size() - 2];
  double change = 0;
  for (std::size_t k = 0; k < 3; ++k) change = std::max(change, std::abs(last[k] - previous[k]));
  trace.last_change = change;
  trace.converged = change < tolerance;
  return trace;
}

}  // namespace ahtsim::study
