// Input at the edge, as a user meets it on the command line: a measured base motion shorter
// than the run, option lists and numbers that are not what they claim, durations and
// stiffnesses that would exhaust memory or never finish. Each must end with exit code 2, a
// message naming the option (or file and field) and the value, and no output written.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/run_command.h"
#include "support/temp_dir_test.h"

namespace {

namespace fs = std::filesystem;

using Result = ahtsim::testing::CommandResult;
Result run(const std::string& args) { return ahtsim::testing::run_cli(args); }

// examples/base-motion-sway.csv: 601 samples, 0 to 3 s at 200 Hz; its last sample is
// x = 0 mm, y = 0 mm, pitch = 4.7943° (the file's own numbers, read by the test).
const std::string kSway = std::string(AHTSIM_SOURCE_DIR) + "/examples/base-motion-sway.csv";

class EdgeCli : public ahtsim::testing::TempDirTest {
 protected:
  EdgeCli() : TempDirTest("edge") {}
  std::string out_dir() const { return (dir_ / "out").string(); }
  // A refused input: exit 2, every `needles` in the message, nothing written.
  void expect_refused(const std::string& args, std::initializer_list<std::string> needles) const {
    const Result r = run(args + " --out " + out_dir());
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    for (const auto& n : needles) EXPECT_NE(r.output.find(n), std::string::npos) << args << ": no '" << n << "' in\n" << r.output;
    EXPECT_EQ(r.output.find("internal error"), std::string::npos) << args;
    const size_t error = r.output.find("ahtsim: error: ");
    ASSERT_NE(error, std::string::npos) << args << "\n" << r.output;
    const size_t end = r.output.find('\n', error);
    EXPECT_LT((end == std::string::npos ? r.output.size() : end) - error, 600u) << args << ": the message should be short\n" << r.output;
    EXPECT_FALSE(fs::exists(out_dir())) << args << ": wrote outputs";
  }
};

// The last data row of the sway file: time, x [mm], y [mm], pitch [deg].
std::array<double, 4> last_sway_row() {
  std::ifstream in(kSway);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#' && line[0] != 't') last = line;
  std::array<double, 4> v{};
  std::stringstream ss(last);
  char comma;
  ss >> v[0] >> comma >> v[1] >> comma >> v[2] >> comma >> v[3];
  return v;
}

TEST_F(EdgeCli, BaseMotionShorterThanTheRunIsRefused) {
  const auto last = last_sway_row();
  ASSERT_DOUBLE_EQ(last[0], 3.0);
  // The default run shakes 5 s; the recording ends at 3 s.
  expect_refused("simulate --base-csv " + kSway, {kSway, "0 to 3 s", "0 to 5 s", "--base-extend hold"});
  expect_refused("simulate --base-motion " + kSway + " --duration 3.01", {kSway, "0 to 3 s", "0 to 3.01 s"});
  // Not a measured base: nothing to hold.
  expect_refused("simulate --base-extend hold --duration 0.1", {"--base-extend hold"});
}

TEST_F(EdgeCli, BaseExtendHoldHoldsTheLastPoseAndSaysSo) {
  const Result r = run("simulate --base-csv " + kSway + " --base-extend hold --duration 3.5 --output-step 0.01 --out " + out_dir());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream js(out_dir() + "/summary.json");
  const auto j = nlohmann::json::parse(js);
  EXPECT_NE(j.at("base_motion").get<std::string>().find("holds its last pose"), std::string::npos) << j.at("base_motion");
  // After 3 s the base stays at the last pose of the data (smoothed by the 10 Hz spline:
  // within 0.5 mm and 0.3° of the last sample).
  const auto last = last_sway_row();
  std::ifstream csv(out_dir() + "/timeseries.csv");
  std::string line;
  std::getline(csv, line);
  ASSERT_EQ(line.rfind("time [s],base_x [m],base_y [m],base_pitch [rad]", 0), 0u) << line;
  int held = 0;
  std::array<double, 3> at_end{};
  while (std::getline(csv, line)) {
    std::stringstream ss(line);
    double t, x, y, pitch;
    char comma;
    ss >> t >> comma >> x >> comma >> y >> comma >> pitch;
    if (t < 3.0 - 1e-9) continue;
    if (held++ == 0) at_end = {x, y, pitch};
    EXPECT_EQ(x, at_end[0]) << t;
    EXPECT_EQ(y, at_end[1]) << t;
    EXPECT_EQ(pitch, at_end[2]) << t;
  }
  EXPECT_EQ(held, 51);  // 3.00, 3.01, ..., 3.50
  EXPECT_NEAR(at_end[0], last[1] * 1e-3, 5e-4);
  EXPECT_NEAR(at_end[1], last[2] * 1e-3, 5e-4);
  EXPECT_NEAR(at_end[2], last[3] * M_PI / 180, 0.3 * M_PI / 180);
}

TEST_F(EdgeCli, AmplitudesAreExactlyThreeFiniteNumbers) {
  expect_refused("simulate --amplitudes 0.1,0.2,0.3,abc", {"--amplitudes", "exactly three", "got 4"});
  expect_refused("simulate --amplitudes \"\"", {"--amplitudes", "exactly three"});
  expect_refused("simulate --amplitudes 0.1,0.2", {"--amplitudes", "got 2"});
  expect_refused("simulate --amplitudes 0.1,0.2,0.3abc", {"--amplitudes", "'0.3abc' is not a finite number"});
  expect_refused("simulate --amplitudes 0.1,nan,0.3", {"--amplitudes", "'nan'"});
  expect_refused("simulate --amplitudes 0.1,,0.3", {"--amplitudes", "'' is not a finite number"});
  expect_refused("simulate --set damping=inf", {"--set damping=inf", "not a number"});
}

TEST_F(EdgeCli, EveryNumericOptionIsFinite) {
  expect_refused("simulate --phase nan", {"--phase", "'nan' is not a finite number"});
  expect_refused("simulate --frequency inf", {"--frequency", "'inf'"});
  expect_refused("simulate --duration 1e400", {"--duration", "'1e400'"});
  expect_refused("simulate --accuracy nan", {"--accuracy"});
  expect_refused("reference-shakes --accuracy nan", {"--accuracy"});
  // Sign checks say so briefly (CLI11's own range text carries a 309-digit bound).
  expect_refused("simulate --duration -1", {"--duration", "-1 must be positive"});
  expect_refused("simulate --output-step 0", {"--output-step", "0 must be positive"});
}

TEST_F(EdgeCli, UsageErrorsExitTwoAndHelpExitsZero) {
  expect_refused("simulate --no-such-option", {"--no-such-option"});
  expect_refused("simulate --shake sideways", {"--shake", "sideways"});
  expect_refused("simulate --max-steps 0", {"--max-steps"});
  EXPECT_EQ(run("simulate --help").exit_code, 0);
  EXPECT_EQ(run("--version").exit_code, 0);
}

TEST_F(EdgeCli, DurationsHaveAnUpperBoundCheckedBeforeAnyWork) {
  // 1e9 s at the 1 ms output step would be 1e12 output rows.
  expect_refused("simulate --duration 1e9", {"duration_s", "1e+09", "at most 10000 s"});
  expect_refused("simulate --duration 1000 --output-step 1e-5", {"output samples", "at most 1e+07"});
  const std::string model = (dir_ / "slow.toml").string();
  ASSERT_EQ(run("model export infant-4.5mo --out " + model).exit_code, 0);
  std::ifstream in(model);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const std::string key = "settle_duration_s = { value = 2.0";
  const auto at = s.find(key);
  ASSERT_NE(at, std::string::npos) << "the exported model's settle duration line changed";
  s.replace(at, key.size(), "settle_duration_s = { value = 1e9");
  std::ofstream(model) << s;
  // Refused when the model is read (the schema's bound), before the run's own check.
  expect_refused("simulate --model " + model, {"initial_state.settle_duration_s", "1000000000", "at most 10000 s"});
}

TEST_F(EdgeCli, AStepLimitEndsARunThatWouldNotFinish) {
  // A contact stiffness of 1e300 Pa (which made the run stiff beyond use: the integrator's
  // step shrank below t's resolution) is refused before any work by the schema's bound.
  expect_refused("simulate --set contact_stiffness=1e300", {"--set", "stiffness_Pa", "1e+300", "at most 1e+12 Pa"});
  // The step limit ends a run with a message naming the limit and how far it got: 200 steps
  // do not cover the infant's 2-s settling.
  expect_refused("simulate --max-steps 200", {"200 integrator steps", "--max-steps", "reached only t = -"});
  // The Simbody engine too, and rkm says where it runs.
  expect_refused("simulate --integrator rkm --max-steps 50",
                 {"--integrator rkm runs on the Simbody engine", "50 integrator steps", "--max-steps"});
}

TEST_F(EdgeCli, AHeadOf1e308kgIsRefusedByTheMassBound) {
  // Its first right-hand side would overflow; the schema's bound names it first.
  expect_refused("simulate --set head_mass=1e308 --duration 0.1", {"--set", "mass_kg", "1e+308", "at most 10000 kg"});
}

TEST_F(EdgeCli, TheProgressLineSaysWhatIsSimulated) {
  expect_refused("simulate --still --duration 1e9", {"(still, base held still)"});
  expect_refused("simulate --base-csv " + kSway, {"(measured base motion " + kSway + ")"});
  expect_refused("simulate --shake linear --duration 1e9", {"(prescribed shake: shaker adult-male-50th, linear reference shake)"});
  const Result r = run("simulate --still --duration 1e9 --out " + out_dir());
  EXPECT_EQ(r.output.find("arc shake"), std::string::npos) << r.output;
}

TEST_F(EdgeCli, IdentifyOutIsCheckedBeforeTheFit) {
  const std::string file = (dir_ / "a-file").string();
  std::ofstream(file) << "not a directory\n";
  const std::string id = std::string(AHTSIM_SOURCE_DIR) + "/examples/identify/phantom-200g.toml";
  for (const std::string& out : {file, file + "/sub"}) {
    const Result r = run("identify " + id + " --out " + out);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("--out " + out), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("not a directory"), std::string::npos) << r.output;
    // Refused before the fit: no fit progress printed.
    EXPECT_EQ(r.output.find("parameters,"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
  }
  const Result s = run("sensitivity " + id + " --out " + file);
  EXPECT_EQ(s.exit_code, 2) << s.output;
  EXPECT_EQ(s.output.find("running the sweeps"), std::string::npos) << s.output;
}

}  // namespace
