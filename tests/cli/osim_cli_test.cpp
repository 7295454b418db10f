// `ahtsim model show|export` and `ahtsim simulate` on OpenSim model files.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/run_command.h"
#include "support/temp_dir_test.h"

namespace {

namespace fs = std::filesystem;
using ahtsim::testing::run_cli;

class OsimCli : public ahtsim::testing::TempDirTest {
 protected:
  OsimCli() : TempDirTest("osimcli") {}
};

const std::string kShared = std::string(AHTSIM_SHARED_DATA_DIR) + "/opensim-models/";

TEST_F(OsimCli, ShowPrintsTheImportAndOneWarning) {
  if (!fs::exists(kShared + "arm26.osim")) GTEST_SKIP() << "shared OpenSim models absent";
  const auto r = run_cli("model show " + kShared + "arm26.osim");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("r_shoulder"), std::string::npos);
  EXPECT_NE(r.output.find("general (custom) joint"), std::string::npos);
  size_t warnings = 0;
  for (size_t p = r.output.find("warning:"); p != std::string::npos; p = r.output.find("warning:", p + 1)) ++warnings;
  EXPECT_EQ(warnings, 1u) << r.output;
}

TEST_F(OsimCli, ExportedInfantSimulatesFromItsOsimFile) {
  const std::string osim = path("infant.osim");
  auto r = run_cli("model export infant-4.5mo --format osim --out " + osim);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_cli("simulate --model " + osim + " --duration 0.3 --out " + path("out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(path("out") + "/summary.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["model"]["name"], "infant-4.5mo");
  EXPECT_GT(j["peak_angular_velocity_rad_per_s"].get<double>(), 0.0);
}

TEST_F(OsimCli, SimulateImported3dModelFallsBackToSimbodyAndRecordsTheOsimText) {
  if (!fs::exists(kShared + "arm26.osim")) GTEST_SKIP() << "shared OpenSim models absent";
  const auto r = run_cli("simulate --model " + kShared + "arm26.osim --still --head r_humerus --duration 0.2 --out " + path("out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(path("out") + "/summary.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["engine"], "simbody");
  EXPECT_NE(j["engine_note"].get<std::string>().find("the chain engine cannot take this model"), std::string::npos);
  EXPECT_EQ(j["model"]["model_file_format"], "osim");
  EXPECT_EQ(j["base_motion"], "fixed base");
}

TEST_F(OsimCli, BadOsimFileIsAClearErrorAndNonZeroExit) {
  const std::string bad = path("bad.osim");
  std::ofstream(bad) << "<OpenSimDocument>\n<Model name=\"m\">\n<BodySet>\n</Model>\n";
  const auto r = run_cli("model show " + bad);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("bad.osim:4: malformed XML"), std::string::npos) << r.output;
}

}  // namespace
