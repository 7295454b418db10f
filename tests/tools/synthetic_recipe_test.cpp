// The [synthetic] recipe of an identification file states every number of the synthetic base
// pose (docs/identification.md): each one is required, and the pose is the recipe's closed
// form with exactly those numbers.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "ahtsim/io/identification_file.h"
#include "ahtsim/tools/synthetic.h"
#include "../io/temp_file.h"
#include "support/phantom_identification.h"

namespace {

using namespace ahtsim;

const char* kHead = R"(format = "ahtsim-identify/1"
name = "recipe"
model = "phantom-200g"
[base_motion]
file = "base.csv"
cutoff_hz = 12.0
)";

const char* kTail = R"([window]
start_s = 0.5
end_s = 1.0
[[parameters]]
name = "stiffness"
lower = 0.5
upper = 20.0
starts = [3.0]
[synthetic]
rate_hz = 100.0
duration_s = 1.2
seed = 1
)";

std::string recipe_file(const std::string& without = "") {
  std::string text = std::string(kHead) + ahtsim_test::phantom_imu_data_section() + kTail + ahtsim_test::synthetic_shake_recipe();
  if (!without.empty()) {
    const size_t at = text.find("\n" + without + " = ", text.find("[synthetic]"));
    EXPECT_NE(at, std::string::npos) << without;
    text.erase(at + 1, text.find('\n', at + 1) - at);
  }
  return text;
}

TEST(SyntheticRecipe, EveryNumberIsRequiredAndNamed) {
  for (const char* key : {"rate_hz", "duration_s", "seed", "frequency_hz", "amplitude_m", "second_harmonic",
                          "second_harmonic_phase_rad", "y_amplitude_ratio", "pitch_amplitude_rad", "pitch_phase_rad", "ramp_s",
                          "base_noise_m"}) {
    const std::string e = ahtsim_test::error_of([&] { io::parse_identification(recipe_file(key), "recipe.toml"); });
    EXPECT_NE(e.find("recipe.toml"), std::string::npos) << key << ": " << e;
    EXPECT_NE(e.find(std::string("synthetic.") + key), std::string::npos) << key << ": " << e;
    EXPECT_NE(e.find("is required"), std::string::npos) << key << ": " << e;
  }
  EXPECT_NO_THROW(io::parse_identification(recipe_file(), "recipe.toml"));
}

TEST(SyntheticRecipe, BasePoseIsTheClosedFormOfTheRecipe) {
  identify::Identification id = io::parse_identification(recipe_file(), "recipe.toml");
  identify::SyntheticRecipe& r = id.synthetic;
  r.base_noise_m = 0;  // the closed form alone
  // Numbers unlike the helper's, so that a term using a fixed constant instead would show.
  r.second_harmonic = 0.3, r.second_harmonic_phase_rad = -1.1, r.y_amplitude_ratio = 0.25;
  r.pitch_amplitude_rad = 0.05, r.pitch_phase_rad = 2.0, r.ramp_s = 0.4;
  const TimeSeries pose = tools::synthetic_base_pose(r);
  ASSERT_EQ(pose.time_s.size(), 121u);
  const double pi = std::acos(-1.0), w = 2 * pi * r.frequency_hz, A = r.amplitude_m;
  for (size_t i = 0; i < pose.time_s.size(); i += 7) {
    const double t = pose.time_s[i];
    const double ramp = t < r.ramp_s ? 0.5 * (1 - std::cos(pi * t / r.ramp_s)) : 1.0;
    EXPECT_NEAR(pose.columns[0].values[i], A * ramp * (std::sin(w * t) + 0.3 * std::sin(2 * w * t - 1.1)), 1e-15) << t;
    EXPECT_NEAR(pose.columns[1].values[i], 0.25 * A * ramp * std::sin(2 * w * t), 1e-15) << t;
    EXPECT_NEAR(pose.columns[2].values[i], 0.05 * ramp * std::sin(w * t + 2.0), 1e-15) << t;
  }
}

}  // namespace
