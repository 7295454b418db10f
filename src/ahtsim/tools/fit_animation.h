#pragma once
// The fit page's motion (report/fit_report.h, report/animation_page.h): the model simulated
// again under the measured base motion with the parameters of the first start and of the
// optimum, each animated — the torso follows the measured motion, the neck and head the
// simulated one — so a reader sees what the fit changed beside the measured and fitted
// channels. None for the marker objective (Eq. 4.8: a quasi-static load, no shake).
#include <string>

#include "ahtsim/identify/identification.h"
#include "ahtsim/identify/identification_result.h"

namespace ahtsim::tools {

/// The section's HTML, or "" for the marker objective. Throws ahtsim::Error naming the
/// identification when a re-simulation fails.
std::string fit_animations_html(const identify::Identification& id, const identify::IdentificationResult& result);

}  // namespace ahtsim::tools
