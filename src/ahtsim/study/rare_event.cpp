#include "ahtsim/study/rare_event.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>

#include <fmt/format.h>
#include <openturns/AbdoRackwitz.hxx>
#include <openturns/CenteredFiniteDifferenceGradient.hxx>
#include <openturns/CenteredFiniteDifferenceHessian.hxx>
#include <openturns/Cobyla.hxx>
#include <openturns/ComposedDistribution.hxx>
#include <openturns/CompositeRandomVector.hxx>
#include <openturns/EvaluationImplementation.hxx>
#include <openturns/Exception.hxx>
#include <openturns/FORM.hxx>
#include <openturns/Function.hxx>
#include <openturns/Greater.hxx>
#include <openturns/LHSExperiment.hxx>
#include <openturns/Log.hxx>
#include <openturns/LogNormalMuSigma.hxx>
#include <openturns/LowDiscrepancyExperiment.hxx>
#include <openturns/MonteCarloExperiment.hxx>
#include <openturns/NAIS.hxx>
#include <openturns/Normal.hxx>
#include <openturns/PostAnalyticalImportanceSampling.hxx>
#include <openturns/ProbabilitySimulationAlgorithm.hxx>
#include <openturns/RandomGenerator.hxx>
#include <openturns/SORM.hxx>
#include <openturns/SobolSequence.hxx>
#include <openturns/SubsetSampling.hxx>
#include <openturns/ThresholdEvent.hxx>
#include <openturns/Uniform.hxx>

#include "ahtsim/error.h"
#include "ahtsim/study/openturns_marginal.h"
#include "ahtsim/study/statistics.h"

namespace ahtsim::study {
namespace {

constexpr RareEventMethod kMethods[] = {RareEventMethod::kCrude,  RareEventMethod::kLhs,  RareEventMethod::kSobolSequence,
                                        RareEventMethod::kSubset, RareEventMethod::kForm, RareEventMethod::kSorm,
                                        RareEventMethod::kImportance, RareEventMethod::kNais};

/// The value a non-random variable is held at.
double fixed_value(const Distribution& d) { return d.kind == DistributionKind::kUniform ? d.lower : d.mean; }

/// Standard deviation of a marginal (the scale of its finite-difference step).
double spread(const Distribution& d) {
  return d.kind == DistributionKind::kUniform ? (d.upper - d.lower) / std::sqrt(12.0) : d.sd;
}

/// g restricted to the random variables: OpenTURNS's point (random variables only) is
/// completed with the fixed values, a Sample is one call of the batch limit state.
class BatchEvaluation : public OT::EvaluationImplementation {
 public:
  BatchEvaluation(std::vector<double> full_point, std::vector<size_t> random_positions, const BatchLimitState* g,
                  std::shared_ptr<std::atomic<long>> evaluations)
      : full_point_(std::move(full_point)),
        random_positions_(std::move(random_positions)),
        g_(g),
        evaluations_(std::move(evaluations)) {
    setInputDescription(OT::Description::BuildDefault(random_positions_.size(), "x"));
    setOutputDescription(OT::Description(1, "g"));
  }
  BatchEvaluation* clone() const override { return new BatchEvaluation(*this); }
  OT::UnsignedInteger getInputDimension() const override { return random_positions_.size(); }
  OT::UnsignedInteger getOutputDimension() const override { return 1; }
  OT::Point operator()(const OT::Point& x) const override { return (*this)(OT::Sample(1, x))[0]; }
  OT::Sample operator()(const OT::Sample& xs) const override {
    std::vector<std::vector<double>> points(xs.getSize(), full_point_);
    for (OT::UnsignedInteger i = 0; i < xs.getSize(); ++i)
      for (size_t k = 0; k < random_positions_.size(); ++k) points[i][random_positions_[k]] = xs(i, k);
    const std::vector<double> values = (*g_)(points);
    if (values.size() != points.size())
      throw Error(fmt::format("rare-event estimate: the limit state returned {} values for {} points", values.size(), points.size()));
    *evaluations_ += static_cast<long>(points.size());
    callsNumber_.fetchAndAdd(xs.getSize());
    OT::Sample out(xs.getSize(), 1);
    for (size_t i = 0; i < values.size(); ++i) {
      if (!std::isfinite(values[i])) throw Error(fmt::format("rare-event estimate: the limit state is {} at a point", values[i]));
      out(i, 0) = values[i];
    }
    out.setDescription(getOutputDescription());
    return out;
  }

