#include "ahtsim/tools/study_report_tool.h"

#include <algorithm>

#include <fmt/format.h>

#include "ahtsim/error.h"
#include "ahtsim/io/model_file.h"
#include "ahtsim/io/shaker_file.h"
#include "ahtsim/io/study_file.h"
#include "ahtsim/report/study_animations.h"
#include "ahtsim/report/study_report.h"
#include "ahtsim/study/study_summary.h"

namespace ahtsim::tools {

std::string format_study_report_page(const std::string& store_path, int animated_trials) {
  if (animated_trials < 0) throw Error(fmt::format("--animate {}: give a number of trials, 0 or more", animated_trials));
  const study::Store store = study::Store::open_read_only(store_path);
  const study::StudySummary summary = study::summarise_store(store);
  std::string animations;
  if (animated_trials > 0) {
    std::vector<study::TrialResult> worst;
    for (const auto& t : store.trials())
      if (t.status == study::TrialStatus::kOk) worst.push_back(t);
    std::stable_sort(worst.begin(), worst.end(), [](const study::TrialResult& a, const study::TrialResult& b) {
      return a.peaks[PeakId::kAngularAcceleration].value > b.peaks[PeakId::kAngularAcceleration].value;
    });
    if (worst.size() > static_cast<size_t>(animated_trials)) worst.resize(animated_trials);
    if (!worst.empty()) {
      try {
        const study::Study st = io::parse_study(store.meta("study_file"), store_path + " (its study file)");
        const study::PreparedStudy p = study::prepare_study(
            st, io::parse_model(store.meta("model_file"), store_path + " (its model file)"), io::load_shaker(st.shaker));
        std::vector<study::ReplayedTrial> replays;
        for (const auto& t : worst) replays.push_back(study::replay_trial(p, t.index));
        animations = report::study_animations_html(
            p, replays, worst, fmt::format("The {} ok trial{} of highest peak |α|.", worst.size(), worst.size() == 1 ? "" : "s"));
      } catch (const Error& e) {
        throw Error(store_path + ": cannot simulate its worst trials again for their animations (" + e.what() +
                    "); `--animate 0` writes the report without them");
      }
    }
  }
  return report::format_study_report(store, summary, animations);
}

}  // namespace ahtsim::tools
