#pragma once
// `ahtsim study report`: the study report of a store (report/study_report.h) with its worst
// trials animated (report/study_animations.h). The worst trials are the ok trials of highest
// peak |α|; each is simulated again (study/trial_replay.h) from the study as the store holds
// it: its study file text and the model file as run (meta study_file, model_file), with the
// study's shaker loaded by name or path.
#include <string>

namespace ahtsim::tools {

/// The report's HTML; `animated_trials` of the worst trials animated (0: none). Throws
/// ahtsim::Error naming the store when the trials cannot be simulated again.
std::string format_study_report_page(const std::string& store_path, int animated_trials);

}  // namespace ahtsim::tools
