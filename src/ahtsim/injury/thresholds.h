#pragma once
// Injury thresholds scaled to an infant brain (SPEC §7; thesis §2.2.1, Eqs. C.1–C.2,
// Table C.1). The concussion and subdural haemorrhage (SDH) thresholds of Duhaime et al.
// (1987), given for a reference brain mass M_r, are scaled to a brain mass M by mass
// (Margulies et al. 1990) and by the infant/adult ratio of the elastic shear modulus
// G'_i/G'_a (Thibault & Margulies 1998):
//     α_M = α_r · (G'_i/G'_a) · (M_r / M)^(2/3)      peak angular acceleration (rad/s²)
//     ω_M = ω_r · (G'_i/G'_a) · (M_r / M)^(1/3)      peak angular velocity (rad/s)
// A trial lies inside a region only when BOTH its peak α and its peak ω exceed that region's
// pair (SPEC §7: newborn trials reached α ≈ 35000 rad/s² without entering the SDH region
// because ω stayed low); classify() below is that rule, and the only copy of it. The thresholds are scaled primate whiplash data: every output that
// shows them must carry threshold_caveat().
#include <optional>
#include <string>
#include <vector>

namespace ahtsim::injury {

/// Brain mass of one reference age (Dobbing & Sands 1973, from WHO 2006 body weights).
struct AgeBrainMass {
  std::string age;    ///< key accepted by brain_mass_for_age: "newborn", "4.5mo", "12mo"
  std::string label;  ///< as the thesis prints it: "newborn", "4.5 months", "12 months"
  double body_mass_kg;
  double brain_mass_kg;
};

/// The published constants of the scaling, in one place so that a study file can override
/// them. Defaults are those of thesis Appendix C / SPEC §7.
struct ThresholdReference {
  /// Reference thresholds of Duhaime et al. (1987) for brain mass reference_brain_mass_kg.
  double concussion_alpha_rad_per_s2 = 10000.0;
  double concussion_omega_rad_per_s = 86.0;
  double sdh_alpha_rad_per_s2 = 35000.0;
  double sdh_omega_rad_per_s = 105.0;
  /// M_r (Duhaime et al. 1987).
  double reference_brain_mass_kg = 0.5;
  /// G'_i/G'_a, infant/adult elastic shear modulus at 2.5 % shear strain, porcine brain
  /// (Thibault & Margulies 1998).
  double shear_modulus_ratio = 0.667;
  /// Brain masses of the three reference ages (Dobbing & Sands 1973; thesis Table C.1).
  std::vector<AgeBrainMass> ages = {{"newborn", "newborn", 3.4, 0.4},
                                    {"4.5mo", "4.5 months", 7.5, 0.9},
                                    {"12mo", "12 months", 9.6, 1.2}};
};

/// Thresholds of both regions for one brain mass.
struct InjuryThresholds {
  double concussion_alpha_rad_per_s2, concussion_omega_rad_per_s, sdh_alpha_rad_per_s2, sdh_omega_rad_per_s;
  double brain_mass_kg;
};

/// α_M and ω_M of both regions for brain mass M (kg). Throws ahtsim::Error if M or any
/// reference value is not a positive finite number.
InjuryThresholds scale_thresholds(double brain_mass_kg, const ThresholdReference& reference = {});

/// Brain mass (kg) of a reference age ("newborn", "4.5mo", "12mo"); nullopt for any other.
std::optional<double> brain_mass_for_age(const std::string& age, const ThresholdReference& reference = {});

/// The region rule (SPEC §7), the one place it is decided: a trial lies inside a region
/// only when its peak |α| AND its peak |ω| are both strictly above that region's pair of
/// thresholds; the four marginal flags (what the thesis's CDFs count, P(α > α_thr) and
/// P(ω > ω_thr)) are each one strict comparison.
struct Classification {
  bool concussion_region, sdh_region;
  bool alpha_over_concussion, omega_over_concussion, alpha_over_sdh, omega_over_sdh;
};

/// Classify a trial by its peak angular acceleration (rad/s²) and peak angular velocity
/// (rad/s) magnitudes. Throws ahtsim::Error if a peak is negative or not finite (a failed
/// run must not pass as harmless).
Classification classify(double peak_angular_acceleration_rad_per_s2, double peak_angular_velocity_rad_per_s,
                        const InjuryThresholds& thresholds);

/// The region rule of classify() in words, for every output that shows regions (the
/// thresholds command, the study summary and the report).
const char* region_rule();

/// How many trials of a sample fall in each class of classify(): peak_alpha[i] and
/// peak_omega[i] belong to trial i. Throws ahtsim::Error if the sizes differ or the sample
/// is empty, and as classify() for a bad peak.
struct ClassificationCounts {
  long trials = 0;
  long concussion_region = 0, sdh_region = 0;
  long alpha_over_concussion = 0, omega_over_concussion = 0, alpha_over_sdh = 0, omega_over_sdh = 0;
};
ClassificationCounts count_classifications(const std::vector<double>& peak_angular_acceleration_rad_per_s2,
                                           const std::vector<double>& peak_angular_velocity_rad_per_s,
                                           const InjuryThresholds& thresholds);

/// The caveat every output that shows thresholds must carry (SPEC §7, thesis Appendix C).
const char* threshold_caveat();

}  // namespace ahtsim::injury
