// Studies with the torque-driven shaker as their design (SPEC §14.1; issue 14 item 3): each
// trial draws torque-profile parameters instead of kinematics and runs the coupled arm–infant
// system on the chain engine. Checked against a second computation: every trial's peaks and
// torques equal those of the coupled run built by hand from its sampled inputs (so the
// variables reach the harmonics they name); the applied torques stay within the limits ×
// strength; the store, summary and report say what the design is; bad combinations are
// refused naming the study file.
#include <gtest/gtest.h>

#include <string>

#include "ahtsim/engine/chain/chain_engine.h"
#include "ahtsim/error.h"
#include "ahtsim/io/model_file.h"
#include "ahtsim/io/shaker_file.h"
#include "ahtsim/io/study_file.h"
#include "ahtsim/report/study_report.h"
#include "ahtsim/shaker/torque_drive.h"
#include "ahtsim/study/runner.h"
#include "ahtsim/study/study_summary.h"
#include "ahtsim/study/trial.h"
#include "support/temp_dir_test.h"

namespace ahtsim::study {
namespace {

const std::string kShaker = std::string(AHTSIM_SOURCE_DIR) + "/examples/shakers/torque-harmonic-4.5mo.toml";

std::string torque_study(int trials, const std::string& extra = "", const std::string& shaker = kShaker) {
  return "format = \"ahtsim-study/1\"\nname = \"torque study\"\nmodel = \"infant-4.5mo\"\nshaker = \"" + shaker +
         "\"\ntrials = " + std::to_string(trials) +
         "\nseed = 7\nage = \"4.5mo\"\n[solver]\nengine = \"chain\"\naccuracy = 1e-5\nduration_s = 1.0\n" + extra +
         "\n[torque_drive]\nstrength_factor = 0.5\n"
         "[[random]]\nname = \"torque.frequency_hz\"\ndistribution = \"uniform\"\nlower = 1.5\nupper = 3.5\n"
         "[[random]]\nname = \"torque.amplitude_shoulder_Nm\"\ndistribution = \"uniform\"\nlower = 0.0\nupper = 80.0\n"
         "[[random]]\nname = \"torque.amplitude_elbow_Nm\"\ndistribution = \"uniform\"\nlower = 0.0\nupper = 60.0\n"
         "[[random]]\nname = \"torque.phase_elbow_rad\"\ndistribution = \"uniform\"\nlower = -3.14\nupper = 3.14\n";
}

class TorqueStudy : public ahtsim::testing::TempDirTest {
 protected:
  TorqueStudy() : TempDirTest("torque_study") {}
};

TEST_F(TorqueStudy, TrialsEqualTheCoupledRunBuiltByHandAndStayWithinTheLimits) {
  const PreparedStudy p = io::prepare_study(io::parse_study(torque_study(6), path("s.toml")));
  ASSERT_TRUE(p.arm_drive);
  EXPECT_EQ(p.engine->name(), "chain");
  const shaker::ShakerArm arm = io::load_shaker(kShaker);
  const Model model = io::load_model("infant-4.5mo");
  int clamped = 0;
  for (long i = 0; i < 6; ++i) {
    const TrialResult t = run_trial(p, i);
    ASSERT_EQ(t.status, TrialStatus::kOk) << t.reason;
    // The second computation: the shipped profile with the sampled values put into its first
    // harmonics by hand, at strength 0.5, on the chain engine.
    ArmTorqueProfile prof = *arm.torque_drive;
    for (auto& j : prof.joints) j.harmonics[0].frequency_hz = t.inputs[0];
    prof.joints[0].harmonics[0].amplitude_Nm = t.inputs[1];
    prof.joints[1].harmonics[0].amplitude_Nm = t.inputs[2];
    prof.joints[1].harmonics[0].phase_rad = t.inputs[3];
    const ArmDrive drive = shaker::make_arm_drive(arm, prof, 0.5);
    const RunResult r = ChainEngine().run_arm_driven(model, drive, p.protocol, p.study.solver);
    ASSERT_TRUE(r.ok) << r.failure;
    for (const PeakId id : {PeakId::kAngularVelocity, PeakId::kAngularAcceleration})
      EXPECT_EQ(t.peaks[id].value, r.peaks[id].value) << "trial " << i;
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(t.peak_positive_torque_Nm[j], r.arm_drive->peak_positive_Nm[j]);
      // Within the limits × strength (thesis Table 6.7 × 0.5), by the clamp.
      EXPECT_LE(t.peak_positive_torque_Nm[j], 0.5 * arm.torque_limits[j].positive_Nm + 1e-9);
      EXPECT_LE(t.peak_negative_torque_Nm[j], 0.5 * arm.torque_limits[j].negative_Nm + 1e-9);
      clamped += r.arm_drive->limit_bound[j];
    }
    EXPECT_TRUE(t.within_strength);
  }
  EXPECT_GT(clamped, 0);  // strength 0.5 and amplitudes up to the limits: some trials clamp
}

TEST_F(TorqueStudy, StoreSummaryAndReportSayTheDesign) {
  const PreparedStudy p = io::prepare_study(io::parse_study(torque_study(3), path("s.toml")));
  {
    Store s(path("t.sqlite"), p, io::format_model(p.model));
    RunOptions o;
    o.threads = 2;
    run_study(p, s, o);
  }
  const Store s = Store::open_read_only(path("t.sqlite"));
  const StudySummary sum = summarise_store(s);
  EXPECT_NE(sum.torque_drive.find("torque-driven arm"), std::string::npos) << sum.torque_drive;
  EXPECT_EQ(sum.strength_factor, 0.5);
  EXPECT_FALSE(sum.kinetic_filter);
  const std::string html = report::format_study_report(s, sum);
  EXPECT_NE(html.find("torque-driven shaker (SPEC §14.1)"), std::string::npos);
  EXPECT_NE(html.find("no trial is rejected"), std::string::npos);
}

void expect_refused(const std::string& text, const std::vector<std::string>& parts) {
  try {
    io::prepare_study(io::parse_study(text, "bad.toml"));
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.toml"), std::string::npos) << what;
    for (const auto& s : parts) EXPECT_NE(what.find(s), std::string::npos) << "'" << s << "' not in: " << what;
  }
}

TEST_F(TorqueStudy, BadCombinationsAreRefused) {
  // A torque variable with a prescribed shaker, and [torque_drive] without a torque-driven one.
  expect_refused(torque_study(2, "", "adult-male-50th"), {"[torque_drive]", "adult-male-50th"});
  // The kinetic filter rejects nothing here: refused, saying why.
  expect_refused(torque_study(2, "[kinetic_filter]\nenabled = true\n"), {"kinetic_filter", "clamped"});
  // A shake variable with a torque-driven shaker.
  expect_refused(torque_study(2) + "[[random]]\nname = \"shake.phase_rad\"\ndistribution = \"uniform\"\nlower = 0\nupper = 1\n",
                 {"shake.phase_rad", "torque"});
  std::string bad = torque_study(2);
  bad.replace(bad.find("strength_factor = 0.5"), 21, "strength_factor = -1.0");
  try {
    io::parse_study(bad, "bad.toml");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("strength_factor"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("-1"), std::string::npos) << e.what();
  }
  // A negative sampled amplitude is an invalid sample, not a run.
  std::string neg = torque_study(1);
  neg.replace(neg.find("lower = 0.0\nupper = 80.0"), 24, "lower = -9.0\nupper = -8.0");
  const PreparedStudy p = io::prepare_study(io::parse_study(neg, "neg.toml"));
  const TrialResult t = run_trial(p, 0);
  EXPECT_EQ(t.status, TrialStatus::kInvalidSample);
  EXPECT_NE(t.reason.find("torque.amplitude_shoulder_Nm"), std::string::npos) << t.reason;
}

}  // namespace
}  // namespace ahtsim::study
