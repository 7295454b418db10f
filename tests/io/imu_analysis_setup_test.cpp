// Setup files of `ahtsim imu analyze` (io/imu_analysis_setup.h): every field read, paths
// relative to the setup file, and bad fields are errors naming the file, the field and the value.
// The shipped setup (examples/imu/lamb1-shake.toml) gives the README's figure, checked against
// the synthetic recording's truth: the recipe's shaking frequency, the noise-free |a| of the
// model that made it at the same instants, the accelerometer's saturation, and thesis Tables
// 5.1/5.2.
#include "ahtsim/io/imu_analysis_setup.h"

#include <cmath>

#include <gtest/gtest.h>

#include "ahtsim/identify/simulation_objective.h"
#include "ahtsim/io/identification_file.h"
#include "ahtsim/tools/identify_tool.h"
#include "ahtsim/tools/imu_analyze_tool.h"
#include "../io/temp_file.h"

namespace ahtsim::io {
namespace {

const char* kSetup = R"(format = "ahtsim-imu-analysis/1"
name = "shake"
[data]
file = "../rec/shake.csv"
time_column = "t"
time_unit = "ms"
resample_hz = 100.0
[[data.channels]]
name = "ax"
column = "acc_x"
unit = "g"
[[data.channels]]
name = "wy"
column = "gyr_y"
unit = "deg/s"
negate = true
[window]
start_s = 1.5
end_s = 9.0
[spectrum]
band_hz = [1.0, 4.0]
reference = "wy"
window = "hann"
[contact]
min_height_mps2 = 150.0
min_prominence_mps2 = 40.0
min_separation_s = 0.2
[output]
folder = "out/shake"
)";

std::string error(const std::string& from, const std::string& to) {
  std::string text = kSetup;
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  return ahtsim_test::error_of([&] { parse_imu_analysis_setup(text, "/data/setups/shake.toml"); });
}

TEST(ImuAnalysisSetup, ReadsEveryFieldWithPathsRelativeToTheFile) {
  const ImuAnalysisSetup s = parse_imu_analysis_setup(kSetup, "/data/setups/shake.toml");
  EXPECT_EQ(s.name, "shake");
  EXPECT_EQ(s.options.recording, "/data/rec/shake.csv");
  EXPECT_EQ(s.output_folder, std::optional<std::string>("/data/setups/out/shake"));
  const auto& m = s.options.mapping;
  EXPECT_EQ(m.time_column, "t");
  EXPECT_EQ(m.time_unit, "ms");
  ASSERT_EQ(m.columns.size(), 2u);
  EXPECT_EQ(m.columns[0].file_column, "acc_x");
  EXPECT_EQ(m.columns[0].channel, "ax");
  EXPECT_EQ(m.columns[0].unit, "g");
  EXPECT_FALSE(m.columns[0].negate);
  EXPECT_TRUE(m.columns[1].negate);
  EXPECT_EQ(m.window_start_s, std::optional<double>(1.5));
  EXPECT_EQ(m.window_end_s, std::optional<double>(9.0));
  const auto& o = s.options.analysis;
  EXPECT_EQ(o.resample_hz, std::optional<double>(100.0));
  EXPECT_EQ(o.band_low_hz, 1.0);
  EXPECT_EQ(o.band_high_hz, 4.0);
  EXPECT_EQ(o.reference_channel, "wy");
  EXPECT_EQ(o.window, SpectralWindow::kHann);
  EXPECT_EQ(o.contact.min_height, 150.0);
  EXPECT_EQ(o.contact.min_prominence, 40.0);
  EXPECT_EQ(o.contact.min_separation_s, 0.2);
  EXPECT_TRUE(s.options.json_path.empty());
  ImuAnalysisToolOptions w = s.options;
  write_into_folder(w, *s.output_folder);
  EXPECT_EQ(w.json_path, "/data/setups/out/shake/imu-analysis.json");
  EXPECT_EQ(w.html_path, "/data/setups/out/shake/imu-analysis.html");
}

TEST(ImuAnalysisSetup, BadFieldsNameTheFileTheFieldAndTheValue) {
  auto expect = [](const std::string& e, const std::vector<std::string>& parts) {
    for (const auto& p : parts) EXPECT_NE(e.find(p), std::string::npos) << "'" << p << "' not in: " << e;
  };
  expect(error("time_unit = \"ms\"", "time_unit = \"min\""), {"shake.toml", "data.time_unit", "\"min\" is not s or ms"});
  expect(error("unit = \"g\"", "unit = \"furlong\""), {"shake.toml", "data.channels", "unit", "\"furlong\""});
  expect(error("resample_hz = 100.0", "resample_hz = -5.0"), {"data.resample_hz", "-5.0"});
  expect(error("end_s = 9.0", "end_s = 1.0"), {"window.end_s", "must be after start_s (1.5), not 1.0"});
  expect(error("band_hz = [1.0, 4.0]", "band_hz = [4.0, 1.0]"), {"spectrum.band_hz", "0 < low < high"});
  expect(error("window = \"hann\"", "window = \"hamming\""), {"spectrum.window", "\"hamming\" is not rectangular or hann"});
  expect(error("min_separation_s = 0.2", "min_separation_s = -0.2"), {"contact.min_separation_s", "-0.2"});
  expect(error("min_height_mps2 = 150.0", "min_height = 150.0"), {"contact", "min_height"});   // a typo
  expect(error("name = \"wy\"", "name = \"ax\""), {"channel 'ax' is declared twice"});
  expect(error("ahtsim-imu-analysis/1", "ahtsim-identify/1"), {"shake.toml", "format"});
  expect(error("[data]\nfile = \"../rec/shake.csv\"", "[data]"), {"data.file", "is required"});
}

TEST(ImuAnalysisSetup, ShippedLambShakeGivesTheReadmeFigure) {
  const std::string src = AHTSIM_SOURCE_DIR;
  const analysis::ImuAnalysis a = tools::run_imu_analysis_tool(read_imu_analysis_setup(src + "/examples/imu/lamb1-shake.toml").options).analysis;
  // The recording was made at 1.8 Hz (examples/identify/lamb1.toml [synthetic]); the 3.3-s
  // window resolves 0.30 Hz, refined between bins. Thesis Table 5.1: 1.4–2.1 Hz.
  EXPECT_NEAR(a.fundamental.frequency_hz, 1.8, 0.05);  // measured 1.8175 Hz
  EXPECT_GE(a.fundamental.frequency_hz, 1.4);
  EXPECT_LE(a.fundamental.frequency_hz, 2.1);
  // The truth: the lamb1 model at its own values (the recipe's truth) under the same base
  // motion, sampled noise-free on the analysis's 100 Hz grid by the identification objective.
  const identify::Identification id = io::read_identification_file(src + "/examples/identify/lamb1.toml");
  const identify::SimulationObjective o = tools::prepare_objective(id);
  const identify::SimulatedChannels truth = o.simulate_model(o.base_model());
  ASSERT_TRUE(truth.ok) << truth.failure;
  ASSERT_EQ(a.contact_peaks.size(), 2u);  // measured: 218.0 and 180.4 m/s² at 1.79 and 2.89 s
  double largest = 0;
  for (const auto& p : a.contact_peaks) {
    size_t i = 0;
    while (i < o.data().time_s.size() && std::abs(o.data().time_s[i] - p.time_s) > 1e-6) ++i;
    ASSERT_LT(i, o.data().time_s.size()) << p.time_s;
    const double true_magnitude = std::hypot(truth.channels[0][i], truth.channels[1][i]);
    // The recording's noise is σ 0.1 / 0.17 m/s² per axis (less after the 100 Hz resampling,
    // which is flat to 40 Hz): 1 m/s² is over 5 σ. Measured: 0.04 and 0.05 m/s².
    EXPECT_NEAR(p.value, true_magnitude, 1.0) << p.time_s << " s";
    // The accelerometer saturates at ±160 m/s² per axis (model lamb1, as the thesis's did).
    EXPECT_LT(p.value, 160 * std::sqrt(2.0) + 2.0);
    largest = std::max(largest, p.value);
  }
  // Thesis Table 5.2: the contact peaks of the lambs, 200–250 m/s².
  EXPECT_GE(largest, 200.0);
  EXPECT_LE(largest, 250.0);
}

}  // namespace
}  // namespace ahtsim::io
