// Published thresholds of the SPEC §14.2 criteria; see metric_thresholds.h.
#include "ahtsim/injury/metric_thresholds.h"

namespace ahtsim::injury {

std::optional<MetricThreshold> metric_threshold_of(PeakId id, const MetricThresholdReference& reference) {
  for (const MetricThreshold& t : reference.thresholds)
    if (t.id == id) return t;
  return std::nullopt;
}

bool is_injury_criterion(PeakId id) { return peak_quantity(id).criterion != nullptr; }

const char* metric_caveat() {
  return "HIC15, HIC36, BrIC, RIC36 and the change of |omega| were developed for adults and crash dummies, not for infants; "
         "their thresholds are adult values (SPEC §14.2).";
}

}  // namespace ahtsim::injury
