#pragma once
// Distributions of the random variables of a study (SPEC §8; the thesis used NESSUS):
//   Normal(μ, σ); LogNormal by the MEAN μ AND STANDARD DEVIATION σ OF THE VARIABLE ITSELF
//   (NESSUS convention: σ_ln² = ln(1 + σ²/μ²), μ_ln = ln μ − σ_ln²/2); Uniform(lower, upper);
//   Deterministic(value).
// A sample is the inverse CDF of a uniform u ∈ (0, 1) (Boost.Math quantiles), so it depends
// only on u, whatever the platform's <random> distributions do.
#include <string>

namespace ahtsim::study {

enum class DistributionKind { kNormal, kLogNormal, kUniform, kDeterministic };

struct Distribution {
  DistributionKind kind = DistributionKind::kDeterministic;
  double mean = 0.0;  ///< Normal, LogNormal: of the variable; Deterministic: the value
  double sd = 0.0;    ///< Normal, LogNormal: of the variable
  double lower = 0.0; ///< Uniform
  double upper = 0.0; ///< Uniform
  /// Throws ahtsim::Error "what: ..." for σ < 0, lower > upper, LogNormal μ ≤ 0, non-finite.
  void validate(const std::string& what) const;
};

std::string to_string(DistributionKind kind);
/// "normal", "lognormal", "uniform", "deterministic"; throws for anything else.
DistributionKind distribution_kind_from_string(const std::string& text, const std::string& what);

/// Whether `d` spreads its values (not deterministic, not of zero width): the variables an
/// OpenTURNS algorithm samples (study/rare_event.h, study/sobol_indices.h).
bool is_random(const Distribution& d);

/// The inverse CDF at u ∈ (0, 1).
double sample(const Distribution& d, double u);

/// Parameters of the underlying normal of a LogNormal given by its own mean and sd.
struct LogNormalParameters {
  double mu_ln, sigma_ln;
};
LogNormalParameters lognormal_parameters(double mean, double sd);

}  // namespace ahtsim::study
