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
  EXPECT_EQ(expected, "scatter" + cdfs + ",sensitivity,split" + convergence) << dom.substr(0, 500);
  EXPECT_EQ(testing::dom_attribute(dom, "data-charts-drawn"), expected) << "chart errors: " << testing::dom_attribute(dom, "data-chart-error");
}

}  // namespace
}  // namespace ahtsim::report
