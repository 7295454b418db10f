// `ahtsim anatomy register|average` as a user meets them: help with an example, JSON that
// matches the library's truth (Kabsch placement of cerv3 onto cerv3sm), an honest non-zero
// exit for a failed registration, the mean mesh written and read back, and bad files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "ahtsim/anatomy/mesh_geometry.h"
#include "ahtsim/anatomy/registration.h"
#include "ahtsim/io/mesh_file.h"
#include "io/temp_file.h"
#include "support/run_command.h"

namespace {

using ahtsim::testing::run_cli;
using ahtsim_test::TempFile;

const std::string kGeometry = std::string(AHTSIM_SHARED_DATA_DIR) + "/opensim-models/Geometry/";
#define REQUIRE_GEOMETRY()                                                                          \
  if (!std::filesystem::exists(kGeometry)) GTEST_SKIP() << "shared meshes not found at " << kGeometry

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

TEST(AnatomyCli, HelpShowsExamples) {
  for (const std::string verb : {"register", "average"}) {
    const auto r = run_cli("anatomy " + verb + " --help");
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_NE(r.output.find("ahtsim anatomy " + verb + " "), std::string::npos) << r.output;
  }
}

TEST(AnatomyCli, RegisterWritesTheKabschPlacementAsJson) {
  REQUIRE_GEOMETRY();
  TempFile json("reg.json"), moved("moved.vtp");
  const auto r = run_cli("anatomy register " + kGeometry + "cerv3.vtp " + kGeometry + "cerv3sm.obj --method plane --out-json " +
                         json.path() + " --out-mesh " + moved.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("icp point-to-plane: converged"), std::string::npos) << r.output;
  const auto j = read_json(json.path());
  const auto c3 = ahtsim::io::read_mesh(kGeometry + "cerv3.vtp");
  const auto truth = ahtsim::anatomy::register_known_correspondences(c3.vertices_m, ahtsim::io::read_mesh(kGeometry + "cerv3sm.vtp").vertices_m);
  EXPECT_TRUE(j["converged"].get<bool>());
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(j["translation_m"][i].get<double>(), truth.translation_m()[i], 1e-6);
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(j["transform_matrix"][i][k].get<double>(), truth.matrix()(i, k), 1e-4);
  const auto m = ahtsim::io::read_mesh(moved.path());
  EXPECT_LT(((truth.transform * c3.vertices_m) - m.vertices_m).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(AnatomyCli, RegisterFromABadStartExitsNonZeroAndSaysWhy) {
  REQUIRE_GEOMETRY();
  const auto r = run_cli("anatomy register " + kGeometry + "cerv4.vtp " + kGeometry + "cerv4.vtp --init 0 0 0 170 0 0 --max-iterations 100");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("NOT CONVERGED"), std::string::npos) << r.output;
}

TEST(AnatomyCli, AverageWritesTheMeanMeshAndSpreads) {
  REQUIRE_GEOMETRY();
  TempFile mean("mean.obj"), json("mean.json");
  std::string meshes;
  for (int c = 2; c <= 6; ++c) meshes += kGeometry + "cerv" + std::to_string(c) + ".vtp ";
  const auto r = run_cli("anatomy average " + meshes + "--out " + mean.path() + " --json " + json.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("per-vertex spread"), std::string::npos) << r.output;
  const auto j = read_json(json.path());
  EXPECT_EQ(j["spread_m"].size(), 142u);
  EXPECT_EQ(j["inputs"].size(), 5u);
  const auto m = ahtsim::io::read_mesh(mean.path());
  EXPECT_EQ(m.vertex_count(), 142);
  EXPECT_EQ(ahtsim::anatomy::edges_not_shared_by_two_triangles(m), 0);
}

TEST(AnatomyCli, BadMeshFileGivesAClearError) {
  TempFile bad("bad.vtp", "<VTKFile type=\"PolyData\"><PolyData><Piece NumberOfPoints=\"3\">\n</PolyData></VTKFile>");
  const auto r = run_cli("anatomy register " + bad.path() + " " + bad.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(bad.path() + ":2: not well-formed XML"), std::string::npos) << r.output;
}

}  // namespace
