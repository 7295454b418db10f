// The study report says what its thresholds are (SPEC §7: "scaled primate whiplash data, not
// definitive injury metrics") at the top of the page, needs nothing from the network, and
// renders in a real browser: headless Chromium (Debian `chromium`) loads the self-contained
// HTML offline, runs its scripts, every chart draws pixels, and the caveat is in the rendered
// page. Without Chromium the text checks still run; the rendering then fails where Chromium is
// required (scripts/test.sh, CI) and is skipped elsewhere.
#include "ahtsim/report/study_report.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "ahtsim/injury/metric_thresholds.h"
#include "ahtsim/io/model_file.h"
#include "ahtsim/report/html_page.h"
#include "ahtsim/io/study_file.h"
#include "ahtsim/study/runner.h"
#include "support/headless_chromium.h"
#include "support/run_command.h"
#include "support/small_study.h"

namespace ahtsim::report {
namespace {

namespace fs = std::filesystem;

// The caveat as SPEC §7 words it, in the page's caveat box.
constexpr const char* kCaveatBox = "<div class=\"caveat\">Thresholds are scaled primate whiplash data, not definitive injury metrics";

TEST(StudyReport, SaysItsCaveatFirstAndRendersInHeadlessChromiumWithEveryChartDrawn) {
  const fs::path dir = fs::temp_directory_path() / ("ahtsim_report_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const struct Cleanup {
    fs::path dir;
    ~Cleanup() { fs::remove_all(dir); }
  } cleanup{dir};
  // A small filtered study with frequency and contact stiffness random (every chart has data).
  const std::string text = testing::small_study_text(
      "report test", 24, 5, 0.4, "[kinetic_filter]\nenabled = true\nstrength_factor = 3.0\n",
      "[[random]]\nname = \"contact_stiffness\"\ndistribution = \"lognormal\"\n"
      "[[random]]\nname = \"head_mass\"\ndistribution = \"normal\"\n");
  const study::PreparedStudy p = io::prepare_study(io::parse_study(text, (dir / "s.toml").string()));
  const std::string store_path = (dir / "s.sqlite").string();
  {
    study::Store store(store_path, p, io::format_model(p.model));
    study::run_study(p, store, study::RunOptions{});
  }
  const study::Store store = study::Store::open_read_only(store_path);
  const std::string html = format_study_report(store, study::summarise_store(store));
  const size_t caveat = html.find(kCaveatBox);
  ASSERT_NE(caveat, std::string::npos) << html.substr(0, 2000);
  EXPECT_LT(caveat, html.find("<h2")) << "the caveat comes before the first section";
  EXPECT_EQ(html.find("http://"), std::string::npos);   // self-contained: nothing to fetch
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  EXPECT_EQ(html.find("https://cdn"), std::string::npos);
  // The injury criteria of SPEC §14.2 in their own section, with the adult caveat and the
  // published thresholds beside them.
  const size_t criteria = html.find("<h2>Injury criteria</h2>");
  ASSERT_NE(criteria, std::string::npos);
  EXPECT_NE(html.find(escape_html(injury::metric_caveat()), criteria), std::string::npos);
  EXPECT_NE(html.find("700 (adult limit)", criteria), std::string::npos);
  EXPECT_NE(html.find("1000 (adult limit)", criteria), std::string::npos);
  const fs::path page = dir / "report.html";
  std::ofstream(page) << html;
  AHTSIM_REQUIRE_CHROMIUM_OR_SKIP();
  const std::string dom = testing::render_dom(page, dir / "profile");
  EXPECT_NE(dom.find(kCaveatBox), std::string::npos) << "the rendered page lost its caveat: " << dom.substr(0, 1500);
  const std::string expected = testing::dom_attribute(dom, "data-charts-expected");
  std::string cdfs, convergence;
  for (const PeakQuantity& q : peak_quantities()) cdfs += std::string(",cdf_") + q.name, convergence += std::string(",conv_") + q.name;
  // 24 trials: the convergence criterion (N vs N − 500) is not checked, so no convergence charts.
  (void)convergence;
  EXPECT_EQ(expected, "scatter" + cdfs + ",sensitivity,split") << dom.substr(0, 500);
  EXPECT_EQ(testing::dom_attribute(dom, "data-charts-drawn"), expected) << "chart errors: " << testing::dom_attribute(dom, "data-chart-error");
}

std::string escaped(std::string t) {
  for (size_t at = 0; (at = t.find('>', at)) != std::string::npos; at += 4) t.replace(at, 1, "&gt;");
  return t;
}

// The report tells what the command line tells: every probability `study summary` prints
// (concussion included, for every trial and within the shaker's strength) is in the page's
// headline with the same estimate, interval and counts; the convergence criterion, not
// checkable below 500 trials, says "not checked" as the command line does, never "not met";
// and each chart says which trials it shows. Read from the CLI's output and the rendered page.
TEST(StudyReport, HeadlineAndCaptionsSayWhatStudySummaryPrints) {
  const fs::path dir = fs::temp_directory_path() / ("ahtsim_report_cli_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const struct Cleanup {
    fs::path dir;
    ~Cleanup() { fs::remove_all(dir); }
  } cleanup{dir};
  std::ofstream(dir / "s.toml") << testing::small_study_text("report cli test", 40, 11, 0.4,
                                                             "[kinetic_filter]\nenabled = true\nstrength_factor = 3.0\n",
                                                             "[[random]]\nname = \"head_mass\"\ndistribution = \"normal\"\n");
  const std::string store = (dir / "s.sqlite").string(), page = (dir / "r.html").string();
  ASSERT_EQ(testing::run_cli("study run " + (dir / "s.toml").string() + " --store " + store + " --threads 2").exit_code, 0);
  const testing::CommandResult summary = testing::run_cli("study summary " + store, false);
  ASSERT_EQ(summary.exit_code, 0) << summary.output;
  ASSERT_EQ(testing::run_cli("study report " + store + " --out " + page).exit_code, 0);
  std::ifstream in(page);
  std::stringstream buf;
  buf << in.rdbuf();
  const std::string html = buf.str();

  // "    P(alpha > concussion)     0.1234  [0.0456, 0.2345]  (5 of 40)"
  const std::regex line(R"(^\s+(P\(\w+ > \w+\)|inside \w+ region)\s+([0-9.]+)\s+\[([0-9.]+), ([0-9.]+)\]\s+\((\d+) of (\d+)\))");
  std::istringstream lines(summary.output);
  std::string l;
  int found = 0, concussion = 0;
  while (std::getline(lines, l)) {
    std::smatch m;
    if (!std::regex_search(l, m, line)) continue;
    ++found;
    if (m[1].str().find("concussion") != std::string::npos) ++concussion;
    EXPECT_NE(html.find("<th>" + escaped(m[1].str()) + "</th>"), std::string::npos) << m[1];
    const std::string cell = "<td>" + m[2].str() + " [" + m[3].str() + ", " + m[4].str() + "] (" + m[5].str() + " of " + m[6].str() + ")</td>";
    EXPECT_NE(html.find(cell), std::string::npos) << cell << " (from: " << l << ")";
  }
  EXPECT_EQ(found, 12) << summary.output;  // six probabilities, every trial and within strength
  EXPECT_EQ(concussion, 6);
  EXPECT_NE(summary.output.find("not checked (needs more than 500 trials)"), std::string::npos);
  EXPECT_NE(html.find("not checked (needs more than 500 trials)"), std::string::npos);
  EXPECT_EQ(html.find("not met"), std::string::npos);
  EXPECT_EQ(html.find("conv_"), std::string::npos) << "no empty convergence chart";
  // Which trials each chart uses.
  const std::regex within(R"(within strength ×3: (\d+) of (\d+) ok trials)");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(html, m, within)) << html.substr(0, 3000);
  EXPECT_NE(html.find("every ok trial (" + m[2].str() + ")"), std::string::npos);
  EXPECT_NE(html.find("Trials: every ok trial (" + m[2].str() + "), " + m[1].str() + " within strength ×3"), std::string::npos);
  EXPECT_NE(html.find("Sensitivity factors</b> (thesis Fig 6.11): |Pearson ρ| of each random input with each peak. Trials: within strength ×3: "),
            std::string::npos);

  AHTSIM_REQUIRE_CHROMIUM_OR_SKIP();
  const std::string dom = testing::render_dom(page, dir / "profile");
  EXPECT_NE(dom.find("not checked (needs more than 500 trials)"), std::string::npos);
  EXPECT_NE(dom.find("<th>P(alpha &gt; concussion)</th>"), std::string::npos) << dom.substr(0, 2000);
}

}  // namespace
}  // namespace ahtsim::report
