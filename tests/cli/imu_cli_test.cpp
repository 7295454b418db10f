// `ahtsim imu analyze` as a user meets it: a recording in ms and g with a column mapping,
// resampled 250 → 100 Hz, gives the known fundamental, |x|_f0 and contact peaks in the JSON,
// the table and an HTML page whose every chart draws in headless Chromium; bad data is a
// clear error, a non-zero exit, and nothing written.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "support/headless_chromium.h"
#include "support/run_command.h"

namespace {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;

struct Dir {
  fs::path path = fs::temp_directory_path() / ("ahtsim_imu_cli_" + std::to_string(::getpid()) + "_" +
                                               ::testing::UnitTest::GetInstance()->current_test_info()->name());
  Dir() { fs::create_directories(path); }
  ~Dir() { fs::remove_all(path); }
};

// 10 s at 250 Hz, time in ms, accelerations in g, angular velocity in deg/s:
// ax = 1.5 g sin(2π·1.6 t) plus a 24 g contact pulse (Gaussian, σ = 15 ms) at every crest, az = 1 g, wy = 573 deg/s
// (10 rad/s) sin(2π·1.6 t + 1).
std::string recording() {
  std::string out = "# synthetic shake\nt [ms],ax [g],az [g],wy [deg/s],temperature\n";
  for (int i = 0; i < 2500; ++i) {
    const double t = i / 250.0, phase = 1.6 * t - std::floor(1.6 * t);
    const double spike = 24 * std::exp(-0.5 * std::pow((phase - 0.25) / 1.6 / 0.015, 2));
    out += fmt::format("{},{},{},{},21\n", i * 4, 1.5 * std::sin(2 * kPi * 1.6 * t) + spike, 1.0,
                       10 * 180 / kPi * std::sin(2 * kPi * 1.6 * t + 1));
  }
  return out;
}

TEST(ImuCli, AnalyzesAMappedRecordingIntoJsonTableAndPage) {
  const Dir d;
  const fs::path csv = d.path / "rec.csv", json = d.path / "out.json", html = d.path / "out.html";
  std::ofstream(csv) << recording();
  const auto r = ahtsim::testing::run_cli(fmt::format(
      "imu analyze {} --time-column t --time-unit ms --column accel_x=ax --column accel_z=az "
      "--column 'gyro_y=wy[deg/s]' --resample 100 --json {} --html {}",
      csv.string(), json.string(), html.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("fundamental f0 = 1.6000 Hz"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("16 contact peaks"), std::string::npos) << r.output;
  const auto j = nlohmann::json::parse(std::ifstream(json));
  EXPECT_NEAR(j["sample_rate_hz"].get<double>(), 100, 1e-9);
  EXPECT_NEAR(j["fundamental"]["frequency_hz"].get<double>(), 1.6, 1e-3);
  EXPECT_EQ(j["fundamental"]["reference_channel"], "gyro_y");
  EXPECT_NEAR(j["channels"][2]["amplitude_at_f0"].get<double>(), 10, 0.01);   // deg/s → rad/s
  EXPECT_NEAR(j["channels"][1]["mean"].get<double>(), 9.80665, 1e-3);         // g → m/s²
  EXPECT_NEAR(j["resampling"]["cutoff_hz"].get<double>(), 45, 1e-12);
  // 16 pulses of √((25.5 g)² + (1 g)²) = 250.3 m/s² at their centre; the pulse has almost
  // nothing above 40 Hz, so the filter leaves it, and the 10 ms grid samples it at most 5 ms
  // off its centre: ≥ 250.3 · exp(−½ (5/15)²) ≈ 0.946 of it.
  const auto& peaks = j["acceleration_magnitude"]["contact_peaks"];
  ASSERT_EQ(peaks.size(), 16u);
  for (const auto& p : peaks) {
    EXPECT_GT(p["value_mps2"].get<double>(), 0.94 * 250.3);
    EXPECT_LT(p["value_mps2"].get<double>(), 1.002 * 250.3);
  }

  AHTSIM_REQUIRE_CHROMIUM_OR_SKIP();
  const std::string dom = ahtsim::testing::render_dom(html, d.path / "profile");
  auto attribute = [&](const std::string& name) { return ahtsim::testing::dom_attribute(dom, name); };
  EXPECT_EQ(attribute("data-charts-expected"), "time0,time1,time2,time3,spectrum0,spectrum1,spectrum2");
  EXPECT_EQ(attribute("data-charts-drawn"), attribute("data-charts-expected")) << attribute("data-chart-error");
}

TEST(ImuCli, BadDataIsAnErrorAndWritesNothing) {
  const Dir d;
  const fs::path csv = d.path / "rec.csv", json = d.path / "out.json";
  std::ofstream(csv) << "time,ax [g]\n0,1\n0.004,nan\n";
  auto r = ahtsim::testing::run_cli(fmt::format("imu analyze {} --column ax --json {}", csv.string(), json.string()));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find(csv.string() + ":3: column 'ax'"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(json));
  std::ofstream(csv) << "time,ax [g]\n0,1\n0.004,2\n";
  r = ahtsim::testing::run_cli(fmt::format("imu analyze {} --column ay --json {}", csv.string(), json.string()));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("column 'ay': not in the header"), std::string::npos) << r.output;
  r = ahtsim::testing::run_cli(fmt::format("imu analyze {} --json {}", csv.string(), json.string()));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--column"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(json));
}

// The shipped setup file (a synthetic lamb shake) gives the very JSON of the equivalent
// command line, writes into its output folder, and options beside it override it.
TEST(ImuCli, SetupFileGivesTheJsonOfTheEquivalentCommandLine) {
  const Dir d;
  const std::string src = AHTSIM_SOURCE_DIR;
  const std::string setup = src + "/examples/imu/lamb1-shake.toml";
  const std::string csv = (fs::path(src) / "examples/identify/lamb1-imu.csv").lexically_normal().string();
  const fs::path by_setup = d.path / "setup", by_options = d.path / "options", overridden = d.path / "overridden";
  auto r = ahtsim::testing::run_cli(fmt::format("imu analyze {} --out {}", setup, by_setup.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = ahtsim::testing::run_cli(fmt::format("imu analyze {} --column 'a_x=ax[m/s^2]' --column 'a_z=az[m/s^2]' --resample 100 "
                                           "--from 0.6 --to 3.9 --band 0.5,8 --window rectangular --contact-height 180 "
                                           "--contact-prominence 50 --contact-separation 0.1 --json {}",
                                           csv, (by_options / "imu-analysis.json").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto a = nlohmann::json::parse(std::ifstream(by_setup / "imu-analysis.json"));
  const auto b = nlohmann::json::parse(std::ifstream(by_options / "imu-analysis.json"));
  EXPECT_EQ(a["source"], csv);  // the recording found relative to the setup file
  EXPECT_EQ(a, b);
  EXPECT_TRUE(fs::exists(by_setup / "imu-analysis.html"));
  // Independent of the code: the synthetic shake is 1.8 Hz (examples/identify/lamb1.toml).
  EXPECT_NEAR(a["fundamental"]["frequency_hz"].get<double>(), 1.8, 0.05);

  r = ahtsim::testing::run_cli(fmt::format("imu analyze {} --from 1.5 --json {}", setup, (overridden / "x.json").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto c = nlohmann::json::parse(std::ifstream(overridden / "x.json"));
  EXPECT_NEAR(c["window_s"][0].get<double>(), 1.5, 1e-9);
  EXPECT_NEAR(c["window_s"][1].get<double>(), 3.9, 1e-9);  // the setup's, not overridden
}

TEST(ImuCli, BadSetupFileIsAnErrorAndWritesNothing) {
  const Dir d;
  const fs::path setup = d.path / "bad.toml", out = d.path / "out";
  std::ofstream(setup) << "format = \"ahtsim-imu-analysis/1\"\n[data]\nfile = \"rec.csv\"\n[[data.channels]]\n"
                          "name = \"ax\"\nunit = \"m/s^2\"\n[spectrum]\nwindow = \"kaiser\"\n";
  const auto r = ahtsim::testing::run_cli(fmt::format("imu analyze {} --out {}", setup.string(), out.string()));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("bad.toml"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("spectrum.window"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("kaiser"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(ImuCli, HelpHasAnExample) {
  const auto r = ahtsim::testing::run_cli("imu analyze --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("Examples:"), std::string::npos);
  EXPECT_NE(r.output.find("--imu"), std::string::npos);
}

}  // namespace
