// The measured base motion of an identification file from an OpenSim motion file (e.g. an
// IK result, docs/identification.md): the same torso motion written as a CSV pose and as a .mot (rotation
// in degrees, io/sto_file.h's writer) must drive the identification identically — the same
// base spline (SPEC §5.1), the same residuals — and bad column names or formats are errors
// naming the file and the column.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "ahtsim/error.h"
#include "ahtsim/identify/simulation_objective.h"
#include "ahtsim/tools/identify_tool.h"
#include "ahtsim/tools/synthetic.h"
#include "ahtsim/io/base_motion_storage.h"
#include "ahtsim/io/csv_file.h"
#include "ahtsim/io/identification_file.h"
#include "ahtsim/io/identification_inputs.h"
#include "ahtsim/io/sto_file.h"
#include "../io/temp_file.h"
#include "support/phantom_identification.h"

namespace ahtsim::identify {
namespace {

namespace fs = std::filesystem;

// A small phantom identification (1.2 s of synthetic data at 100 Hz, window 0.5–1.0 s);
// `base` is the body of its [base_motion] section.
std::string identification_text(const std::string& base) {
  return R"(format = "ahtsim-identify/1"
name = "small"
model = "phantom-200g"
[solver]
accuracy = 1e-10
[base_motion]
)" + base + R"(
cutoff_hz = 12.0
)" + ahtsim_test::phantom_imu_data_section() + R"([window]
start_s = 0.5
end_s = 1.0
[[parameters]]
name = "stiffness"
lower = 0.5
upper = 20.0
starts = [3.0]
[synthetic]
truth = { stiffness = 3.81 }
rate_hz = 100.0
duration_s = 1.2
seed = 1
)" + ahtsim_test::synthetic_shake_recipe();
}

const char* kMotBase = "file = \"base.mot\"\ncolumns = { x = \"torso_tx\", y = \"torso_ty\", pitch = \"torso_rz\" }";

class MeasuredBaseMotion : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / (std::string("ahtsim_mbm_") + info->name() + "_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  Identification write(const std::string& base, const std::string& name) {
    const std::string p = (dir_ / name).string();
    std::ofstream(p) << identification_text(base);
    return io::read_identification_file(p);
  }
  // The CSV identification with its synthetic data, and base.mot holding the CSV's pose with
  // the rotation in `in_degrees` (columns torso_tx, torso_ty, torso_rz).
  Identification csv_with_mot(bool in_degrees) {
    const Identification csv = write("file = \"base.csv\"", "csv.toml");
    tools::write_synthetic_data(csv);
    const TimeSeries pose = io::read_planar_pose_csv(csv.base_motion_file);
    TimeSeries mot;
    mot.time_s = pose.time_s;
    const double to_unit = in_degrees ? 180.0 / M_PI : 1.0;
    mot.columns = {{"torso_tx", "m", pose.columns[0].values}, {"torso_ty", "m", pose.columns[1].values},
                   {"torso_rz", in_degrees ? "deg" : "rad", pose.columns[2].values}};
    for (double& v : mot.columns[2].values) v *= to_unit;
    io::write_sto(mot, (dir_ / "base.mot").string(), "torso_ik", in_degrees);
    return csv;
  }
  fs::path dir_;
};

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

TEST_F(MeasuredBaseMotion, MotInDegreesGivesTheSameSplineAndObjectiveAsTheCsv) {
  const Identification csv = csv_with_mot(true);
  const Identification mot = write(kMotBase, "mot.toml");
  EXPECT_EQ(mot.base_motion_file, (dir_ / "base.mot").string());
  ASSERT_TRUE(mot.base_columns.has_value());
  EXPECT_EQ((*mot.base_columns)[2], "torso_rz");

  const SimulationObjective a = tools::prepare_objective(csv), b = tools::prepare_objective(mot);
  // The same spline (SPEC §5.1): the degrees → radians round trip costs at most an ulp or so.
  EXPECT_EQ(a.base_motion().lambda(), b.base_motion().lambda());
  for (double t = 0.0; t <= 1.2; t += 0.05) {
    const auto pa = a.base_motion().at(t), pb = b.base_motion().at(t);
    EXPECT_NEAR(pa.position.x_m, pb.position.x_m, 1e-14) << t;
    EXPECT_NEAR(pa.position.pitch_rad, pb.position.pitch_rad, 1e-14) << t;
    EXPECT_NEAR(pa.acceleration.pitch_rad, pb.acceleration.pitch_rad, 1e-9 * (1 + std::abs(pa.acceleration.pitch_rad))) << t;
  }
  // The same simulated channels and objective at two parameter values. Not bit for bit: the
  // inputs differ by rounding (degrees → radians), which can flip an adaptive step of the
  // integrator; at accuracy 1e-10 (above) the channels agree to 1e-7 of their largest
  // residual (at the default 1e-7 they differ by ~5e-6, the integrator's tolerance level).
  for (double k : {3.0, 6.0}) {
    std::vector<double> ra, rb;
    ASSERT_TRUE(a.evaluate({k}, ra));
    ASSERT_TRUE(b.evaluate({k}, rb));
    ASSERT_EQ(ra.size(), rb.size());
    double fa = 0, fb = 0, diff = 0;
    for (size_t i = 0; i < ra.size(); ++i) fa += ra[i] * ra[i], fb += rb[i] * rb[i], diff = std::max(diff, std::abs(ra[i] - rb[i]));
    EXPECT_GT(fa, 0.0);
    EXPECT_LE(diff, 1e-7 * max_abs(ra)) << "k = " << k;
    EXPECT_NEAR(fa, fb, 1e-8 * fa) << "k = " << k;
  }
}

