#include "ahtsim/study/distribution.h"

#include <cmath>

#include <boost/math/distributions/lognormal.hpp>
#include <boost/math/distributions/normal.hpp>
#include <fmt/format.h>

#include "ahtsim/error.h"

namespace ahtsim::study {

std::string to_string(DistributionKind kind) {
  switch (kind) {
    case DistributionKind::kNormal: return "normal";
    case DistributionKind::kLogNormal: return "lognormal";
    case DistributionKind::kUniform: return "uniform";
    case DistributionKind::kDeterministic: return "deterministic";
  }
  return "?";
}

DistributionKind distribution_kind_from_string(const std::string& t, const std::string& what) {
  for (auto k : {DistributionKind::kNormal, DistributionKind::kLogNormal, DistributionKind::kUniform,
                 DistributionKind::kDeterministic})
    if (to_string(k) == t) return k;
  throw Error(what + ": distribution \"" + t + "\" is not one of normal, lognormal, uniform, deterministic");
}

void Distribution::validate(const std::string& what) const {
  auto bad = [&](const std::string& why) { throw Error(what + ": " + why); };
  for (double v : {mean, sd, lower, upper})
    if (!std::isfinite(v)) bad("parameters must be finite numbers");
  switch (kind) {
    case DistributionKind::kNormal:
      if (sd < 0) bad(fmt::format("sd = {} must not be negative", sd));
      break;
    case DistributionKind::kLogNormal:
      if (sd < 0) bad(fmt::format("sd = {} must not be negative", sd));
      if (!(mean > 0)) bad(fmt::format("a lognormal variable's mean = {} must be positive", mean));
      break;
    case DistributionKind::kUniform:
      if (lower > upper) bad(fmt::format("lower = {} is above upper = {}", lower, upper));
      break;
    case DistributionKind::kDeterministic: break;
  }
}

LogNormalParameters lognormal_parameters(double mean, double sd) {
  const double s2 = std::log1p((sd * sd) / (mean * mean));
  return {std::log(mean) - 0.5 * s2, std::sqrt(s2)};
}

bool is_random(const Distribution& d) {
  switch (d.kind) {
    case DistributionKind::kNormal:
    case DistributionKind::kLogNormal: return d.sd > 0;
    case DistributionKind::kUniform: return d.upper > d.lower;
    case DistributionKind::kDeterministic: return false;
  }
  return false;
}

double sample(const Distribution& d, double u) {
  switch (d.kind) {
    case DistributionKind::kNormal:
      if (d.sd == 0) return d.mean;
      return boost::math::quantile(boost::math::normal_distribution<double>(d.mean, d.sd), u);
    case DistributionKind::kLogNormal: {
      if (d.sd == 0) return d.mean;
      const LogNormalParameters p = lognormal_parameters(d.mean, d.sd);
      return boost::math::quantile(boost::math::lognormal_distribution<double>(p.mu_ln, p.sigma_ln), u);
    }
    case DistributionKind::kUniform: return d.lower + (d.upper - d.lower) * u;
    case DistributionKind::kDeterministic: return d.mean;
  }
  return d.mean;
}

}  // namespace ahtsim::study
