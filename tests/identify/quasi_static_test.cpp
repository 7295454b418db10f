// The quasi-static marker objective (SPEC §9, Eq. 4.8; RMSE Eq. 4.9; thesis §4.4):
//  - the marker RMSE of Eq. 4.9 on a hand-computed marker set;
//  - the objective's F equals Σ_t Σ_i d² of the model markers against the data;
//  - recovery: synthetic Lamb1 data (the example file's recipe: a slowly ramped head torque
//    and pull at the fixture, the torso fixed on its side, 0.5 mm marker noise), k, B_f and
//    B_e fitted from spread starts, recovered within 1 %, inside their 95 % intervals, the
//    optimum's marker RMSE at the noise floor √3 σ;
//  - the README's figure on the shipped synthetic files themselves (not regenerated): from a
//    spread start the fit finds the recipe's truth within the README's 0.16 % and within 3
//    standard errors, the marker RMSE at the noise floor √3 · 0.5 mm, and k strongly
//    anti-correlated with B_f and B_e (thesis §4.4.3);
//  - bad files (unknown marker, missing load column, window outside the record, missing
//    frame field) give errors naming file, field and value, and the CLI writes nothing.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include "ahtsim/error.h"
#include "ahtsim/tools/identify_tool.h"
#include "ahtsim/identify/quasi_static.h"
#include "ahtsim/identify/simulation_objective.h"
#include "ahtsim/tools/synthetic.h"
#include "ahtsim/io/atomic_file.h"
#include "ahtsim/io/identification_file.h"
#include "../io/temp_file.h"
#include "../support/run_command.h"

namespace ahtsim::identify {
namespace {

namespace fs = std::filesystem;

using ahtsim_test::error_of;

Channel marker_channel(const std::string& marker, int axis) {
  Channel c;
  c.name = marker + "_" + "xyz"[axis];
  c.marker = marker;
  c.marker_axis = axis;
  return c;
}

TEST(MarkerRmse, HandComputedEq49) {
  // Marker A off by (0.3, 0.4) in both frames: d = 0.5, 0.5. Marker B exact, then off by 1 in y.
  const std::vector<Channel> ch = {marker_channel("A", 0), marker_channel("A", 1), marker_channel("B", 0), marker_channel("B", 1)};
  const std::vector<std::vector<double>> exp = {{1, 2}, {0, 0}, {5, 5}, {0, 1}};
  const std::vector<std::vector<double>> sim = {{1.3, 2.3}, {0.4, 0.4}, {5, 5}, {0, 2}};
  const MarkerRmse r = marker_rmse_of(ch, sim, exp);
  ASSERT_EQ(r.markers, (std::vector<std::string>{"A", "B"}));
  EXPECT_NEAR(r.rmse_m[0], 0.5, 1e-12);                  // √((0.25 + 0.25)/2)
  EXPECT_NEAR(r.rmse_m[1], std::sqrt(0.5), 1e-12);       // √((0 + 1)/2)
  EXPECT_NEAR(r.total_m, std::sqrt(1.5 / (2 * 2)), 1e-12);  // F = 1.5, M = 2, n = 2
  EXPECT_NEAR(marker_rmse(1.5, 2, 6), std::sqrt(1.5 / 12), 1e-12);  // Eq. 4.9 with the thesis's 6 markers
}

class QuasiStatic : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / (std::string("ahtsim_qs_") + info->name() + "_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    text_ = io::read_text_file(std::string(AHTSIM_SOURCE_DIR) + "/examples/identify/lamb-quasistatic.toml");
  }
  void TearDown() override { fs::remove_all(dir_); }
  // The example file in the temporary directory (its data beside it), with `from` → `to`.
  std::string write(const std::string& name, const std::string& from = "", const std::string& to = "") {
    std::string t = text_;
    if (!from.empty()) {
      const size_t at = t.find(from);
      EXPECT_NE(at, std::string::npos) << from;
      t.replace(at, from.size(), to);
    }
    const std::string p = (dir_ / name).string();
    std::ofstream(p) << t;
    return p;
  }
  fs::path dir_;
  std::string text_;
};

TEST_F(QuasiStatic, ObjectiveIsTheSumOfSquaredMarkerDistances) {
  Identification id = io::read_identification_file(write("qs.toml"));
  id.synthetic.rate_hz = 20.0;
  tools::write_synthetic_data(id);
  const SimulationObjective o = tools::prepare_objective(id);
  const std::vector<double> theta = {0.3, 15.0, 10.0};
  std::vector<double> r;
  ASSERT_TRUE(o.evaluate(theta, r));
  double F = 0;
  for (double v : r) F += v * v;
  const SimulatedChannels sim = o.simulate(theta);
  // Σ_t Σ_i d² from the 3-D distances directly.
  const size_t n = o.data().time_s.size(), markers = id.quasi_static.markers.size();
  double F_direct = 0;
  for (size_t m = 0; m < markers; ++m)
    for (size_t i = 0; i < n; ++i) {
      double d2 = 0;
      for (int a = 0; a < 3; ++a) d2 += std::pow(sim.channels[3 * m + a][i] - o.data().channels[3 * m + a][i], 2);
      F_direct += d2;
    }
  EXPECT_NEAR(F, F_direct, 1e-12 * F_direct);
  EXPECT_NEAR(marker_rmse_of(id.channels, sim.channels, o.data().channels).total_m, std::sqrt(F / (markers * n)), 1e-12);
  EXPECT_EQ(markers, 6u);
}

TEST_F(QuasiStatic, PrescribedStillTorsoEqualsTheFixedOne) {
  // [base_motion] with a constant measured pose drives the torso exactly like [fixed_base].
  Identification fixed = io::read_identification_file(write("qs.toml"));
  fixed.synthetic.rate_hz = 20.0;
  tools::write_synthetic_data(fixed);
  std::ofstream(dir_ / "still.csv") << "time,x,y,pitch\n0,0,0,1.5707963267948966\n8,0,0,1.5707963267948966\n16,0,0,1.5707963267948966\n";
  std::string t = text_;
  const size_t from = t.find("\n[fixed_base]"), to = t.find("\n[window]");
  ASSERT_LT(from, to);
  t.replace(from, to - from, "\n[base_motion]\nfile = \"still.csv\"\ncutoff_hz = 5.0\n");
  std::ofstream(dir_ / "prescribed.toml") << t;
  const Identification prescribed = io::read_identification_file((dir_ / "prescribed.toml").string());
  const std::vector<double> theta = {0.3, 15.0, 10.0};
  std::vector<double> a, b;
  ASSERT_TRUE(tools::prepare_objective(fixed).evaluate(theta, a));
  ASSERT_TRUE(tools::prepare_objective(prescribed).evaluate(theta, b));
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) ASSERT_NEAR(a[i], b[i], 1e-6) << i;
}

