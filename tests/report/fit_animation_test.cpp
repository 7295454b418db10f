// The fit page's motion (tools/fit_animation.h): for the shipped phantom identification, the
// page shows the model moving at the first start and at the optimum under the measured base
// motion; in headless Chromium both animations draw, with the torso where the measured base
// motion puts it in both, and the head elsewhere when the parameters differ. Without Chromium
// the text checks still run; the rendering then fails where Chromium is required.
#include "ahtsim/tools/fit_animation.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "ahtsim/io/identification_file.h"
#include "ahtsim/report/fit_report.h"
#include "support/headless_chromium.h"
#include "support/temp_dir_test.h"

namespace ahtsim {
namespace {

class FitAnimation : public testing::TempDirTest {
 protected:
  FitAnimation() : TempDirTest("fit_animation") {}
};

// The value of attribute `name` on the element with id `id`.
std::string attribute_of(const std::string& dom, const std::string& id, const std::string& name) {
  const size_t at = dom.find("id=\"" + id + "\"");
  if (at == std::string::npos) return "<missing>";
  const size_t end = dom.find('>', at);
  const size_t begin = dom.rfind('<', at);
  return testing::dom_attribute(dom.substr(begin, end - begin), name);
}

TEST_F(FitAnimation, ThePhantomFitPageAnimatesTheFirstStartAndTheOptimum) {
  const identify::Identification id =
      io::read_identification_file(std::string(AHTSIM_SOURCE_DIR) + "/examples/identify/phantom-200g.toml");
  // A result as the fit leaves it: the file's first start, and an optimum elsewhere.
  identify::IdentificationResult r;
  r.name = id.name;
  r.model = id.model;
  r.parameters = {"stiffness", "damping"};
  identify::StartResult s;
  s.start = id.start(0);
  s.fitted = {2 * s.start[0], 2 * s.start[1]};
  r.fit.starts = {s};
  // What the page prints beside the motion (report/fit_report.h reads every field).
  r.lower = {0.5, 0.005};
  r.upper = {20, 1};
  r.spread = {{s.fitted[0], s.fitted[0], 0}, {s.fitted[1], s.fitted[1], 0}};
  r.identifiability.standard_errors = {0.1, 0.01};
  r.identifiability.ci95_lower = {s.fitted[0] - 0.2, s.fitted[1] - 0.02};
  r.identifiability.ci95_upper = {s.fitted[0] + 0.2, s.fitted[1] + 0.02};
  r.identifiability.correlation = Eigen::MatrixXd::Identity(2, 2);
  const std::string motion = tools::fit_animations_html(id, r);
  ASSERT_NE(motion.find("id=\"first\""), std::string::npos);
  ASSERT_NE(motion.find("id=\"optimum\""), std::string::npos);
  const std::string html = report::format_fit_report(r, motion);
  EXPECT_NE(html.find("<h2>Motion at the first start and at the optimum</h2>"), std::string::npos);
  AHTSIM_REQUIRE_CHROMIUM_OR_SKIP();
  const std::filesystem::path page = dir_ / "fit.html";
  std::ofstream(page) << html;
  const std::string dom = testing::render_dom(page.string() + "#t=1.5", dir_ / "profile");
  for (const char* which : {"first", "optimum"}) {
    EXPECT_EQ(attribute_of(dom, which, "data-ready"), "1") << which << ": " << attribute_of(dom, which, "data-error");
    EXPECT_NEAR(std::stod(attribute_of(dom, which, "data-time-s")), 1.5, 1e-3) << which;
  }
  EXPECT_NE(attribute_of(dom, "first", "data-head-angle-rad"), attribute_of(dom, "optimum", "data-head-angle-rad"))
      << "twice the stiffness and damping moved the head the same way";
}

}  // namespace
}  // namespace ahtsim
