// `ahtsim anatomy inertia|frames|build` through the CLI: help with examples, JSON output
// checked against the closed form of thesis Eq. 4.4, errors as a non-zero exit.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "io/temp_file.h"
#include "support/run_command.h"

namespace {

using ahtsim::testing::run_cli;

TEST(AnatomyCli, HelpShowsExamples) {
  for (const char* verb : {"inertia", "frames", "build"}) {
    const auto r = run_cli(std::string("anatomy ") + verb + " --help");
    EXPECT_EQ(r.exit_code, 0) << verb;
    EXPECT_NE(r.output.find("Examples:"), std::string::npos) << verb;
  }
}

// The lamb's vertebra segment: m = ρπabh = 1000·π·0.0425·0.03·0.02 = 0.0801106 kg (SPEC §11.3).
TEST(AnatomyCli, InertiaOfThePrimitiveWritesJson) {
  ahtsim_test::TempFile json("i.json");
  const auto r = run_cli("anatomy inertia --elliptic-cylinder 0.0425 0.030 0.020 --density 1000 --json " + json.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("Eq. 4.4"), std::string::npos) << r.output;
  const auto j = nlohmann::json::parse(std::ifstream(json.path()));
  EXPECT_NEAR(j["elliptic_cylinder"]["mass_kg"].get<double>(), 0.0801106, 1e-6);
  EXPECT_NE(run_cli("anatomy inertia --box 1 1 1").exit_code, 0);  // neither density nor mass
}

TEST(AnatomyCli, FramesOfTheSharedMeshExample) {
  if (!std::filesystem::exists(std::string(AHTSIM_SHARED_DATA_DIR) + "/opensim-models/Geometry/cerv3.vtp"))
    GTEST_SKIP() << "shared meshes absent";
  ahtsim_test::TempFile json("f.json");
  const auto r = run_cli("anatomy frames " + std::string(AHTSIM_SOURCE_DIR) + "/examples/anatomy/adult-C3-C7.toml --json " + json.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(std::ifstream(json.path()));
  ASSERT_EQ(j["joints"].size(), 4u);
  // each joint's sagittal projection keeps the in-plane translation and drops t_z
  for (const auto& jt : j["joints"]) {
    EXPECT_EQ(jt["used"]["translation_m"][2].get<double>(), 0.0);
    EXPECT_DOUBLE_EQ(jt["used"]["translation_m"][1].get<double>(), jt["fsu"]["translation_m"][1].get<double>());
  }
}

}  // namespace
