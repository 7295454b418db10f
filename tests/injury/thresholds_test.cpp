// Tests of the injury threshold scaling and the trial classification (SPEC §7) against
// independent truth: the twelve numbers thesis Table C.1 prints, and the thesis's example of
// a newborn trial at α ≈ 35000 rad/s² that stays outside the SDH region.
#include "ahtsim/injury/thresholds.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "ahtsim/error.h"

namespace ahtsim::injury {
namespace {

// A value rounded to the number of decimals a table prints.
double rounded(double value, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::round(value * scale) / scale;
}

// Thesis Table C.1, as printed: α in whole rad/s², ω to 0.1 rad/s.
struct TableC1Column {
  const char* age;
  double brain_mass_kg;
  double concussion_alpha, sdh_alpha, concussion_omega, sdh_omega;
};
constexpr TableC1Column kTableC1[] = {
    {"newborn", 0.4, 7740, 27089, 61.8, 75.4},
    {"4.5mo", 0.9, 4508, 15777, 47.2, 57.6},
    {"12mo", 1.2, 3721, 13023, 42.8, 52.3},
};

TEST(InjuryThresholds, ReproduceTableC1ToItsPrintedDigits) {
  for (const auto& col : kTableC1) {
    const auto mass = brain_mass_for_age(col.age);
    ASSERT_TRUE(mass) << col.age;
    EXPECT_DOUBLE_EQ(*mass, col.brain_mass_kg) << col.age;
    const InjuryThresholds t = scale_thresholds(*mass);
    EXPECT_EQ(t.brain_mass_kg, col.brain_mass_kg);
    EXPECT_EQ(rounded(t.concussion_alpha_rad_per_s2, 0), col.concussion_alpha) << col.age << ": " << t.concussion_alpha_rad_per_s2;
    EXPECT_EQ(rounded(t.sdh_alpha_rad_per_s2, 0), col.sdh_alpha) << col.age << ": " << t.sdh_alpha_rad_per_s2;
    EXPECT_DOUBLE_EQ(rounded(t.concussion_omega_rad_per_s, 1), col.concussion_omega) << col.age << ": " << t.concussion_omega_rad_per_s;
    EXPECT_DOUBLE_EQ(rounded(t.sdh_omega_rad_per_s, 1), col.sdh_omega) << col.age << ": " << t.sdh_omega_rad_per_s;
  }
}

TEST(InjuryThresholds, ReferenceMassGivesReferenceTimesModulusRatio) {
  const InjuryThresholds t = scale_thresholds(0.5);
  EXPECT_NEAR(t.concussion_alpha_rad_per_s2, 10000 * 0.667, 1e-9);
  EXPECT_NEAR(t.concussion_omega_rad_per_s, 86 * 0.667, 1e-12);
  EXPECT_NEAR(t.sdh_alpha_rad_per_s2, 35000 * 0.667, 1e-9);
  EXPECT_NEAR(t.sdh_omega_rad_per_s, 105 * 0.667, 1e-12);
}

TEST(InjuryThresholds, ReferenceCanBeOverridden) {
  ThresholdReference r;
  r.shear_modulus_ratio = 1.0;  // mass scaling alone (thesis §2.2.1: may suffice at large strain)
  const InjuryThresholds t = scale_thresholds(4.0, r);  // 8× the reference mass
  EXPECT_NEAR(t.concussion_alpha_rad_per_s2, 10000.0 / 4.0, 1e-9);  // (1/8)^(2/3) = 1/4
  EXPECT_NEAR(t.concussion_omega_rad_per_s, 86.0 / 2.0, 1e-12);     // (1/8)^(1/3) = 1/2
  r.ages = {{"2y", "2 years", 12.0, 1.0}};
  EXPECT_EQ(brain_mass_for_age("2y", r), 1.0);
  EXPECT_FALSE(brain_mass_for_age("newborn", r));
}

TEST(InjuryThresholds, UnknownAgeHasNoMass) {
  EXPECT_FALSE(brain_mass_for_age("3mo"));
  EXPECT_FALSE(brain_mass_for_age(""));
  EXPECT_FALSE(brain_mass_for_age("4.5 months"));
}

TEST(InjuryThresholds, ScalingFallsMonotonicallyWithMass) {
  InjuryThresholds prev = scale_thresholds(0.1);
  for (double m = 0.15; m <= 2.0; m += 0.05) {
    const InjuryThresholds t = scale_thresholds(m);
    EXPECT_LT(t.concussion_alpha_rad_per_s2, prev.concussion_alpha_rad_per_s2) << m;
    EXPECT_LT(t.concussion_omega_rad_per_s, prev.concussion_omega_rad_per_s) << m;
    EXPECT_LT(t.sdh_alpha_rad_per_s2, prev.sdh_alpha_rad_per_s2) << m;
    EXPECT_LT(t.sdh_omega_rad_per_s, prev.sdh_omega_rad_per_s) << m;
    // SDH always needs more than concussion.
    EXPECT_GT(t.sdh_alpha_rad_per_s2, t.concussion_alpha_rad_per_s2);
    EXPECT_GT(t.sdh_omega_rad_per_s, t.concussion_omega_rad_per_s);
    prev = t;
  }
}

TEST(InjuryThresholds, BadMassThrowsNamingTheValue) {
  for (double m : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    try {
      scale_thresholds(m);
      ADD_FAILURE() << "no error for brain mass " << m;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("brain mass"), std::string::npos) << e.what();
    }
  }
  try {
    scale_thresholds(-1.0);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("-1"), std::string::npos) << e.what();
  }
  ThresholdReference r;
  r.reference_brain_mass_kg = 0;
  EXPECT_THROW(scale_thresholds(0.9, r), Error);
  r = {};
  r.shear_modulus_ratio = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(scale_thresholds(0.9, r), Error);
}