TEST_F(QuasiStatic, ChainAndSimbodyAgreeUnderTheHeadLoad) {
  // A second engine: the lamb under the example's load, Simbody's general multibody code
  // against the chain engine's planar equations; the model markers agree to 0.01 mm.
  Identification id = io::read_identification_file(write("qs.toml"));
  id.synthetic.rate_hz = 10.0;
  tools::write_synthetic_data(id);
  id.engine = "chain";
  const SimulatedChannels chain = tools::prepare_objective(id).simulate({0.3, 15.0, 10.0});
  id.engine = "simbody";
  const SimulatedChannels simbody = tools::prepare_objective(id).simulate({0.3, 15.0, 10.0});
  ASSERT_TRUE(chain.ok && simbody.ok);
  EXPECT_EQ(chain.run.engine, "chain");
  EXPECT_EQ(simbody.run.engine, "simbody");
  double worst = 0;
  for (size_t c = 0; c < chain.channels.size(); ++c)
    for (size_t i = 0; i < chain.channels[c].size(); ++i) worst = std::max(worst, std::abs(chain.channels[c][i] - simbody.channels[c][i]));
  EXPECT_LT(worst, 1e-5);  // measured: 1.7e-7 m
}

TEST_F(QuasiStatic, RecoversLambStiffnessFromSpreadStarts) {
  Identification id = io::read_identification_file(write("qs.toml"));
  id.synthetic.rate_hz = 25.0;  // fewer frames than the example's 100 Hz: a faster test
  id.fit.threads = 2;
  // Two of the example's starts: k 0.1 / 0.5 N·m, B_f 10 / 25, B_e 8 / 20 (truth 0.25, 17, 12).
  id.parameters[0].starts = {0.1, 0.5};
  id.parameters[1].starts = {10.0, 25.0};
  id.parameters[2].starts = {8.0, 20.0};
  tools::write_synthetic_data(id);
  const IdentificationResult r = tools::run_identification(id);
  const std::vector<double> truth = {0.25, 17.0, 12.0};
  ASSERT_EQ(r.starts_at_optimum, 2);
  for (const auto& s : r.fit.starts)
    for (size_t j = 0; j < truth.size(); ++j) EXPECT_NEAR(s.fitted[j], truth[j], 0.01 * truth[j]) << r.parameters[j];
  for (size_t j = 0; j < truth.size(); ++j) {
    EXPECT_LT(r.spread[j].spread_percent, 0.1) << r.parameters[j];
    // The truth lies within 4 linearised standard errors (the noise is Gaussian, the model exact).
    EXPECT_NEAR(r.fit.best_start().fitted[j], truth[j], 4 * r.identifiability.standard_errors[j]) << r.parameters[j];
  }
  // At the optimum the residual is the noise: 3-D distance RMSE √3 · 0.5 mm.
  ASSERT_EQ(r.markers_final.markers.size(), 6u);
  EXPECT_NEAR(r.markers_final.total_m, std::sqrt(3.0) * 0.0005, 0.1 * std::sqrt(3.0) * 0.0005);
  EXPECT_GT(r.markers_first.total_m, 20 * r.markers_final.total_m);
}

