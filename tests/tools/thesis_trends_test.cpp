// The thesis's trends for the 4.5-month infant (SPEC §12; thesis Fig. 6.5, Fig. 6.10), on the
// chain engine at the studies' accuracy 1e-4, each against the thesis's statement and the
// thresholds of SPEC §7 Table C.1 (4.5 months: concussion α 4508 rad/s², ω 47.2 rad/s; SDH α
// 15777 rad/s², ω 57.6 rad/s), not against values this code produced:
//  - the arc shake (φ = 0) turns the head faster than the linear one (φ = π): at the
//    reference shakes (2 Hz, mid-range amplitudes; thesis: ω 42 against 27 rad/s, both peaks'
//    magnitude within 25 %) and at every frequency of a 2–6 Hz sweep;
//  - neither reference shake lies inside the concussion or the SDH region (SPEC §12);
//  - design (a) (examples/studies/a-shaking-random-4.5mo.toml: amplitudes uniform up to their
//    upper bounds, any phase) exceeds the SDH α threshold only above about 4.5 Hz: at its
//    largest amplitudes, no phase of a 2, 3 or 4 Hz shake does (the worst, the arc at 4 Hz,
//    stays about 20 % below), and the arc at 5 Hz does. The α of a shake grows with its
//    amplitudes, so the largest amplitudes bound the design. (The SDH ω threshold is crossed
//    at lower frequencies here, by the arc at the largest amplitudes from 2 Hz: the trend is
//    the thesis's P(α > SDH) statement only.)
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "ahtsim/io/study_file.h"
#include "ahtsim/tools/simulate_tool.h"

namespace ahtsim::tools {
namespace {

// SPEC §7, Table C.1, 4.5 months.
constexpr double kConcussionAlpha = 4508, kConcussionOmega = 47.2, kSdhAlpha = 15777, kSdhOmega = 57.6;

Peaks shake(ShakeKind kind, double frequency_hz, std::optional<std::array<double, 3>> amplitudes = {},
            std::optional<double> phase_rad = {}) {
  SimulateOptions s;
  s.model = "infant-4.5mo";
  s.engine = "chain";
  s.solver.accuracy = 1e-4;  // the studies' accuracy (examples/studies/*.toml)
  s.output_step_s = 0.05;    // peaks are taken at every integrator step regardless
  s.shake = kind;
  s.frequency_hz = frequency_hz;
  s.amplitudes_rad = amplitudes;
  s.phase_rad = phase_rad;
  const SimulateRun run = run_simulate(s);
  EXPECT_TRUE(run.result.ok) << run.result.failure;
  EXPECT_EQ(run.result.engine, "chain");
  return run.result.peaks;
}

bool inside_concussion_region(const Peaks& p) {
  return p[PeakId::kAngularAcceleration].value > kConcussionAlpha && p[PeakId::kAngularVelocity].value > kConcussionOmega;
}
bool inside_sdh_region(const Peaks& p) {
  return p[PeakId::kAngularAcceleration].value > kSdhAlpha && p[PeakId::kAngularVelocity].value > kSdhOmega;
}

TEST(ThesisTrends, ArcShakeTurnsTheHeadFasterThanLinearAndNeitherReferenceShakeIsInARegion) {
  const Peaks arc = shake(ShakeKind::kArc, 2.0), linear = shake(ShakeKind::kLinear, 2.0);
  EXPECT_GT(arc[PeakId::kAngularVelocity].value, linear[PeakId::kAngularVelocity].value);
  EXPECT_GT(arc[PeakId::kAngularAcceleration].value, linear[PeakId::kAngularAcceleration].value);  // thesis: 6000 against 3800
  EXPECT_NEAR(arc[PeakId::kAngularVelocity].value, 42.0, 0.25 * 42.0);     // thesis Fig. 6.5
  EXPECT_NEAR(linear[PeakId::kAngularVelocity].value, 27.0, 0.25 * 27.0);
  for (const Peaks* p : {&arc, &linear}) {
    EXPECT_FALSE(inside_concussion_region(*p)) << (*p)[PeakId::kAngularVelocity].value << " rad/s, " << (*p)[PeakId::kAngularAcceleration].value;
    EXPECT_FALSE(inside_sdh_region(*p));
  }
  for (double f : {3.0, 4.5, 6.0})
    EXPECT_GT(shake(ShakeKind::kArc, f)[PeakId::kAngularVelocity].value, shake(ShakeKind::kLinear, f)[PeakId::kAngularVelocity].value)
        << f << " Hz";
}

TEST(ThesisTrends, DesignAExceedsTheSdhAccelerationOnlyAboveAbout4_5Hz) {
  const study::Study design = io::read_study_file(std::string(AHTSIM_SOURCE_DIR) + "/examples/studies/a-shaking-random-4.5mo.toml");
  std::array<double, 3> largest{};
  int found = 0;
  for (const auto& v : design.random) {
    const char* names[] = {"shake.amplitude_shoulder_rad", "shake.amplitude_elbow_rad", "shake.amplitude_wrist_rad"};
    for (int j = 0; j < 3; ++j)
      if (v.name == names[j]) largest[j] = v.distribution.upper, ++found;
  }
  ASSERT_EQ(found, 3) << "design (a) no longer makes the three amplitudes random";
  for (double f : {2.0, 3.0, 4.0})
    for (double phase : {-M_PI / 2, 0.0, M_PI / 4, M_PI / 2, M_PI}) {
      const Peaks p = shake(ShakeKind::kArc, f, largest, phase);
      EXPECT_LT(p[PeakId::kAngularAcceleration].value, kSdhAlpha) << f << " Hz, phase " << phase;
    }
  const Peaks fast = shake(ShakeKind::kArc, 5.0, largest, 0.0);
  EXPECT_GT(fast[PeakId::kAngularAcceleration].value, kSdhAlpha);
  EXPECT_TRUE(inside_sdh_region(fast)) << fast[PeakId::kAngularVelocity].value << " rad/s";
}

}  // namespace
}  // namespace ahtsim::tools