 private:
  std::vector<double> full_point_;
  std::vector<size_t> random_positions_;
  const BatchLimitState* g_;
  std::shared_ptr<std::atomic<long>> evaluations_;
};

void set_interval(RareEventResult& r, const OT::ProbabilitySimulationResult& s, double confidence) {
  const double half = 0.5 * s.getConfidenceLength(confidence);
  r.lower = std::max(0.0, r.probability - half);
  r.upper = std::min(1.0, r.probability + half);
}

}  // namespace

std::string to_string(RareEventMethod m) {
  switch (m) {
    case RareEventMethod::kCrude: return "crude";
    case RareEventMethod::kLhs: return "lhs";
    case RareEventMethod::kSobolSequence: return "sobol-sequence";
    case RareEventMethod::kSubset: return "subset";
    case RareEventMethod::kForm: return "form";
    case RareEventMethod::kSorm: return "sorm";
    case RareEventMethod::kImportance: return "importance";
    case RareEventMethod::kNais: return "nais";
  }
  return "?";
}

RareEventMethod rare_event_method_from_string(const std::string& text, const std::string& what) {
  std::string known;
  for (RareEventMethod m : kMethods) {
    if (to_string(m) == text) return m;
    known += (known.empty() ? "" : ", ") + to_string(m);
  }
  throw Error(what + ": method \"" + text + "\" is not one of " + known);
}

RareEventResult estimate_probability(const std::vector<Distribution>& variables, const BatchLimitState& g,
                                     const RareEventOptions& o) {
  if (o.simulations < 1) throw Error(fmt::format("rare-event estimate: simulations = {} must be at least 1", o.simulations));
  if (o.batch_size < 1) throw Error(fmt::format("rare-event estimate: batch size = {} must be at least 1", o.batch_size));
  if (!(o.gradient_step_sd > 0)) throw Error(fmt::format("rare-event estimate: gradient_step_sd = {} must be positive", o.gradient_step_sd));
  if (!(o.level_probability > 0 && o.level_probability < 1))
    throw Error(fmt::format("rare-event estimate: level_probability = {} must lie in (0, 1)", o.level_probability));
  if (o.max_levels != 0 && o.max_levels < 2)
    throw Error(fmt::format("rare-event estimate: max_levels = {} must be 0 (no limit) or at least 2", o.max_levels));
  std::vector<double> full(variables.size());
  std::vector<size_t> random;
  OT::ComposedDistribution::DistributionCollection marginals;
  OT::Point step;
  for (size_t i = 0; i < variables.size(); ++i) {
    full[i] = fixed_value(variables[i]);
    if (!is_random(variables[i])) continue;
    random.push_back(i);
    marginals.add(openturns_marginal(variables[i], "rare-event estimate"));
    step.add(o.gradient_step_sd * spread(variables[i]));
  }
  if (random.empty()) throw Error("rare-event estimate: no variable is random");
  const OT::ComposedDistribution distribution(marginals);
  OT::Point start = distribution.getMean();
  if (!o.design_point_start.empty()) {
    if (o.design_point_start.size() != variables.size())
      throw Error(fmt::format("rare-event estimate: design_point_start has {} values for {} variables", o.design_point_start.size(),
                              variables.size()));
    for (size_t k = 0; k < random.size(); ++k) {
      const double v = o.design_point_start[random[k]];
      if (std::isnan(v)) continue;
      // Inside the marginal's support, else the iso-probabilistic transform is infinite there.
      if (!std::isfinite(v) || marginals[k].computePDF(v) <= 0)
        throw Error(fmt::format("rare-event estimate: design_point_start: {} lies outside variable {}'s support", v, random[k]));
      start[k] = v;
    }
  }

  auto evaluations = std::make_shared<std::atomic<long>>(0);
  const BatchEvaluation evaluation(full, random, &g, evaluations);
  OT::Function f(evaluation);
  f.setGradient(OT::CenteredFiniteDifferenceGradient(step, f.getEvaluation()));
  f.setHessian(OT::CenteredFiniteDifferenceHessian(step, f.getEvaluation()));
  const OT::CompositeRandomVector y(f, OT::RandomVector(distribution));
  const OT::ThresholdEvent event(y, OT::Greater(), 0.0);

  RareEventResult r;
  r.method = o.method;
  OT::RandomGenerator::SetSeed(o.seed);
  const OT::UnsignedInteger block = static_cast<OT::UnsignedInteger>(std::min(o.batch_size, o.simulations));
  const OT::UnsignedInteger outer = static_cast<OT::UnsignedInteger>((o.simulations + block - 1) / block);
  auto configure = [&](OT::EventSimulation& algorithm) {
    algorithm.setBlockSize(block);
    algorithm.setMaximumOuterSampling(outer);
    algorithm.setMaximumCoefficientOfVariation(0.0);  // run the whole budget: no early stop
    algorithm.setMaximumStandardDeviation(0.0);
  };
  auto design_point_search = [&]() -> OT::OptimizationAlgorithm {
    if (!o.design_point_search_cobyla) {
      OT::AbdoRackwitz search;
      search.setMaximumEvaluationNumber(static_cast<OT::UnsignedInteger>(o.max_design_point_evaluations));
      search.setMaximumIterationNumber(static_cast<OT::UnsignedInteger>(o.max_design_point_evaluations));
      search.setMaximumAbsoluteError(1e-5);
      search.setMaximumRelativeError(1e-5);
      search.setMaximumResidualError(1e-5);
      search.setMaximumConstraintError(1e-5);
      return search;
    }
    OT::Cobyla cobyla;
    cobyla.setMaximumEvaluationNumber(static_cast<OT::UnsignedInteger>(o.max_design_point_evaluations));
    cobyla.setMaximumAbsoluteError(1e-6);
    cobyla.setMaximumRelativeError(1e-6);
    cobyla.setMaximumResidualError(1e-6);
    cobyla.setMaximumConstraintError(1e-6);
    return cobyla;
  };
  auto keep_design_point = [&](const OT::AnalyticalResult& a) {
    const OT::OptimizationResult search = a.getOptimizationResult();
    r.design_point_search = o.design_point_search_cobyla ? "cobyla" : "abdo-rackwitz";
    r.design_point_evaluations = *evaluations;  // nothing else has run yet (SORM: its Hessian too)
    r.design_point_iterations = static_cast<long>(search.getIterationNumber());
    r.design_point_constraint_error = search.getConstraintError();
    const OT::Point x = a.getPhysicalSpaceDesignPoint();
    const OT::PointWithDescription factors = a.getImportanceFactors();
    r.design_point = full;
    r.importance_factors.assign(variables.size(), 0.0);
    for (size_t k = 0; k < random.size(); ++k) {
      r.design_point[random[k]] = x[k];
      r.importance_factors[random[k]] = factors[k];
    }
  };
  try {
    switch (o.method) {
      case RareEventMethod::kCrude:
      case RareEventMethod::kLhs:
      case RareEventMethod::kSobolSequence: {
        OT::ProbabilitySimulationAlgorithm algorithm(event, OT::MonteCarloExperiment(), false);
        if (o.method == RareEventMethod::kLhs) {
          OT::LHSExperiment lhs;
          lhs.setAlwaysShuffle(true);  // an independent Latin hypercube per block
          algorithm = OT::ProbabilitySimulationAlgorithm(event, lhs, false);
        } else if (o.method == RareEventMethod::kSobolSequence) {
          algorithm = OT::ProbabilitySimulationAlgorithm(event, OT::LowDiscrepancyExperiment(OT::SobolSequence(), block), false);
        }
        configure(algorithm);
        algorithm.run();
        const OT::ProbabilitySimulationResult s = algorithm.getResult();
        r.probability = s.getProbabilityEstimate();
        if (o.method == RareEventMethod::kCrude) {
          const long n = static_cast<long>(s.getOuterSampling() * s.getBlockSize());
          r.events = std::lround(r.probability * n);
          const Proportion p = clopper_pearson_interval(r.events, n, o.confidence);
          r.lower = p.lower;
          r.upper = p.upper;
          r.error_measure = fmt::format("Clopper-Pearson {:g} % interval", 100 * o.confidence);
        } else {
          set_interval(r, s, o.confidence);
          r.error_measure = fmt::format("{:g} % interval (OpenTURNS, Monte Carlo variance formula)", 100 * o.confidence);
        }
        break;
      }
      case RareEventMethod::kSubset: {
        OT::SubsetSampling algorithm(event);
        algorithm.setConditionalProbability(o.level_probability);
        if (o.proposal_range) algorithm.setProposalRange(*o.proposal_range);
        configure(algorithm);
        // The level limit: after its k-th level OpenTURNS's estimate is ≈ p0^k while the
        // thresholds stay below 0, and it stops with NotDefinedException once the estimate falls
        // below the minimum probability; p0^(L - 1/2) lies between p0^(L-1) and p0^L, so it
        // stops after level L, keeping every level's threshold and estimate.
        if (o.max_levels > 0) algorithm.setMinimumProbability(std::pow(o.level_probability, o.max_levels - 0.5));
        bool stopped = false;
        try {
          algorithm.run();
        } catch (const OT::NotDefinedException&) {
          if (o.max_levels == 0) throw;
          stopped = true;
        }
        const OT::Point thresholds = algorithm.getThresholdPerStep(), probabilities = algorithm.getProbabilityEstimatePerStep(),
                        covs = algorithm.getCoefficientOfVariationPerStep();
        for (OT::UnsignedInteger k = 0; k < thresholds.getSize(); ++k) {
          r.level_thresholds.push_back(thresholds[k]);
          r.level_probabilities.push_back(probabilities[k]);
          // OpenTURNS stores the first level's CoV squared (0 unless it is the last level).
          r.level_coefficients_of_variation.push_back(k == 0 ? std::sqrt(covs[k]) : covs[k]);
        }
        r.error_measure = "coefficient of variation (OpenTURNS SubsetSampling)";
        if (!stopped) {
          r.probability = algorithm.getResult().getProbabilityEstimate();
          r.coefficient_of_variation = algorithm.getResult().getCoefficientOfVariation();
        } else if (!r.level_thresholds.empty() && r.level_thresholds.back() >= 0.0) {
          // The level that reached g = 0 also fell below the minimum: its estimate is the result.
          r.probability = r.level_probabilities.back();
          r.coefficient_of_variation = r.level_coefficients_of_variation.back();
        } else {
          if (r.level_thresholds.empty()) throw Error("rare-event estimate by subset: OpenTURNS stopped before its first level");
          r.probability = 0.0;
          r.upper_bound = r.level_probabilities.back();
          r.coefficient_of_variation = r.level_coefficients_of_variation.back();
          r.error_measure = fmt::format("bound: level limit {} reached with no level at g = 0; P(g > 0) <= P(g > {:.4g}), "
                                        "estimated with its coefficient of variation (OpenTURNS SubsetSampling)",
                                        o.max_levels, r.level_thresholds.back());
        }
        break;
      }
      case RareEventMethod::kNais: {
        OT::NAIS algorithm(event, o.level_probability);
        configure(algorithm);
        // NAIS's kernel mixture drops its zero-weight kernels with one warning each (thousands
        // per level): noise, not news, so warnings are off while it runs.
        const OT::Log::Severity shown = OT::Log::Flags();
        OT::Log::Show(shown & ~OT::Log::WARN);
        try {
          algorithm.run();
        } catch (...) {
          OT::Log::Show(shown);
          throw;
        }
        OT::Log::Show(shown);
        r.probability = algorithm.getResult().getProbabilityEstimate();
        r.coefficient_of_variation = algorithm.getResult().getCoefficientOfVariation();
        r.error_measure = "coefficient of variation (OpenTURNS NAIS)";
        break;
      }
      case RareEventMethod::kForm:
      case RareEventMethod::kImportance: {
        OT::FORM form(design_point_search(), event, start);
        form.run();
        const OT::FORMResult a = form.getResult();
        keep_design_point(a);
        r.reliability_index = a.getHasoferReliabilityIndex();
        if (o.method == RareEventMethod::kForm) {
          r.probability = a.getEventProbability();
          r.error_measure = "none (FORM: first-order approximation at the design point)";
          break;
        }
        r.form_probability = a.getEventProbability();
        OT::PostAnalyticalImportanceSampling algorithm(a);
        configure(algorithm);
        algorithm.run();
        const OT::ProbabilitySimulationResult s = algorithm.getResult();
        r.probability = s.getProbabilityEstimate();
        set_interval(r, s, o.confidence);
        r.error_measure = fmt::format("{:g} % interval (OpenTURNS, importance sampling around the FORM design point)", 100 * o.confidence);
        break;
      }
      case RareEventMethod::kSorm: {
        OT::SORM sorm(design_point_search(), event, start);
        sorm.run();
        const OT::SORMResult a = sorm.getResult();
        keep_design_point(a);
        r.probability = a.getEventProbabilityBreitung();
        r.reliability_index = a.getGeneralisedReliabilityIndexBreitung();
        r.error_measure = "none (SORM: Breitung's second-order approximation at the design point)";
        break;
      }
    }
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(fmt::format("rare-event estimate by {}: OpenTURNS: {}", to_string(o.method), e.what()));
  }
  r.simulations = *evaluations;
  return r;
}

}  // namespace ahtsim::study
