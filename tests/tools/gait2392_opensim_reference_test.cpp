// ahtsim's IK tool on OpenSim's Gait2392_Simbody walking pipeline
// (../shared/data/opensim-corpus/gait2392: the scaled subject01_simbody.osim with its scaled
// joints' MultiplierFunctions, 39 markers, the IK setup's weights and coordinate tasks)
// against OpenSim's own IK result for that setup (reference/subject01_walk1_ik_OpenSim.mot,
// an old SIMM-style header, degrees). The reference covers 0.5–4 s, the shipped walk
// 0–2.5 s; the setup's time range is 0.5–2.5 s: 121 frames, all in the reference.
//
// Tolerance, from the measurement (accuracy 1e-5 as the setup asks, as OpenSim solved it):
// the largest difference over every frame is 0.14° (lumbar_rotation) for the rotational
// coordinates and 0.05 mm for the pelvis translations; both solvers stop at the Assembler
// accuracy of 1e-5, so differences of that order are convergence, not modelling. The test
// allows 0.25° and 0.2 mm.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iterator>
#include <map>
#include <set>
#include <sstream>

#include "ahtsim/inverse/model_coordinates.h"
#include "ahtsim/io/atomic_file.h"
#include "ahtsim/io/sto_file.h"

#include "ahtsim/tools/inverse_kinematics_tool.h"
#include "ahtsim/tools/opensim_motion.h"

namespace ahtsim {
namespace {

const std::string kDir = std::string(AHTSIM_SHARED_DATA_DIR) + "/opensim-corpus/gait2392/";

// OpenSim's result in SI units, its time and coordinate columns only: the file also holds
// the experimental markers and both force plates' ground reactions, the plates' columns
// under the same labels (ground_force_vx twice, …), which ahtsim's Storage reader refuses
// as ambiguous; the coordinate columns are unique.
TimeSeries opensim_coordinates(const std::string& path, const Model& model) {
  std::istringstream in(io::read_text_file(path));
  std::set<std::string> keep{"time"};
  for (const auto& slot : inverse::model_coordinates(model)) keep.insert(slot.name);
  std::string text, line;
  bool header = true;
  std::vector<bool> kept;
  while (std::getline(in, line)) {
    std::istringstream cells(line);
    std::vector<std::string> cell{std::istream_iterator<std::string>(cells), std::istream_iterator<std::string>()};
    if (header) {  // the column counts no longer hold
      if (line.rfind("nColumns", 0) != 0 && line.rfind("datacolumns", 0) != 0) text += line + "\n";
      header = line != "endheader";
      continue;
    }
    if (kept.empty())
      for (const auto& c : cell) kept.push_back(keep.count(c) > 0);
    std::string out;
    for (size_t k = 0; k < cell.size() && k < kept.size(); ++k)
      if (kept[k]) out += (out.empty() ? "" : "\t") + cell[k];
    text += out + "\n";
  }
  const io::StorageFile f = io::parse_storage(text, path);
  EXPECT_FALSE(f.in_degrees.has_value());  // the SIMM-style header does not say; its angles are degrees
  return tools::to_radians(f.series, model);
}

TEST(Gait2392OpenSimReference, InverseKinematicsReproducesOpenSimWithinAQuarterDegree) {
  if (!std::filesystem::exists(kDir + "subject01_Setup_IK.xml")) GTEST_SKIP() << kDir << " is absent (shared data)";
  tools::IkToolOptions settings;
  settings.setup = kDir + "subject01_Setup_IK.xml";
  settings.out = "unused.mot";  // nothing is written: write_ik_outputs is not called
  const tools::IkToolRun run = tools::run_ik_tool(settings);
  const TimeSeries& ours = run.solution.coordinates;
  const TimeSeries ref = opensim_coordinates(kDir + "reference/subject01_walk1_ik_OpenSim.mot", run.model);
  ASSERT_EQ(ours.rows(), 121u);
  ASSERT_NEAR(ours.time_s.front(), 0.5, 1e-12);
  ASSERT_NEAR(ours.time_s.back(), 2.5, 1e-12);
  std::map<std::string, bool> rotational;
  for (const auto& slot : inverse::model_coordinates(run.model)) rotational[slot.name] = slot.rotational;
  size_t compared = 0;
  for (size_t c = 0; c < ours.columns.size(); ++c) {
    const std::string& name = ours.columns[c].name;
    const int rc = ref.find(name);
    ASSERT_GE(rc, 0) << name << " is not in OpenSim's result";
    ASSERT_TRUE(rotational.count(name)) << name;
    double worst = 0, worst_t = 0;
    size_t k = 0;
    for (size_t r = 0; r < ours.rows(); ++r) {
      while (k < ref.rows() && ref.time_s[k] < ours.time_s[r] - 1e-9) ++k;
      ASSERT_LT(k, ref.rows());
      ASSERT_NEAR(ref.time_s[k], ours.time_s[r], 1e-9) << "OpenSim's frames are the walk's frames";
      const double d = std::abs(ours.columns[c].values[r] - ref.columns[rc].values[k]);
      if (d > worst) worst = d, worst_t = ours.time_s[r];
    }
    if (rotational[name]) {
      EXPECT_LT(worst * 180 / M_PI, 0.25) << name << " at t = " << worst_t << " s";
      std::printf("  %-18s largest difference %.4f deg (t = %.3f s)\n", name.c_str(), worst * 180 / M_PI, worst_t);
    } else {
      EXPECT_LT(worst, 0.2e-3) << name << " at t = " << worst_t << " s";
      std::printf("  %-18s largest difference %.4f mm (t = %.3f s)\n", name.c_str(), worst * 1e3, worst_t);
    }
    ++compared;
  }
  EXPECT_EQ(compared, 23u);  // every coordinate of gait2392
}

}  // namespace
}  // namespace ahtsim
