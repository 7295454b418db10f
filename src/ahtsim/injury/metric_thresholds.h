#pragma once
// Published thresholds of the injury criteria of SPEC §14.2 (engine/injury_criteria.h),
// shown beside their values in the study summary and report. They are adult (or crash-
// dummy) values: the criteria were not developed for infants, and every output that shows
// them must say so (metric_caveat()).
#include <optional>
#include <string>
#include <vector>

#include "ahtsim/engine/outputs.h"

namespace ahtsim::injury {

/// One published threshold of a criterion, in the criterion's unit.
struct MetricThreshold {
  PeakId id;
  double value;
  std::string what;    ///< what the value means
  std::string source;  ///< where it is published
};

/// The published values, with their sources. Defaults: HIC15 700 and HIC36 1000 (NHTSA,
/// FMVSS No. 208, adult 50th-percentile male dummy; SPEC §14.2 names NHTSA for the
/// windows), BrIC 1 (a rotation at Takhounts et al. 2013's critical angular velocity about
/// one axis: SPEC §14.2 gives the critical values and no injury-risk level). RIC and Δω have
/// none in SPEC §14.2.
struct MetricThresholdReference {
  std::vector<MetricThreshold> thresholds = {
      {PeakId::kHic15, 700.0, "adult limit", "NHTSA, FMVSS No. 208 (50th-percentile adult male dummy)"},
      {PeakId::kHic36, 1000.0, "adult limit", "NHTSA, FMVSS No. 208 (the 36 ms criterion before the 2000 rule)"},
      {PeakId::kBric, 1.0, "critical value", "Takhounts et al. 2013 (ω about one axis at its critical value; SPEC §14.2)"},
  };
};

/// The threshold of a criterion, or nullopt (peak quantities of SPEC §6, RIC, Δω).
std::optional<MetricThreshold> metric_threshold_of(PeakId id, const MetricThresholdReference& reference = {});

/// Whether a quantity is one of the criteria of SPEC §14.2 (a row of the peak table that the
/// recorder's InjuryCriteria computes), as opposed to the peaks of SPEC §6.
bool is_injury_criterion(PeakId id);

/// The caveat every output that shows these criteria must carry (SPEC §14.2).
const char* metric_caveat();

}  // namespace ahtsim::injury
