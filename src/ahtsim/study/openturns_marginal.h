#pragma once
// A study variable's distribution as an OpenTURNS marginal, for the methods that hand the
// sampling to OpenTURNS (study/rare_event.h, study/sobol_indices.h).
#include <string>

#include <openturns/Distribution.hxx>
#include <openturns/LogNormalMuSigma.hxx>
#include <openturns/Normal.hxx>
#include <openturns/Uniform.hxx>

#include "ahtsim/error.h"
#include "ahtsim/study/distribution.h"

namespace ahtsim::study {

/// The marginal of a random variable (is_random(d)); the LogNormal by the variable's own mean
/// and sd (SPEC §8 convention). Throws ahtsim::Error "what: ..." for a deterministic one.
inline OT::Distribution openturns_marginal(const Distribution& d, const std::string& what) {
  switch (d.kind) {
    case DistributionKind::kNormal: return OT::Normal(d.mean, d.sd);
    case DistributionKind::kLogNormal: return OT::LogNormalMuSigma(d.mean, d.sd).getDistribution();
    case DistributionKind::kUniform: return OT::Uniform(d.lower, d.upper);
    case DistributionKind::kDeterministic: break;
  }
  throw Error(what + ": a deterministic variable has no marginal distribution");
}

}  // namespace ahtsim::study
