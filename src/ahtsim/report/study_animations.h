#pragma once
// The study report's worst trials, animated (report/animation_page.h): a section with one
// button per trial (re-simulated at report time with their series, study/trial_replay.h),
// each showing that trial's animation, and a click on the trial's point in the α–ω scatter
// (the chart with id "scatter", report/study_report.h) showing it too. The section records
// which trial it shows in data-shown-trial (for the page tests).
#include <string>
#include <vector>

#include "ahtsim/study/trial.h"
#include "ahtsim/study/trial_replay.h"

namespace ahtsim::report {

/// The section's HTML (its own scripts included): `trials` replayed, `stored[k]` trial k's
/// results as the store holds them (its point in the scatter); `why` says how they were chosen.
std::string study_animations_html(const study::PreparedStudy& study, const std::vector<study::ReplayedTrial>& trials,
                                  const std::vector<study::TrialResult>& stored, const std::string& why);

}  // namespace ahtsim::report