TEST_F(MeasuredBaseMotion, RadiansWhenTheHeaderSaysInDegreesNo) {
  csv_with_mot(false);
  const Identification csv = write("file = \"base.csv\"", "csv.toml");
  const Identification mot = write(kMotBase, "mot.toml");
  const auto a = measured_base_motion(csv, io::read_base_poses(csv)), b = measured_base_motion(mot, io::read_base_poses(mot));
  for (double t = 0.1; t <= 1.2; t += 0.1) EXPECT_NEAR(a->at(t).position.pitch_rad, b->at(t).position.pitch_rad, 1e-15) << t;
  // The default columns (those ending _tx, _ty, _rz) and an explicit format on any file name.
  fs::copy_file(dir_ / "base.mot", dir_ / "base.ik");
  const Identification ik = write("file = \"base.ik\"\nformat = \"mot\"", "ik.toml");
  const auto c = measured_base_motion(ik, io::read_base_poses(ik));
  EXPECT_NEAR(a->at(0.7).position.y_m, c->at(0.7).position.y_m, 1e-15);
}

TEST_F(MeasuredBaseMotion, BadColumnsAndFormatsNameTheFileAndTheColumn) {
  csv_with_mot(true);
  const Identification bad = write("file = \"base.mot\"\ncolumns = { x = \"torso_tx\", y = \"torso_ty\", pitch = \"pelvis_tilt\" }", "bad.toml");
  const std::string e = ahtsim_test::error_of([&] { tools::prepare_objective(bad); });
  EXPECT_NE(e.find("bad.toml"), std::string::npos) << e;
  EXPECT_NE(e.find("base.mot"), std::string::npos) << e;
  EXPECT_NE(e.find("'pelvis_tilt' is not in the file (it has: torso_tx, torso_ty, torso_rz)"), std::string::npos) << e;

  auto parse_error = [&](const std::string& base) {
    return ahtsim_test::error_of([&] { io::parse_identification(identification_text(base), "id.toml"); });
  };
  const std::string on_csv = parse_error("file = \"base.csv\"\ncolumns = { x = \"a\", y = \"b\", pitch = \"c\" }");
  EXPECT_NE(on_csv.find("base_motion.columns"), std::string::npos) << on_csv;
  EXPECT_NE(on_csv.find(".mot/.sto files only"), std::string::npos) << on_csv;
  const std::string no_pitch = parse_error("file = \"base.mot\"\ncolumns = { x = \"a\", y = \"b\" }");
  EXPECT_NE(no_pitch.find("base_motion.columns.pitch"), std::string::npos) << no_pitch;
  const std::string list = parse_error("file = \"base.mot\"\ncolumns = [\"a\", \"b\", \"c\"]");
  EXPECT_NE(list.find("must be a table { x ="), std::string::npos) << list;
  const std::string format = parse_error("file = \"base.mot\"\nformat = \"c3d\"");
  EXPECT_NE(format.find("base_motion.format"), std::string::npos) << format;
  EXPECT_NE(format.find("\"c3d\" is not csv, mot or sto"), std::string::npos) << format;
  const std::string extension = parse_error("file = \"base.txt\"");
  EXPECT_NE(extension.find("base_motion.file"), std::string::npos) << extension;
  EXPECT_NE(extension.find("base.txt"), std::string::npos) << extension;
}

TEST_F(MeasuredBaseMotion, SynthesizeWritesAMotInDegreesThatReadsBackAsThePose) {
  const Identification id = write("file = \"synthetic.mot\"", "synthetic.toml");
  tools::write_synthetic_data(id);
  const io::StorageFile f = io::read_storage(id.base_motion_file);
  EXPECT_EQ(f.in_degrees, std::optional<bool>(true));
  ASSERT_EQ(f.series.columns.size(), 3u);
  EXPECT_EQ(f.series.columns[2].name, "base_rz");
  const TimeSeries truth = tools::synthetic_base_pose(id.synthetic);
  const TimeSeries read = io::read_planar_pose(id.base_motion_file, std::nullopt);
  ASSERT_EQ(read.rows(), truth.rows());
  for (size_t r = 0; r < truth.rows(); r += 7) {
    EXPECT_NEAR(read.columns[0].values[r], truth.columns[0].values[r], 1e-15);
    EXPECT_NEAR(read.columns[2].values[r], truth.columns[2].values[r], 1e-15);
    // Independent of the writer: the file's number is the angle in degrees.
    EXPECT_NEAR(f.series.columns[2].values[r], truth.columns[2].values[r] * 180.0 / M_PI, 1e-12);
  }
}

}  // namespace
}  // namespace ahtsim::identify
