// Identification files: bad files (unknown parameter, lower > upper, start outside the bounds,
// missing data file, ...) give errors naming the file and field, and `ahtsim identify` then
// writes nothing.
#include "ahtsim/io/identification_file.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "ahtsim/error.h"
#include "ahtsim/identify/simulation_objective.h"
#include "ahtsim/tools/synthetic.h"
#include "ahtsim/io/csv_file.h"
#include "ahtsim/tools/identify_tool.h"
#include "../io/temp_file.h"
#include "../support/run_command.h"
#include "support/phantom_identification.h"

namespace ahtsim::identify {
namespace {

namespace fs = std::filesystem;

// A small valid file (phantom, 1 s of synthetic data) whose data live beside it.
std::string small_file(const std::string& parameter = "stiffness", const std::string& bounds = "lower = 0.5\nupper = 20.0",
                       const std::string& starts = "[2.0, 6.0]") {
  return R"(format = "ahtsim-identify/1"
name = "small"
model = "phantom-200g"
[base_motion]
file = "base.csv"
cutoff_hz = 12.0
)" + ahtsim_test::phantom_imu_data_section(false) + R"([window]
start_s = 0.5
end_s = 1.0
[[parameters]]
name = ")" + parameter + "\"\n" + bounds + "\nstarts = " + starts + R"(
[synthetic]
truth = { stiffness = 3.81 }
rate_hz = 100.0
duration_s = 1.2
seed = 1
)" + ahtsim_test::synthetic_shake_recipe();
}

std::string message(const std::function<void()>& f) { return ahtsim_test::error_of(f); }

class IdentificationFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / (std::string("ahtsim_idfile_") + info->name() + "_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& text, const std::string& name = "id.toml") {
    const std::string p = (dir_ / name).string();
    std::ofstream(p) << text;
    return p;
  }
  fs::path dir_;
};

TEST_F(IdentificationFile, ParsesAndResolvesPathsAgainstTheFile) {
  const std::string path = write(small_file());
  const Identification id = io::read_identification_file(path);
  EXPECT_EQ(id.model, "phantom-200g");
  EXPECT_EQ(id.base_motion_file, (dir_ / "base.csv").string());
  EXPECT_EQ(id.starts(), 2);
  EXPECT_EQ(id.start(1), std::vector<double>{6.0});
  EXPECT_EQ(*id.base_cutoff_hz, 12.0);
}

TEST_F(IdentificationFile, BadFilesNameTheField) {
  const std::string lower_above = message([&] { io::parse_identification(small_file("stiffness", "lower = 5.0\nupper = 1.0"), "id.toml"); });
  EXPECT_NE(lower_above.find("id.toml"), std::string::npos) << lower_above;
  EXPECT_NE(lower_above.find("must be below upper"), std::string::npos) << lower_above;
  const std::string outside = message([&] { io::parse_identification(small_file("stiffness", "lower = 0.5\nupper = 20.0", "[2.0, 30.0]"), "id.toml"); });
  EXPECT_NE(outside.find("start 30.0 lies outside the bounds [0.5, 20.0]"), std::string::npos) << outside;
  const std::string typo = message([&] { io::parse_identification(small_file() + "\n[fit]\nmax_iteration = 3\n", "id.toml"); });
  EXPECT_NE(typo.find("max_iteration"), std::string::npos) << typo;
  const std::string no_smoothing = message([&] {
    std::string t = small_file();
    t.replace(t.find("cutoff_hz = 12.0"), 16, "");
    io::parse_identification(t, "id.toml");
  });
  EXPECT_NE(no_smoothing.find("cutoff_hz"), std::string::npos) << no_smoothing;
}

TEST_F(IdentificationFile, UnknownParameterAndMissingDataFailWhenPrepared) {
  const Identification good = io::read_identification_file(write(small_file()));
  const std::string missing = message([&] { tools::prepare_objective(good); });
  EXPECT_NE(missing.find("does not exist"), std::string::npos) << missing;
  EXPECT_NE(missing.find("base.csv"), std::string::npos) << missing;
  tools::write_synthetic_data(good);
  EXPECT_NO_THROW(tools::prepare_objective(good));
  const Identification unknown = io::read_identification_file(write(small_file("stifness"), "unknown.toml"));
  const std::string u = message([&] { tools::prepare_objective(unknown); });
  EXPECT_NE(u.find("parameters[0] (stifness)"), std::string::npos) << u;
  EXPECT_NE(u.find("unknown.toml"), std::string::npos) << u;
  fs::remove(dir_ / "imu.csv");
  const std::string no_imu = message([&] { tools::prepare_objective(good); });
  EXPECT_NE(no_imu.find("imu.csv"), std::string::npos) << no_imu;
  EXPECT_NE(no_imu.find("data.file"), std::string::npos) << no_imu;
}

// negate = true (io/imu_data_section.h): the file holds minus the channel; synthesized and
// read back, the objective is the same as without it.
TEST_F(IdentificationFile, NegatedChannelIsMinusTheFileColumn) {
  std::string negated = small_file();
  negated.replace(negated.find("sigma = 0.1"), 11, "sigma = 0.1\nnegate = true");
  negated.replace(negated.find("imu.csv"), 7, "imu_negated.csv");
  const Identification plain = io::read_identification_file(write(small_file()));
  const Identification minus = io::read_identification_file(write(negated, "negated.toml"));
  ASSERT_TRUE(minus.channels[0].negate);
  tools::write_synthetic_data(plain);
  tools::write_synthetic_data(minus);
  const TimeSeries a = io::read_csv_time_series(plain.data_file), b = io::read_csv_time_series(minus.data_file);
  ASSERT_EQ(a.rows(), b.rows());
  for (size_t r = 0; r < a.rows(); ++r) EXPECT_EQ(b.columns[0].values[r], -a.columns[0].values[r]);
  std::vector<double> ra, rb;
  ASSERT_TRUE(tools::prepare_objective(plain).evaluate({3.0}, ra));
  ASSERT_TRUE(tools::prepare_objective(minus).evaluate({3.0}, rb));
  EXPECT_EQ(ra, rb);
}

TEST_F(IdentificationFile, CliWritesNothingForABadFile) {
  const fs::path out = dir_ / "out";
  const std::string bad = write(small_file("stiffness", "lower = 0.5\nupper = 20.0", "[2.0, 30.0]"));
  auto r = testing::run_cli("identify " + bad + " --out " + out.string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("lies outside the bounds"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
  const std::string missing = write(small_file(), "missing.toml");  // data files not written
  r = testing::run_cli("identify " + missing + " --out " + out.string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("does not exist"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
  r = testing::run_cli("sensitivity " + missing + " --out " + out.string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace ahtsim::identify
