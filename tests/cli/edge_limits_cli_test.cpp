// Input validation at the edge, as a user meets it: a study file whose age
// is unknown (refused before any store or trial, so the corrected file runs on the same
// store path), an identification resampling above its data's rate, and the step and
// wall-time limits of `reference-shakes` and `study run` (a study trial over the limit is
// stored as failed, with the limit in its reason).
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "ahtsim/study/store.h"
#include "ahtsim/study/trial.h"
#include "support/run_command.h"
#include "support/small_study.h"
#include "support/temp_dir_test.h"

namespace {

namespace fs = std::filesystem;
using Result = ahtsim::testing::CommandResult;
Result run(const std::string& args) { return ahtsim::testing::run_cli(args); }

class EdgeLimitsCli : public ahtsim::testing::TempDirTest {
 protected:
  EdgeLimitsCli() : TempDirTest("edge_limits") {}
};

// One line "ahtsim: error: …" with every needle, exit code 2.
void expect_error(const Result& r, std::initializer_list<std::string> needles) {
  EXPECT_EQ(r.exit_code, 2) << r.output;
  const size_t at = r.output.find("ahtsim: error: ");
  ASSERT_NE(at, std::string::npos) << r.output;
  const std::string line = r.output.substr(at, r.output.find('\n', at) - at);
  for (const auto& n : needles) EXPECT_NE(line.find(n), std::string::npos) << "no '" << n << "' in: " << line;
  EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
}

std::string with_age(std::string text, const std::string& age) {
  const std::string key = "age = \"4.5mo\"";
  text.replace(text.find(key), key.size(), "age = \"" + age + "\"");
  return text;
}

TEST_F(EdgeLimitsCli, AStudyWithAnUnknownAgeIsRefusedBeforeAnyStoreOrTrial) {
  const std::string good = ahtsim::testing::small_study_text("age-check", 2, 7, 0.2);
  const std::string file = write("study.toml", with_age(good, "5mo"));
  const std::string store = path("store.sqlite");
  const Result bad = run("study run " + file + " --threads 1 --store " + store);
  expect_error(bad, {file, "age", "\"5mo\"", "newborn, 4.5mo, 12mo"});
  EXPECT_EQ(bad.output.find("trials "), std::string::npos) << "trials ran:\n" << bad.output;
  EXPECT_FALSE(fs::exists(store)) << "a store was made by the refused run";
  // The corrected file runs on the same store path.
  write("study.toml", good);
  const Result fixed = run("study run " + file + " --threads 1 --store " + store);
  EXPECT_EQ(fixed.exit_code, 0) << fixed.output;
  EXPECT_NE(fixed.output.find("ran 2 trials"), std::string::npos) << fixed.output;
}

TEST_F(EdgeLimitsCli, AStudyDurationBeyondTheLongestRunIsRefusedWhenRead) {
  const std::string file = write("study.toml", ahtsim::testing::small_study_text("long", 2, 7, 1e9));
  const Result r = run("study run " + file + " --threads 1 --store " + path("s.sqlite"));
  expect_error(r, {file, "solver.duration_s", "at most 10000 s"});
  EXPECT_FALSE(fs::exists(path("s.sqlite")));
}

TEST_F(EdgeLimitsCli, StudyTrialsOverTheStepLimitAreStoredAsFailedWithTheirReason) {
  const std::string file = write("study.toml", ahtsim::testing::small_study_text("limited", 3, 7, 0.2));
  const std::string store = path("store.sqlite");
  expect_error(run("study run " + file + " --max-steps 0 --store " + store), {"--max-steps"});
  EXPECT_FALSE(fs::exists(store));
  // 50 steps do not even cover the 2-s settling of the infant: every trial stops at the limit.
  const Result r = run("study run " + file + " --threads 1 --max-steps 50 --store " + store);
  EXPECT_NE(r.output.find("ran 3 trials"), std::string::npos) << r.output;
  // No trial to summarise: the error says how the stored trials failed, with an example.
  expect_error(r, {store, "no trial finished ok", "3 solver failures", "trial 0: ", "50 integrator steps"});
  const ahtsim::study::Store s = ahtsim::study::Store::open_read_only(store);
  const auto trials = s.trials();
  ASSERT_EQ(trials.size(), 3u);
  for (const auto& t : trials) {
    EXPECT_EQ(t.status, ahtsim::study::TrialStatus::kSolverFailed) << t.index;
    EXPECT_NE(t.reason.find("50 integrator steps"), std::string::npos) << t.reason;
    EXPECT_NE(t.reason.find("--max-steps"), std::string::npos) << t.reason;
  }
}

TEST_F(EdgeLimitsCli, ReferenceShakesHaveStepAndWallTimeLimitsAndWriteNothingWhenStopped) {
  const std::string out = path("out");
  const Result r = run("reference-shakes --max-steps 50 --out " + out);
  expect_error(r, {"50 integrator steps", "--max-steps"});
  EXPECT_FALSE(fs::exists(out)) << "outputs written by a stopped run";
  expect_error(run("reference-shakes --max-wall-time 0 --out " + out), {"--max-wall-time"});
  expect_error(run("reference-shakes --max-wall-time nan --out " + out), {"--max-wall-time"});
}

TEST_F(EdgeLimitsCli, AnIdentificationResamplingAboveItsDataRateIsRefusedBeforeTheFit) {
  const std::string examples = std::string(AHTSIM_SOURCE_DIR) + "/examples/identify/";
  std::ifstream in(examples + "lamb1.toml");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  for (const std::string csv : {"lamb1-base.csv", "lamb1-imu.csv"}) {
    const std::string key = "file = \"" + csv + "\"";
    ASSERT_NE(s.find(key), std::string::npos) << key;
    s.replace(s.find(key), key.size(), "file = \"" + examples + csv + "\"");
  }
  const std::string rate = "resample_hz = 100.0";
  ASSERT_NE(s.find(rate), std::string::npos);
  s.replace(s.find(rate), rate.size(), "resample_hz = 1000.0");
  const std::string file = write("lamb1.toml", s);
  const Result r = run("identify " + file + " --out " + path("out"));
  // The recording is sampled at 250 Hz (its header says so; the message gives the rate read).
  expect_error(r, {file, "data.resample_hz = 1000", "250 Hz", "at most 250 Hz"});
  EXPECT_EQ(r.output.find("iteration"), std::string::npos) << "the fit started:\n" << r.output;
  EXPECT_FALSE(fs::exists(path("out")));
}

}  // namespace