// Thesis §6.3.3 / Fig. 6.14(a): newborn trials reached α ≈ 35000 rad/s² (above the newborn SDH
// α of 27089) but with ω capped near 60 rad/s (below 75.4), so they are NOT in the SDH region.
TEST(Thresholds, RegionNeedsBothPeaks_NewbornExample) {
  const InjuryThresholds t = scale_thresholds(*brain_mass_for_age("newborn"));
  const Classification c = classify(35000, 60, t);
  EXPECT_TRUE(c.alpha_over_sdh);
  EXPECT_FALSE(c.omega_over_sdh);
  EXPECT_FALSE(c.sdh_region);
  EXPECT_TRUE(c.alpha_over_concussion);
  EXPECT_FALSE(c.omega_over_concussion);  // 60 < 61.8
  EXPECT_FALSE(c.concussion_region);
  // With ω above both, the same α is inside both regions.
  const Classification both = classify(35000, 80, t);
  EXPECT_TRUE(both.sdh_region);
  EXPECT_TRUE(both.concussion_region);
}

TEST(Thresholds, MarginalFlagsAreIndependentComparisons) {
  const InjuryThresholds t = scale_thresholds(*brain_mass_for_age("4.5mo"));  // 4508, 47.2, 15777, 57.6
  // SPEC §12: the deterministic 4.5-month arc shake (ω ≈ 42, α ≈ 6000) is in neither region.
  Classification c = classify(6000, 42, t);
  EXPECT_TRUE(c.alpha_over_concussion);
  EXPECT_FALSE(c.omega_over_concussion);
  EXPECT_FALSE(c.alpha_over_sdh);
  EXPECT_FALSE(c.omega_over_sdh);
  EXPECT_FALSE(c.concussion_region);
  EXPECT_FALSE(c.sdh_region);
  // High ω, low α: ω flags only.
  c = classify(1000, 60, t);
  EXPECT_FALSE(c.alpha_over_concussion);
  EXPECT_TRUE(c.omega_over_concussion);
  EXPECT_TRUE(c.omega_over_sdh);
  EXPECT_FALSE(c.concussion_region);
  EXPECT_FALSE(c.sdh_region);
  // Concussion but not SDH.
  c = classify(5000, 50, t);
  EXPECT_TRUE(c.concussion_region);
  EXPECT_FALSE(c.sdh_region);
  // Exactly at a threshold is not over it ("exceed").
  c = classify(t.concussion_alpha_rad_per_s2, t.concussion_omega_rad_per_s, t);
  EXPECT_FALSE(c.alpha_over_concussion);
  EXPECT_FALSE(c.omega_over_concussion);
  EXPECT_FALSE(c.concussion_region);
  c = classify(0, 0, t);
  EXPECT_FALSE(c.alpha_over_concussion || c.omega_over_concussion || c.alpha_over_sdh || c.omega_over_sdh);
}

TEST(Thresholds, ClassifyRejectsFailedPeaks) {
  const InjuryThresholds t = scale_thresholds(0.9);
  EXPECT_THROW(classify(std::numeric_limits<double>::quiet_NaN(), 10, t), Error);
  EXPECT_THROW(classify(10, std::numeric_limits<double>::infinity(), t), Error);
  EXPECT_THROW(classify(-1, 10, t), Error);
}

// count_classifications counts what classify decides, per trial: four 4.5-month points
// placed by hand against Table C.1 (concussion α 4508, ω 47.2; SDH α 15777, ω 57.6).
TEST(Thresholds, CountsOfASampleAreThoseOfTheRule) {
  const InjuryThresholds t = scale_thresholds(*brain_mass_for_age("4.5mo"));
  //                                  arc shake  concussion  both regions  ω alone   α alone
  const std::vector<double> alpha = {6000,      5000,       20000,        1000,     20000};
  const std::vector<double> omega = {42,        50,         60,           60,       42};
  const ClassificationCounts n = count_classifications(alpha, omega, t);
  EXPECT_EQ(n.trials, 5);
  EXPECT_EQ(n.concussion_region, 2);      // 5000/50 and 20000/60
  EXPECT_EQ(n.sdh_region, 1);             // 20000/60 only
  EXPECT_EQ(n.alpha_over_concussion, 4);  // all but 1000
  EXPECT_EQ(n.omega_over_concussion, 3);  // 50, 60, 60
  EXPECT_EQ(n.alpha_over_sdh, 2);         // the two 20000
  EXPECT_EQ(n.omega_over_sdh, 2);         // the two 60
  EXPECT_THROW(count_classifications({1, 2}, {1}, t), Error);
  EXPECT_THROW(count_classifications({}, {}, t), Error);
  EXPECT_THROW(count_classifications({1, std::numeric_limits<double>::quiet_NaN()}, {1, 2}, t), Error);
}

TEST(Thresholds, RegionRuleSaysBothPeaks) {
  const std::string rule = region_rule();
  EXPECT_NE(rule.find("both"), std::string::npos) << rule;
  EXPECT_NE(rule.find("alpha"), std::string::npos) << rule;
  EXPECT_NE(rule.find("omega"), std::string::npos) << rule;
}

TEST(Thresholds, CaveatStatesSpecSentence) {
  const std::string caveat = threshold_caveat();
  EXPECT_NE(caveat.find("Thresholds are scaled primate whiplash data, not definitive injury metrics"), std::string::npos);
}

}  // namespace
}  // namespace ahtsim::injury
