// The study report's worst trials, animated (report/study_animations.h, tools/study_report_tool.h):
// a trial simulated again with its series reproduces the peaks the study stored for it; the
// report animates the trials of highest peak |α| as `study export` lists them; and in headless
// Chromium every animation draws, and a click on a ringed point of the α–ω scatter shows that
// trial's animation. Without Chromium the other checks still run; the rendering then fails
// where Chromium is required (scripts/test.sh, CI) and is skipped elsewhere.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "ahtsim/io/csv_file.h"
#include "ahtsim/io/model_file.h"
#include "ahtsim/io/study_file.h"
#include "ahtsim/study/runner.h"
#include "ahtsim/study/trial_replay.h"
#include "support/headless_chromium.h"
#include "support/run_command.h"
#include "support/small_study.h"
#include "support/temp_dir_test.h"

namespace ahtsim {
namespace {

namespace fs = std::filesystem;

class StudyAnimations : public testing::TempDirTest {
 protected:
  StudyAnimations() : TempDirTest("study_animations") {}
};

TEST_F(StudyAnimations, AReplayedTrialReproducesItsStoredPeaks) {
  const std::string text = testing::small_study_text("replay test", 6, 3, 0.8, "",
                                                     "[[random]]\nname = \"head_mass\"\ndistribution = \"normal\"\n");
  const study::PreparedStudy p = io::prepare_study(io::parse_study(text, path("s.toml")));
  std::vector<study::TrialResult> stored;
  for (long i = 0; i < 6; ++i) stored.push_back(study::run_trial(p, i));
  for (const auto& t : stored) {
    ASSERT_EQ(t.status, study::TrialStatus::kOk) << t.reason;
    const study::ReplayedTrial r = study::replay_trial(p, t.index);
    EXPECT_EQ(r.inputs, t.inputs);
    EXPECT_GT(r.run.series.rows(), 700u) << "a 1-ms grid over 0.8 s";
    // The replay also observes the 1-ms grid, so its peaks may only rise, by little.
    for (const PeakId id : {PeakId::kAngularVelocity, PeakId::kAngularAcceleration}) {
      const double a = t.peaks[id].value, b = r.run.peaks[id].value;
      EXPECT_NEAR(b, a, 0.01 * a) << "trial " << t.index << " peak " << peak_quantity(id).name;
    }
  }
}

TEST_F(StudyAnimations, ReportAnimatesTheTrialsOfHighestAlphaAndAScatterClickShowsOne) {
  write("s.toml", testing::small_study_text("animations test", 16, 7, 1.0, "",
                                            "[[random]]\nname = \"head_mass\"\ndistribution = \"normal\"\n"));
  const std::string store = path("s.sqlite");
  ASSERT_EQ(testing::run_cli("study run " + path("s.toml") + " --store " + store + " --threads 2").exit_code, 0);
  ASSERT_EQ(testing::run_cli("study export " + store + " --out " + path("trials.csv")).exit_code, 0);
  const auto rep = testing::run_cli("study report " + store + " --animate 2 --out " + path("r.html"));
  ASSERT_EQ(rep.exit_code, 0) << rep.output;
  ASSERT_EQ(testing::run_cli("study report " + store + " --animate 0 --out " + path("plain.html")).exit_code, 0);
  std::stringstream b, plain;
  b << std::ifstream(path("r.html")).rdbuf();
  plain << std::ifstream(path("plain.html")).rdbuf();
  const std::string html = b.str();
  EXPECT_EQ(plain.str().find("trial-animations"), std::string::npos);
  ASSERT_NE(html.find("<h2>The worst trials, animated</h2>"), std::string::npos);
  // The two trials of highest peak |α| in the exported CSV (every trial of this study is ok).
  std::ifstream csv(path("trials.csv"));
  std::string header;
  std::getline(csv, header);
  std::vector<std::string> names;
  for (std::stringstream h(header); h.good();) {
    std::string n;
    std::getline(h, n, ',');
    names.push_back(n);
  }
  const size_t trial_col = std::find(names.begin(), names.end(), "trial") - names.begin();
  const size_t alpha_col = std::find(names.begin(), names.end(), "peak_angular_acceleration_rad_per_s2") - names.begin();
  ASSERT_LT(trial_col, names.size());
  ASSERT_LT(alpha_col, names.size());
  std::vector<std::pair<double, long>> by_alpha;
  for (std::string line; std::getline(csv, line);) {
    std::vector<std::string> cells;
    for (std::stringstream l(line); l.good();) {
      std::string c;
      std::getline(l, c, ',');
      cells.push_back(c);
    }
    by_alpha.push_back({std::stod(cells[alpha_col]), std::stol(cells[trial_col])});
  }
  ASSERT_EQ(by_alpha.size(), 16u);
  std::sort(by_alpha.rbegin(), by_alpha.rend());
  for (int k = 0; k < 2; ++k)
    EXPECT_NE(html.find("id=\"trial-" + std::to_string(by_alpha[k].second) + "\""), std::string::npos)
        << "trial " << by_alpha[k].second << " (the " << k + 1 << ". highest α) is not animated";
  EXPECT_EQ(html.find("id=\"trial-" + std::to_string(by_alpha[2].second) + "\""), std::string::npos);

  AHTSIM_REQUIRE_CHROMIUM_OR_SKIP();
  // A click on the second ringed point, where Chart.js drew it.
  std::string click = html;
  click.replace(click.rfind("</body>"), 7,
                "<script>window.addEventListener('load', () => setTimeout(() => {"
                "const canvas = document.getElementById('scatter'), chart = Chart.getChart(canvas);"
                "const p = chart.getDatasetMeta(chart.data.datasets.length - 1).data[1], r = canvas.getBoundingClientRect();"
                "canvas.dispatchEvent(new MouseEvent('click', {clientX: r.left + p.x, clientY: r.top + p.y, bubbles: true}));"
                "document.body.dataset.clicked = ahtsimWorstTrials[1][0];}, 100));</script></body>");
  std::ofstream(path("click.html")) << click;
  const std::string dom = testing::render_dom(path("click.html"), dir_ / "profile");
  EXPECT_EQ(testing::dom_attribute(dom, "data-scatter-hooked"), "1");
  EXPECT_EQ(testing::dom_attribute(dom, "data-error"), "<missing>");
  size_t ready = 0;
  for (size_t at = 0; (at = dom.find("data-ready=\"1\"", at)) != std::string::npos; ++at) ++ready;
  EXPECT_EQ(ready, 2u) << "every animation draws";
  const std::string clicked = testing::dom_attribute(dom, "data-clicked");
  EXPECT_EQ(clicked, std::to_string(by_alpha[1].second));
  EXPECT_EQ(testing::dom_attribute(dom, "data-shown-trial"), clicked) << "the click did not show the trial's animation";
}

}  // namespace
}  // namespace ahtsim
