// The study report renders in a real browser: headless Chromium (Debian `chromium`) loads
// the self-contained HTML offline, runs its scripts, and every chart draws pixels.
#include "ahtsim/report/study_report.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>

#include "ahtsim/io/model_file.h"
#include "ahtsim/io/study_file.h"
#include "ahtsim/study/runner.h"
#include "support/headless_browser.h"
#include "support/small_study.h"

namespace ahtsim::report {
namespace {

namespace fs = std::filesystem;

TEST(StudyReport, RendersInHeadlessChromiumWithEveryChartDrawn) {
  if (!fs::exists(testing::kChromium)) GTEST_SKIP() << "Debian's chromium is not installed (scripts/test.sh installs it)";
  const fs::path dir = fs::temp_directory_path() / ("ahtsim_report_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  // A small filtered study with frequency and contact stiffness random (every chart has data).
  const std::string text = testing::small_study_text(
      "report test", 24, 5, 0.4, "[kinetic_filter]\nenabled = true\nstrength_factor = 3.0\n",
      "[[random]]\nname = \"contact_stiffness\"\ndistribution = \"lognormal\"\n"
      "[[random]]\nname = \"head_mass\"\ndistribution = \"normal\"\n");
  const study::PreparedStudy p = study::prepare_study(io::parse_study(text, (dir / "s.toml").string()));
  const std::string store_path = (dir / "s.sqlite").string();
  {
    study::Store store(store_path, p, io::format_model(p.model));
    study::run_study(p, store, study::RunOptions{});
  }
  const study::Store store = study::Store::open_read_only(store_path);
  const std::string html = format_study_report(store, study::summarise_store(store));
  EXPECT_NE(html.find("not definitive injury metrics"), std::string::npos);  // the caveat (SPEC §7)
  EXPECT_EQ(html.find("http://"), std::string::npos);   // self-contained: nothing to fetch
  EXPECT_EQ(html.find("https://cdn"), std::string::npos);
  const std::string dom = testing::dump_dom_in_headless_chromium(html, dir);
  const std::string expected = testing::dom_attribute(dom, "data-charts-expected");
  EXPECT_EQ(expected, "scatter,cdf_alpha,cdf_omega,sensitivity,split,conv_alpha,conv_omega") << dom.substr(0, 500);
  EXPECT_EQ(testing::dom_attribute(dom, "data-charts-drawn"), expected) << "chart errors: " << testing::dom_attribute(dom, "data-chart-error");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ahtsim::report
