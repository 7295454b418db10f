// The engine option as a user meets it (`--engine`, a study file's `[solver] engine`):
// `spatial` names the spatial chain engine for any model it takes, planar ones included; a
// model or shaker it cannot run is refused with the option and value named, before any
// output is written.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/run_command.h"
#include "support/temp_dir_test.h"

namespace {

namespace fs = std::filesystem;

using Result = ahtsim::testing::CommandResult;
Result run(const std::string& args) { return ahtsim::testing::run_cli(args); }

class EngineCli : public ahtsim::testing::TempDirTest {
 protected:
  EngineCli() : TempDirTest("engine_cli") {}
  nlohmann::json summary(const std::string& out) const {
    std::ifstream in(out + "/summary.json");
    return nlohmann::json::parse(in);
  }
};

const std::string kSource = AHTSIM_SOURCE_DIR;

double rel(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

// A planar model on `--engine spatial` runs on the spatial chain engine and gives the
// `--engine chain` (planar chain engine) run: the two integrate the same dynamics with CVODE
// at the same accuracy, so they differ by integration error only. The bound is
// SpatialVsPlanar.ShippedPlanarModelsGiveThePlanarChainEnginesRuns' (1e-4 at accuracy 1e-8).
TEST_F(EngineCli, SpatialRunsAPlanarModelAndGivesTheChainEnginesPeaks) {
  const std::string common = "simulate --model infant-4.5mo --duration 1 --accuracy 1e-8 --out ";
  const std::string spatial = (dir_ / "spatial").string(), chain = (dir_ / "chain").string();
  Result r = run(common + spatial + " --engine spatial");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run(common + chain + " --engine chain");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto s = summary(spatial), c = summary(chain);
  EXPECT_EQ(s.at("engine"), "spatial");
  EXPECT_EQ(s.at("engine_note"), "spatial (requested)");
  EXPECT_EQ(c.at("engine"), "chain");
  for (const char* key : {"peak_angular_velocity_rad_per_s", "peak_angular_acceleration_rad_per_s2", "max_contact_force_N"}) {
    const double a = s.at(key).get<double>(), b = c.at(key).get<double>();
    EXPECT_GT(b, 0) << key;
    EXPECT_LT(rel(a, b), 1e-4) << key << ": spatial " << a << ", chain " << b;
  }
}

// Refusals name the option and its value and write nothing.
TEST_F(EngineCli, SpatialRefusesWhatItCannotRunNamingTheOption) {
  struct Case {
    std::string args;
    std::vector<std::string> says;
  };
  const std::string qlv = kSource + "/examples/models/infant-4.5mo-qlv.toml";
  const std::vector<Case> cases = {
      // QLV laws carry internal states (SPEC §14.4) the spatial engine does not integrate.
      {"simulate --model " + qlv + " --engine spatial --duration 0.2",
       {"--engine spatial", "infant-4.5mo-qlv", "internal states", "simbody or auto"}},
      // The torque-driven shaker couples the arm to the infant (SPEC §14.1): planar chain or Simbody.
      {"simulate --engine spatial --duration 0.2 --shaker " + kSource + "/examples/shakers/torque-harmonic-4.5mo.toml",
       {"--engine spatial", "torque-driven", "--engine chain, simbody or auto"}},
      {"simulate --engine spatail --duration 0.2", {"--engine", "spatail", "spatial"}},
  };
  for (const Case& c : cases) {
    const std::string out = (dir_ / "refused").string();
    const Result r = run(c.args + " --out " + out);
    EXPECT_NE(r.exit_code, 0) << c.args;
    for (const auto& s : c.says) EXPECT_NE(r.output.find(s), std::string::npos) << c.args << " should say '" << s << "': " << r.output;
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
}

// A study file's `[solver] engine = "spatial"`: taken for a planar model (the store records
// it), refused for a model the engine cannot run with the file, the field and the value named.
TEST_F(EngineCli, StudyFilesTakeSpatialAndRefuseAModelItCannotRun) {
  const std::string study = kSource + "/examples/studies/e-filtered-4.5mo.toml";
  const std::string store = (dir_ / "spatial.sqlite").string();
  Result r = run("study run " + study + " --trials 2 --threads 1 --set solver.engine=spatial --store " + store);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run("study summary " + store);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("engine spatial"), std::string::npos) << r.output;

  const std::string refused = (dir_ / "refused.sqlite").string();
  r = run("study run " + study + " --trials 1 --threads 1 --set solver.engine=spatial --set model=" + kSource +
          "/examples/models/infant-4.5mo-qlv.toml --store " + refused);
  EXPECT_NE(r.exit_code, 0) << r.output;
  for (const char* s : {"e-filtered-4.5mo.toml: [solver] engine = spatial", "infant-4.5mo-qlv", "internal states"})
    EXPECT_NE(r.output.find(s), std::string::npos) << "should say '" << s << "': " << r.output;
  EXPECT_FALSE(fs::exists(refused));

  r = run("study run " + study + " --trials 1 --set solver.engine=planar --store " + refused);
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("solver.engine: \"planar\" is not auto, chain, spatial or simbody"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(refused));
}

}  // namespace
