// Calibration against published outputs (identify/calibration.h): synthetic targets made by
// `simulate` (tools::run_simulate, the command's own path) with a known [assumption] value are
// recovered from the model's value, inside a finite interval; bad calibration files are
// refused naming the file and field, before any fit.
#include "ahtsim/identify/calibration.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "ahtsim/error.h"
#include "ahtsim/io/calibration_file.h"
#include "ahtsim/tools/calibrate_tool.h"
#include "ahtsim/tools/simulate_tool.h"

namespace ahtsim::identify {
namespace {

struct Peaks {
  double arc_omega, arc_alpha, linear_omega, linear_alpha;
};

// The four reference-shake peaks of the 4.5-month model with the given field values, by the
// simulate tool (as `ahtsim simulate --set FIELD=VALUE --shake arc|linear`).
Peaks simulated_peaks(const std::vector<std::pair<std::string, double>>& sets, double accuracy) {
  Peaks p{};
  for (tools::ShakeKind kind : {tools::ShakeKind::kArc, tools::ShakeKind::kLinear}) {
    tools::SimulateOptions s;
    s.model = "infant-4.5mo";
    s.shake = kind;
    s.sets = sets;
    s.solver.accuracy = accuracy;
    s.output_step_s = 5.0;
    const tools::SimulateRun run = tools::run_simulate(s);
    EXPECT_TRUE(run.result.ok);
    const double w = run.result.peaks[PeakId::kAngularVelocity].value, a = run.result.peaks[PeakId::kAngularAcceleration].value;
    if (kind == tools::ShakeKind::kArc) p.arc_omega = w, p.arc_alpha = a;
    else p.linear_omega = w, p.linear_alpha = a;
  }
  return p;
}

std::string target(const char* protocol, const char* quantity, double value, double sigma) {
  return std::string("[[targets]]\nprotocol = \"") + protocol + "\"\nquantity = \"" + quantity + "\"\nvalue = " +
         std::to_string(value) + "\nsigma = " + std::to_string(sigma) + "\nsource = \"synthetic: simulate with the truth\"\n";
}

std::string file_text(const Peaks& p, const std::string& parameters, const std::string& extra = "") {
  return "format = \"ahtsim-calibrate/1\"\nname = \"synthetic\"\nmodel = \"infant-4.5mo\"\n" + extra +
         "[solver]\naccuracy = 1e-6\n" + target("arc", "peak_angular_velocity_rad_per_s", p.arc_omega, 0.05 * p.arc_omega) +
         target("arc", "peak_angular_acceleration_rad_per_s2", p.arc_alpha, 0.05 * p.arc_alpha) +
         target("linear", "peak_angular_velocity_rad_per_s", p.linear_omega, 0.05 * p.linear_omega) +
         target("linear", "peak_angular_acceleration_rad_per_s2", p.linear_alpha, 0.05 * p.linear_alpha) + parameters +
         "[fit]\nmax_iterations = 40\nfunction_tolerance = 1e-10\nparameter_tolerance = 1e-8\nrelative_step = 1e-2\nthreads = 2\n";
}

TEST(Calibration, RecoversKnownChestSphereRadiusFromSyntheticPublishedPeaks) {
  // Truth: a chest sphere smaller than the model's 0.080 m.
  const double radius = 0.072;
  const Peaks truth = simulated_peaks({{"surfaces.chest.radius_m", radius}}, 1e-6);
  const std::string params = "[[parameters]]\nname = \"surfaces.chest.radius_m\"\nlower = 0.05\nupper = 0.11\nstarts = [0.08]\n";
  const Calibration c = io::parse_calibration(file_text(truth, params), "synthetic.toml");
  const tools::CalibrationRun run = tools::run_calibration(c);
  const double fitted = run.result.fit.best_start().fitted[0];
  EXPECT_NEAR(fitted, radius, 0.001) << tools::format_calibration_table(run);
  // The fitted peaks reproduce the targets far inside their 5 % σ.
  for (size_t i = 0; i < c.targets.size(); ++i)
    EXPECT_LT(std::abs(run.result.fitted_values[i] - c.targets[i].value), 0.2 * c.targets[i].sigma) << i;
  // The truth lies inside the linearised 95 % interval, which is finite and narrower than the
  // bounds (one parameter, four targets: determined).
  const auto& id = run.result.identifiability;
  EXPECT_LE(id.ci95_lower[0], radius);
  EXPECT_GE(id.ci95_upper[0], radius);
  EXPECT_LT(id.ci95_upper[0] - id.ci95_lower[0], 0.11 - 0.05);
}

class CalibrationFile : public ::testing::Test {
 protected:
  static std::string valid(const std::string& parameter = "surfaces.chest.radius_m", const std::string& bounds = "lower = 0.05\nupper = 0.11",
                           const std::string& starts = "[0.08]", const std::string& target_lines = "") {
    return "format = \"ahtsim-calibrate/1\"\nname = \"x\"\nmodel = \"infant-4.5mo\"\n[[targets]]\n" +
           (target_lines.empty() ? std::string("protocol = \"arc\"\nquantity = \"peak_angular_velocity_rad_per_s\"\nvalue = 42\n"
                                               "sigma = 0.29\nsource = \"thesis Fig. 6.5\"\n")
                                 : target_lines) +
           "[[parameters]]\nname = \"" + parameter + "\"\n" + bounds + "\nstarts = " + starts + "\n";
  }
  static void expect_refused(const std::string& text, const std::string& needle, bool prepare = false) {
    try {
      const Calibration c = io::parse_calibration(text, "bad.toml");
      if (prepare) tools::prepare_calibration(c);
      FAIL() << "accepted; expected an error containing: " << needle;
    } catch (const Error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("bad.toml"), std::string::npos) << what;
      EXPECT_NE(what.find(needle), std::string::npos) << what;
    }
  }
};

TEST_F(CalibrationFile, ValidFileParses) {
  const Calibration c = io::parse_calibration(valid(), "ok.toml");
  ASSERT_EQ(c.targets.size(), 1u);
  EXPECT_EQ(c.targets[0].protocol, CalibrationProtocol::kArcShake);
  EXPECT_EQ(c.targets[0].quantity, PeakId::kAngularVelocity);
  EXPECT_EQ(c.parameters[0].name, "surfaces.chest.radius_m");
}

TEST_F(CalibrationFile, BadInputsAreRefusedNamingFileAndField) {
  const std::string t = "quantity = \"peak_angular_velocity_rad_per_s\"\nvalue = 42\nsigma = 0.29\nsource = \"s\"\n";
  expect_refused(valid("surfaces.chest.radius_m", "lower = 0.05\nupper = 0.11", "[0.08]", "protocol = \"spin\"\n" + t), "protocol");
  expect_refused(valid("surfaces.chest.radius_m", "lower = 0.05\nupper = 0.11", "[0.08]",
                       "protocol = \"arc\"\nquantity = \"peak_omega\"\nvalue = 42\nsigma = 0.29\nsource = \"s\"\n"),
                 "quantity");
  expect_refused(valid("surfaces.chest.radius_m", "lower = 0.05\nupper = 0.11", "[0.08]",
                       "protocol = \"arc\"\nquantity = \"peak_angular_velocity_rad_per_s\"\nvalue = 42\nsigma = 0\nsource = \"s\"\n"),
                 "sigma");
  expect_refused(valid("surfaces.chest.radius_m", "lower = 0.05\nupper = 0.11", "[0.08]",
                       "protocol = \"arc\"\nquantity = \"peak_angular_velocity_rad_per_s\"\nvalue = 42\nsigma = 1\n"),
                 "source");
  expect_refused(valid("surfaces.chest.radius_m", "lower = 0.11\nupper = 0.05"), "upper");
  expect_refused(valid("surfaces.chest.radius_m", "lower = 0.05\nupper = 0.11", "[0.2]"), "starts");
  expect_refused(valid() + "colour = 1\n", "colour");
  expect_refused("format = \"ahtsim-identify/1\"\n", "format");
  expect_refused(valid("surfaces.nose.radius_m"), "parameters[0] (surfaces.nose.radius_m)", true);
  expect_refused(valid("shaker.upper_arm_mass_kg", "lower = 1\nupper = 3", "[2]"), "shaker.base_above_grip_m", true);
}

}  // namespace
}  // namespace ahtsim::identify
