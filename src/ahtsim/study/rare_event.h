#pragma once
// Probability of a rare event {g(X) > 0} of a study's random variables X (SPEC §8, beyond the
// thesis's crude Monte Carlo), by the algorithms of OpenTURNS (Debian libopenturns-dev 1.20;
// nothing here re-implements them): crude Monte Carlo, Latin hypercube and Sobol'-sequence
// (quasi-Monte Carlo) sampling, subset simulation (Au & Beck 2001), FORM and SORM (Hasofer &
// Lind 1974; Breitung 1984), importance sampling around the FORM design point
// (PostAnalyticalImportanceSampling) and non-parametric adaptive importance sampling
// (NAIS, Morio 2011).
//
// The variables are the study's marginals (study/distribution.h), independent, as an
// OpenTURNS ComposedDistribution: Normal(μ, σ), LogNormal by the variable's own mean and sd
// (LogNormalMuSigma, the NESSUS convention of SPEC §8), Uniform(lower, upper). Deterministic
// variables (and zero-sd or zero-width ones) are held at their value and are not random for
// OpenTURNS. The limit state g is evaluated in batches (each batch one call, run by the caller
// on its threads); points are in the physical space, one value per study variable.
//
// Each method's error measure, as OpenTURNS gives it:
//   crude          Clopper–Pearson 95 % interval of k events in N (study/statistics.h)
//   lhs, sobol-sequence, importance
//                  OpenTURNS's 95 % interval p̂ ± z·σ̂ (ProbabilitySimulationResult; for
//                  LHS and the Sobol' sequence the Monte Carlo variance formula, an upper
//                  bound on their actual variance), clipped to [0, 1]
//   subset, nais   the coefficient of variation of the estimate (SubsetSamplingResult,
//                  NAISResult), no interval
//   form, sorm     none: an approximation (β from the design point; SORM by Breitung's
//                  formula), exact for a linear g of Gaussian variables (FORM)
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ahtsim/study/distribution.h"

namespace ahtsim::study {

enum class RareEventMethod { kCrude, kLhs, kSobolSequence, kSubset, kForm, kSorm, kImportance, kNais };
/// "crude", "lhs", "sobol-sequence", "subset", "form", "sorm", "importance", "nais".
std::string to_string(RareEventMethod method);
/// Throws ahtsim::Error "what: method "x" is not one of ..." for anything else.
RareEventMethod rare_event_method_from_string(const std::string& text, const std::string& what);

/// g at a batch of points (physical space, one value per variable of the study); the event is
/// g > 0. Must return one finite value per point.
using BatchLimitState = std::function<std::vector<double>(const std::vector<std::vector<double>>& points)>;

struct RareEventOptions {
  RareEventMethod method = RareEventMethod::kCrude;
  /// Sampling methods: the number of evaluations (crude, lhs, sobol-sequence, importance);
  /// subset and nais: the sample size of each level. Unused by form and sorm.
  long simulations = 3000;
  /// Points handed to the limit state in one call (its threads share a batch).
  long batch_size = 64;
  uint64_t seed = 0;  ///< seeds OpenTURNS's RandomGenerator (one run = one seed)
  /// FORM, SORM, importance: the finite-difference step of each variable's gradient and
  /// Hessian, as a fraction of the variable's standard deviation.
  double gradient_step_sd = 0.1;
  /// FORM, SORM, importance: the design-point search, OpenTURNS's AbdoRackwitz (gradient-based;
  /// each gradient one batch of 2d evaluations, so it runs on the threads) or Cobyla
  /// (derivative-free, one evaluation at a time), and its limit on evaluations.
  bool design_point_search_cobyla = false;
  long max_design_point_evaluations = 2000;
  /// FORM, SORM, importance: where the design-point search starts, in the physical space, one
  /// value per variable (NaN: that variable's mean); empty: every variable at its mean
  /// (OpenTURNS's usual start). A search that stalls from the mean on a non-smooth g can be
  /// started at a point known to lie in or near the event, such as a crude trial's.
  std::vector<double> design_point_start;
  /// subset: conditional probability of each level (OpenTURNS's default 0.1); nais: the
  /// quantile level ρ of its adaptive levels (OpenTURNS's default 0.1).
  double level_probability = 0.1;
  /// subset: the most levels it runs (samples of `simulations` points, the first by crude
  /// Monte Carlo, each further one by MCMC from the last level's seeds), at least 2; 0 = until
  /// a level reaches g = 0 (OpenTURNS's own limit only). Reaching the limit with every level's
  /// threshold below 0 gives a bound, not an estimate (RareEventResult::upper_bound).
  long max_levels = 0;
  /// subset: the width of the uniform proposal of each standard coordinate in OpenTURNS's
  /// modified Metropolis chains (a move of U(−w/2, w/2)); unset: OpenTURNS's default
  /// (ResourceMap SubsetSampling-DefaultProposalRange, 2 in 1.20).
  std::optional<double> proposal_range;
  double confidence = 0.95;
};

struct RareEventResult {
  RareEventMethod method = RareEventMethod::kCrude;
  double probability = 0.0;
  std::optional<double> lower, upper;                ///< the interval, where the method has one
  std::optional<double> coefficient_of_variation;    ///< subset, nais
  std::string error_measure;                         ///< what lower/upper or the CoV are (see above)
  long simulations = 0;                              ///< evaluations of g the method asked for
  long events = -1;                                  ///< crude: points in the event (else −1)
  std::optional<double> reliability_index;           ///< β: FORM's Hasofer–Lind, SORM's generalised (Breitung)
  std::vector<double> design_point;                  ///< physical space, per study variable (FORM-based methods)
  /// FORM's importance factors α_i² (sum 1), per study variable (0 for non-random ones).
  std::vector<double> importance_factors;
  /// importance: FORM's Φ(−β) at the design point the sampling is centred on, so one run gives
  /// both estimates.
  std::optional<double> form_probability;
  /// subset: each level's threshold γ_k of g (the last is 0 when a level reached the event)
  /// and OpenTURNS's estimate of P(g > γ_k) with its coefficient of variation.
  std::vector<double> level_thresholds, level_probabilities, level_coefficients_of_variation;
  /// subset stopped by `max_levels` with its last threshold γ_L below 0: no level reached the
  /// event, so P(g > 0) <= P(g > γ_L), estimated as ≈ p0^L (level_probabilities.back(), its
  /// CoV level_coefficients_of_variation.back()); `probability` is then 0 and says nothing.
  std::optional<double> upper_bound;
  /// FORM-based methods: the design-point search as OpenTURNS reports it (the measure of the
  /// optimiser's choice, docs/rare-events.md): its name, the limit-state evaluations it made
  /// (its finite-difference gradients included; SORM's Hessian too), its iterations, and |g| at the design point
  /// in the standard space (the constraint error; 0 on the surface g = 0).
  std::string design_point_search;
  long design_point_evaluations = 0;
  long design_point_iterations = 0;
  double design_point_constraint_error = 0;
};

/// Estimates P(g(X) > 0) by `options.method`. Throws ahtsim::Error for an option out of
/// range or when OpenTURNS fails (its message kept).
RareEventResult estimate_probability(const std::vector<Distribution>& variables, const BatchLimitState& g,
                                     const RareEventOptions& options);

}  // namespace ahtsim::study
