// OpenSim's own example collection (../shared/data/opensim-corpus/models/: the 40 models of
// the opensim-models repository, see ../shared/data/README.md): every model imports and runs
// a short still simulation on Simbody, or is refused with the reason in kRefused; bodies
// shipped with inertias no rigid body has come in with OpenSim 4.1's sphere (values from the
// files, typed in below); and each imported model survives export and import unchanged.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <vector>

#include "ahtsim/engine/engine.h"
#include "ahtsim/error.h"
#include "ahtsim/io/osim/osim_reader.h"
#include "ahtsim/io/osim/osim_writer.h"
#include "ahtsim/model/validate.h"

namespace ahtsim {
namespace {

const std::string kModels = std::string(AHTSIM_SHARED_DATA_DIR) + "/opensim-corpus/models/";

#define SKIP_WITHOUT_CORPUS() \
  if (!std::filesystem::exists(kModels)) GTEST_SKIP() << kModels << " is absent (shared data)"

// Models refused, and why (a part of the message): imported, but not simulated.
const std::map<std::string, std::string> kRefused = {
    {"Models__WristModel__wrist.osim",
     "joint elbow (coordinate elbow_flexion) moves only massless bodies (ulna, radius, rotaxis, auxprfem and 24 more): "
     "the mass matrix is singular"},
};

std::vector<std::string> corpus_files() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(kModels))
    if (e.path().extension() == ".osim") out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

// A still simulation: ground held still, every coordinate from its default value and speed.
// 50 ms at accuracy 1e-4 keeps the 39 runs short (2.3 s in all measured on a quiet core,
// 11 s on a loaded machine; the DynamicJumperModel, with foot contacts, takes longest); the test
// is that each model runs on Simbody, not how accurately (the physics tests do that).
RunResult still_run(const Model& m) {
  Protocol p = Protocol::for_model(m, 0.05);
  p.output_step_s = 0.01;
  SolverOptions o;
  o.accuracy = 1e-4;
  FixedBaseMotion still;
  return make_engine("simbody")->run(m, still, p, o);
}

TEST(OpenSimCorpus, EveryModelImportsAndRunsStillOnSimbodyOrIsRefusedWithItsReason) {
  SKIP_WITHOUT_CORPUS();
  const auto files = corpus_files();
  ASSERT_EQ(files.size(), 40u) << "the corpus README lists 40 models";
  int simulated = 0;
  std::printf("%-84s %6s %6s  %s\n", "model", "bodies", "coords", "result");
  for (const auto& file : files) {
    SCOPED_TRACE(file);
    io::OsimImport in;
    ASSERT_NO_THROW(in = io::read_osim_file(kModels + file));
    const Model& m = in.model;
    int coordinates = 0;
    for (const auto& j : m.joints) coordinates += static_cast<int>(j.coordinates.size());
    const auto started = std::chrono::steady_clock::now();
    std::string result;
    auto refused = kRefused.find(file);
    if (refused != kRefused.end()) {
      try {
        still_run(m);
        ADD_FAILURE() << "expected the refusal: " << refused->second;
      } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(refused->second), std::string::npos) << e.what();
        result = std::string("refused: ") + e.what();
      }
    } else {
      const RunResult r = still_run(m);
      ASSERT_TRUE(r.ok) << r.failure;
      ASSERT_FALSE(r.series.time_s.empty());
      EXPECT_NEAR(r.series.time_s.back(), 0.05, 1e-12);
      for (const auto& c : r.series.columns)
        for (double v : c.values) ASSERT_TRUE(std::isfinite(v)) << c.name;
      ++simulated;
      result = "imported, simulated";
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::printf("%-84s %6zu %6d  %s (%.2f s)\n", file.c_str(), m.bodies.size() - 1, coordinates,
                result.substr(0, 160).c_str(), seconds);
  }
  EXPECT_EQ(simulated, 39);
}

// Bodies whose inertia, as the files give it (Ixx Iyy Izz, products zero), violates the
// triangle inequality: OpenSim 4.1 resets each to a sphere of moments |(Ixx, Iyy, Izz)|/√3.
struct ShippedInertia {
  const char* file;
  const char* body;
  std::array<double, 3> moments;
};
const ShippedInertia kInvalidInertias[] = {
    {"Models__Jumper__DynamicJumperModel.osim", "toes_r", {0, 0, 0.001}},
    {"Models__Jumper__DynamicJumperModel.osim", "toes_l", {0, 0, 0.001}},
    {"Models__Leg39__leg39.osim", "toes_r", {0, 0, 0.00090462}},
    {"Models__Leg6Dof9Musc__leg6dof9musc.osim", "toes_r", {0, 0, 0.00090462}},
    {"Models__SoccerKick__SoccerKickingModel.osim", "toes_l", {0, 0, 0.00090462}},
    {"Models__WalkerModel__WalkerModel.osim", "Pelvis", {0.0001, 0.00666667, 0.0001}},
    {"Models__WalkerModel__WalkerModel.osim", "LeftThigh", {0.0001, 0.0001, 0.00104167}},
    {"Models__WalkerModel__WalkerModelTerrain.osim", "RightShank", {0.0001, 0.0001, 0.00104167}},
    {"Tutorials__Estimating_Joint_Reaction_Loads__subject01_simbody_adjusted_StaticOp.osim", "toes_r",
     {9.659e-05, 0.00019318, 0.00096588}},
};

TEST(OpenSimCorpus, ShippedInvalidInertiasBecomeOpenSimsSphereWithAWarning) {
  SKIP_WITHOUT_CORPUS();
  for (const auto& s : kInvalidInertias) {
    SCOPED_TRACE(std::string(s.file) + " " + s.body);
    const io::OsimImport in = io::read_osim_file(kModels + s.file);
    const int b = in.model.find_body(s.body);
    ASSERT_GE(b, 0);
    const auto& I = in.model.bodies[b].inertia_kgm2;
    const auto& v = s.moments;
    const double sphere = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) / std::sqrt(3.0);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(I[i], sphere, 1e-15 * sphere) << i;
    for (int i = 3; i < 6; ++i) EXPECT_EQ(I[i], 0.0);
    EXPECT_NE(in.warning().find(std::string("body ") + s.body + " has an invalid inertia"), std::string::npos);
  }
}

TEST(OpenSimCorpus, ImportedModelsComeBackIdenticalThroughExport) {
  SKIP_WITHOUT_CORPUS();
  for (const auto& file : corpus_files()) {
    SCOPED_TRACE(file);
    const Model first = io::read_osim_file(kModels + file).model;
    const std::string once = io::format_osim(first);
    const Model second = io::parse_osim(once, "again-" + file).model;
    EXPECT_EQ(io::format_osim(second), once);
  }
}

}  // namespace
}  // namespace ahtsim