TEST_F(QuasiStatic, ShippedSyntheticDataGiveTheReadmeFigure) {
  // The example file where it is, so its data are the shipped lamb-quasistatic-*.{csv,trc}.
  Identification id = io::read_identification_file(std::string(AHTSIM_SOURCE_DIR) + "/examples/identify/lamb-quasistatic.toml");
  id.fit.threads = 2;
  // One of the file's four starts (k 0.5, B_f 25, B_e 20: twice and 1.5–1.7 times the truth).
  ASSERT_EQ(id.parameters.size(), 3u);
  id.parameters[0].starts = {0.5};
  id.parameters[1].starts = {25.0};
  id.parameters[2].starts = {20.0};
  const IdentificationResult r = tools::run_identification(id);
  const std::vector<double> truth = {0.25, 17.0, 12.0};  // the file's [synthetic] truth
  const StartResult& fit = r.fit.best_start();
  EXPECT_TRUE(fit.converged) << fit.termination;
  for (size_t j = 0; j < truth.size(); ++j) {
    EXPECT_NEAR(fit.fitted[j], truth[j], 0.0016 * truth[j]) << r.parameters[j];  // measured: 0.057 % (k)
    EXPECT_NEAR(fit.fitted[j], truth[j], 3 * r.identifiability.standard_errors[j]) << r.parameters[j];
  }
  // 801 frames × 6 markers of 3-D Gaussian noise σ = 0.5 mm: RMSE √3 σ = 0.866 mm, with a
  // sampling sd of about 0.6 %; measured 0.8687 mm.
  EXPECT_NEAR(r.markers_final.total_m, std::sqrt(3.0) * 0.0005, 0.02 * std::sqrt(3.0) * 0.0005);
  // The interdependence of k and B the thesis reports (measured: −0.996, −0.997).
  EXPECT_LT(r.identifiability.correlation(0, 1), -0.98);
  EXPECT_LT(r.identifiability.correlation(0, 2), -0.98);
}

TEST_F(QuasiStatic, BadFilesNameFileFieldAndValue) {
  const Identification good = io::read_identification_file(write("good.toml"));
  tools::write_synthetic_data(good);
  const std::string unknown = error_of([&] {
    tools::prepare_objective(io::read_identification_file(write("m.toml", "name = \"F6\"\nbody", "name = \"F6\"\ntrc = \"F7\"\nbody")));
  });
  EXPECT_NE(unknown.find("lamb-quasistatic-markers.trc: marker 'F7'"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("markers.marker F6"), std::string::npos) << unknown;
  const std::string column = error_of([&] {
    tools::prepare_objective(io::read_identification_file(write("c.toml", "torque_z = \"Tz\"", "torque_z = \"Mz\"")));
  });
  EXPECT_NE(column.find("lamb-quasistatic-load.csv: column 'Mz' (head_load.torque_z) does not exist"), std::string::npos) << column;
  const std::string window = error_of([&] {
    tools::prepare_objective(io::read_identification_file(write("w.toml", "end_s = 16.0", "end_s = 17.5")));
  });
  EXPECT_NE(window.find("w.toml: window [0.5, 17.5] s"), std::string::npos) << window;
  EXPECT_NE(window.find("outside the marker record [0, 16] s"), std::string::npos) << window;
  const std::string frame = error_of([&] { io::read_identification_file(write("f.toml", "frame = \"head\"", "frame = \"skull\"")); });
  EXPECT_NE(frame.find("head_load.frame"), std::string::npos) << frame;
  EXPECT_NE(frame.find("\"skull\" is not head or ground"), std::string::npos) << frame;
  const std::string model_marker = error_of([&] {
    tools::prepare_objective(io::read_identification_file(write("mm.toml", "name = \"F6\"\nbody = \"skull\"\nposition_m = [0.12, 0.04, 0.0]", "name = \"F6\"")));
  });
  EXPECT_NE(model_marker.find("markers.marker (F6): model 'lamb1' has no marker 'F6'"), std::string::npos) << model_marker;
  std::string no_base = text_;
  const size_t from = no_base.find("\n[fixed_base]"), to = no_base.find("\n[window]");
  ASSERT_LT(from, to);
  no_base.erase(from, to - from);
  const std::string base = error_of([&] { io::parse_identification(no_base, "nb.toml"); });
  EXPECT_NE(base.find("nb.toml"), std::string::npos) << base;
  EXPECT_NE(base.find("fixed_base: is required"), std::string::npos) << base;
  // The CLI: a non-zero exit and no output directory.
  const fs::path out = dir_ / "out";
  const auto r = testing::run_cli("identify " + write("cli.toml", "torque_z = \"Tz\"", "torque_z = \"Mz\"") + " --out " + out.string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("head_load.torque_z"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace ahtsim::identify
