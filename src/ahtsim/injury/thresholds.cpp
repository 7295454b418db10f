// Injury threshold scaling and trial classification (SPEC §7; thesis Appendix C).
#include "ahtsim/injury/thresholds.h"

#include <cmath>

#include <fmt/format.h>

#include "ahtsim/error.h"

namespace ahtsim::injury {
namespace {

void require_positive(double value, const char* name, const char* unit) {
  if (!std::isfinite(value) || value <= 0)
    throw Error(fmt::format("injury thresholds: {} = {:g}{}: must be a positive finite number", name, value, unit));
}

}  // namespace

InjuryThresholds scale_thresholds(double brain_mass_kg, const ThresholdReference& r) {
  require_positive(brain_mass_kg, "brain mass", " kg");
  require_positive(r.reference_brain_mass_kg, "reference brain mass", " kg");
  require_positive(r.shear_modulus_ratio, "shear modulus ratio G'_i/G'_a", "");
  require_positive(r.concussion_alpha_rad_per_s2, "reference concussion alpha", " rad/s^2");
  require_positive(r.concussion_omega_rad_per_s, "reference concussion omega", " rad/s");
  require_positive(r.sdh_alpha_rad_per_s2, "reference SDH alpha", " rad/s^2");
  require_positive(r.sdh_omega_rad_per_s, "reference SDH omega", " rad/s");
  const double ratio = r.reference_brain_mass_kg / brain_mass_kg;
  const double alpha_scale = r.shear_modulus_ratio * std::cbrt(ratio * ratio);  // (M_r/M)^(2/3)
  const double omega_scale = r.shear_modulus_ratio * std::cbrt(ratio);          // (M_r/M)^(1/3)
  return {r.concussion_alpha_rad_per_s2 * alpha_scale, r.concussion_omega_rad_per_s * omega_scale,
          r.sdh_alpha_rad_per_s2 * alpha_scale, r.sdh_omega_rad_per_s * omega_scale, brain_mass_kg};
}

std::optional<double> brain_mass_for_age(const std::string& age, const ThresholdReference& r) {
  for (const auto& a : r.ages)
    if (a.age == age) return a.brain_mass_kg;
  return std::nullopt;
}

Classification classify(double peak_alpha, double peak_omega, const InjuryThresholds& t) {
  if (!std::isfinite(peak_alpha) || peak_alpha < 0)
    throw Error(fmt::format("classify: peak alpha = {:g} rad/s^2: must be a finite magnitude (>= 0)", peak_alpha));
  if (!std::isfinite(peak_omega) || peak_omega < 0)
    throw Error(fmt::format("classify: peak omega = {:g} rad/s: must be a finite magnitude (>= 0)", peak_omega));
  Classification c{};
  c.alpha_over_concussion = peak_alpha > t.concussion_alpha_rad_per_s2;
  c.omega_over_concussion = peak_omega > t.concussion_omega_rad_per_s;
  c.alpha_over_sdh = peak_alpha > t.sdh_alpha_rad_per_s2;
  c.omega_over_sdh = peak_omega > t.sdh_omega_rad_per_s;
  c.concussion_region = c.alpha_over_concussion && c.omega_over_concussion;
  c.sdh_region = c.alpha_over_sdh && c.omega_over_sdh;
  return c;
}

const char* region_rule() {
  return "a trial is inside a region only when both its peak |alpha| and its peak |omega| are above that region's "
         "thresholds (SPEC §7); P(alpha > threshold) and P(omega > threshold) count each peak alone";
}

ClassificationCounts count_classifications(const std::vector<double>& peak_alpha, const std::vector<double>& peak_omega,
                                           const InjuryThresholds& t) {
  if (peak_alpha.size() != peak_omega.size())
    throw Error(fmt::format("count_classifications: {} alpha peaks but {} omega peaks: one of each per trial",
                            peak_alpha.size(), peak_omega.size()));
  if (peak_alpha.empty()) throw Error("count_classifications: empty sample");
  ClassificationCounts n;
  n.trials = static_cast<long>(peak_alpha.size());
  for (size_t i = 0; i < peak_alpha.size(); ++i) {
    const Classification c = classify(peak_alpha[i], peak_omega[i], t);
    n.concussion_region += c.concussion_region, n.sdh_region += c.sdh_region;
    n.alpha_over_concussion += c.alpha_over_concussion, n.omega_over_concussion += c.omega_over_concussion;
    n.alpha_over_sdh += c.alpha_over_sdh, n.omega_over_sdh += c.omega_over_sdh;
  }
  return n;
}

const char* threshold_caveat() {
  return "Thresholds are scaled primate whiplash data, not definitive injury metrics "
         "(Duhaime et al. 1987 car-accident whiplash thresholds, scaled to infant brain mass and shear modulus).";
}

}  // namespace ahtsim::injury
