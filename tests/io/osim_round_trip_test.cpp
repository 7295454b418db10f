// .osim export → import is lossless for everything OpenSim can hold, and the reference
// infant exported to OpenSim and read back simulates to the same peaks, also
// when its neck law comes back as the generic muparser expression instead of being
// recognised as ahtsim's own law.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "ahtsim/engine/engine.h"
#include "ahtsim/io/embedded_files.h"
#include "ahtsim/io/model_file.h"
#include "ahtsim/io/osim/osim_reader.h"
#include "ahtsim/io/osim/osim_writer.h"
#include "ahtsim/io/shaker_file.h"
#include "ahtsim/laws/expression_force.h"
#include "ahtsim/laws/exponential_joint.h"
#include "ahtsim/shaker/arm_motion.h"
#include "io/temp_file.h"

namespace ahtsim {
namespace {

// What OpenSim has no place for: parameter bindings and source notes (their values are
// in the fields already).
Model without_provenance(Model m) {
  m.parameters.clear();
  m.sources.clear();
  return m;
}

TEST(OsimRoundTrip, EveryShippedModelComesBackIdentical) {
  for (const auto& name : io::embedded_names("models")) {
    const Model original = io::load_model(name);
    const io::OsimImport back = io::parse_osim(io::format_osim(original), name + ".osim");
    // The TOML text holds every field of the model: equal texts, equal models.
    EXPECT_EQ(io::format_model(back.model), io::format_model(without_provenance(original))) << name;
    ASSERT_EQ(back.model.laws.size(), original.laws.size());
    // Each law comes back as the same kind (the exponential neck law is recognised in its
    // expression, a linear law is a SpringGeneralizedForce), so the chain engine still qualifies.
    for (size_t i = 0; i < original.laws.size(); ++i)
      EXPECT_EQ(back.model.laws[i].law.index(), original.laws[i].law.index()) << name << " law " << i;
  }
}

TEST(OsimRoundTrip, ImportedOpenSimModelsSurviveExportAndImport) {
  for (const char* file : {"arm26.osim", "double_pendulum.osim", "bouncing_block.osim"}) {
    const std::string path = std::string(AHTSIM_SHARED_DATA_DIR) + "/opensim-models/" + file;
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent (shared data)";
    const Model first = io::read_osim_file(path).model;
    const std::string once = io::format_osim(first);
    const Model second = io::parse_osim(once, std::string("again-") + file).model;
    EXPECT_EQ(io::format_osim(second), once) << file;
    EXPECT_EQ(second.joints.size(), first.joints.size());
    for (size_t j = 0; j < first.joints.size(); ++j) {
      EXPECT_EQ(second.joints[j].spatial_transform.size(), first.joints[j].spatial_transform.size());
      for (size_t a = 0; a < first.joints[j].spatial_transform.size(); ++a) {
        EXPECT_EQ(second.joints[j].spatial_transform[a].axis, first.joints[j].spatial_transform[a].axis);
        EXPECT_EQ(second.joints[j].spatial_transform[a].function, first.joints[j].spatial_transform[a].function);
      }
    }
    EXPECT_EQ(second.limit_forces.size(), first.limit_forces.size());
    if (!first.limit_forces.empty())
      EXPECT_DOUBLE_EQ(second.limit_forces[0].upper_stiffness, first.limit_forces[0].upper_stiffness);
  }
}

TEST(OsimRoundTrip, ExportedNeckExpressionIsTheExponentialLaw) {
  // The expression as muparser evaluates it against laws/exponential_joint.cpp, on both
  // branches, in both Hermite segments, at the joins and beyond the linear continuation.
  const Model infant = io::load_model("infant-4.5mo");
  io::OsimImportOptions generic;
  generic.recognise_ahtsim_laws = false;
  const Model back = io::parse_osim(io::format_osim(infant), "infant.osim", generic).model;
  ASSERT_EQ(back.expression_forces.size(), infant.laws.size());
  ASSERT_TRUE(back.laws.empty());
  for (size_t i = 0; i < infant.laws.size(); ++i) {
    const auto& law = std::get<ExponentialLaw>(infant.laws[i].law);
    laws::CompiledExpression f(back.expression_forces[i].expression, "test");
    const double d = law.blend_half_width_rad;
    for (double phi : {-1.2, -0.5, -d - 1e-9, -d, -0.6 * d, -1e-6, 0.0, 1e-6, 0.3 * d, d, d + 1e-9, 0.4, 1.1, 4.0, -5.0})
      for (double rate : {0.0, -2.5}) {
        const double q = phi + law.zero_angle_rad;
        const double expected = laws::exponential_joint_torque(law, q, rate);
        EXPECT_NEAR(f(q, rate), expected, 1e-12 * std::max(1.0, std::abs(expected))) << "phi " << phi;
      }
  }
}

Peaks infant_peaks(const Model& m, const std::string& engine) {
  const shaker::ShakerArm arm = io::load_shaker("adult-male-50th");
  shaker::ShakerArmMotion motion(arm, arm.arc_shake);
  Protocol p = Protocol::for_model(m, 1.5);  // settling, then the first impacts and swings
  p.output_step_s = 1e-3;
  SolverOptions o;
  o.accuracy = 1e-7;
  const RunResult r = make_engine(engine)->run(m, motion, p, o);
  EXPECT_TRUE(r.ok) << r.failure;
  return r.peaks;
}

void expect_same_peaks(const Peaks& a, const Peaks& b, const char* what) {
  EXPECT_NEAR(b[PeakId::kAngularVelocity].value, a[PeakId::kAngularVelocity].value, 1e-3 * a[PeakId::kAngularVelocity].value) << what;
  EXPECT_NEAR(b[PeakId::kAngularAcceleration].value, a[PeakId::kAngularAcceleration].value, 1e-3 * a[PeakId::kAngularAcceleration].value)
      << what;
  EXPECT_NEAR(b[PeakId::kLinearAcceleration].value, a[PeakId::kLinearAcceleration].value, 1e-3 * a[PeakId::kLinearAcceleration].value) << what;
}

// A still fall (the torso held still, the head falling from neutral onto the chest, no
// settling phase) of reference infants and lambs, from the TOML model and through its
// exported .osim text read back: the same peaks to 1e-5, both integrated tightly on Simbody.
TEST(OsimRoundTrip, InfantsAndLambsFallStillToTheSamePeaksThroughOsim) {
  for (const char* name : {"infant-4.5mo", "infant-newborn", "lamb1", "lamb6"}) {
    const Model original = io::load_model(name);
    const Model back = io::parse_osim(io::format_osim(original), std::string(name) + ".osim").model;
    auto still_fall = [](const Model& m) {
      Protocol p = Protocol::for_model(m, 1.0);
      p.settle_duration_s = 0.0;
      p.output_step_s = 1e-3;
      SolverOptions o;
      o.accuracy = 1e-9;
      FixedBaseMotion still;
      const RunResult r = make_engine("simbody")->run(m, still, p, o);
      EXPECT_TRUE(r.ok) << r.failure;
      return r.peaks;
    };
    const Peaks a = still_fall(original), b = still_fall(back);
    EXPECT_GT(a[PeakId::kAngularVelocity].value, 1.0) << name;  // the head does fall
    EXPECT_NEAR(b[PeakId::kAngularVelocity].value, a[PeakId::kAngularVelocity].value, 1e-5 * a[PeakId::kAngularVelocity].value) << name;
    EXPECT_NEAR(b[PeakId::kAngularAcceleration].value, a[PeakId::kAngularAcceleration].value,
                1e-5 * a[PeakId::kAngularAcceleration].value)
        << name;
    EXPECT_NEAR(b[PeakId::kLinearAcceleration].value, a[PeakId::kLinearAcceleration].value, 1e-5 * a[PeakId::kLinearAcceleration].value) << name;
  }
}

TEST(OsimRoundTrip, ReferenceInfantThroughOpenSimSimulatesToTheSamePeaks) {
  const Model original = io::load_model("infant-4.5mo");
  ahtsim_test::TempFile file("infant.osim");
  io::write_osim_file(original, file.path());
  const Model recognised = io::load_model(file.path());
  io::OsimImportOptions generic;
  generic.recognise_ahtsim_laws = false;
  const Model expression = io::read_osim_file(file.path(), generic).model;

  const Peaks reference = infant_peaks(original, "simbody");
  const Peaks via_law = infant_peaks(recognised, "simbody");
  const Peaks via_expression = infant_peaks(expression, "simbody");
  EXPECT_GT(reference[PeakId::kAngularVelocity].value, 10.0);  // a real shake with impacts
  expect_same_peaks(reference, via_law, "recognised law");
  expect_same_peaks(reference, via_expression, "muparser expression");
  auto line = [&](const char* what, const Peaks& p) {
    std::printf("  %-28s |w| %.7g rad/s (%+.2e)  |alpha| %.7g rad/s^2 (%+.2e)  |a| %.7g m/s^2 (%+.2e)\n", what,
                p[PeakId::kAngularVelocity].value, p[PeakId::kAngularVelocity].value / reference[PeakId::kAngularVelocity].value - 1,
                p[PeakId::kAngularAcceleration].value, p[PeakId::kAngularAcceleration].value / reference[PeakId::kAngularAcceleration].value - 1,
                p[PeakId::kLinearAcceleration].value, p[PeakId::kLinearAcceleration].value / reference[PeakId::kLinearAcceleration].value - 1);
  };
  std::printf("infant-4.5mo, arc shake, 2 s settle + 1.5 s, Simbody, accuracy 1e-7 (relative difference):\n");
  line("TOML model", reference);
  line(".osim, law recognised", via_law);
  line(".osim, muparser expression", via_expression);
}

}  // namespace
}  // namespace ahtsim
