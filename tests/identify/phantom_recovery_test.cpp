// Recovery on synthetic data (SPEC §9): phantom-200g and phantom-400g simulated under a
// recorded-like base motion with the thesis's k = 3.81 N·m/rad and c = 0.073 N·m·s/rad
// (Table 3.3), Gaussian noise of the stationary sensor σ of SPEC §9 added (0.1 m/s²,
// 0.17 m/s², 0.005 rad/s at 250 Hz, then 250 → 100 Hz), fitted from starts spread over
// 2–6 N·m/rad and 0.025–0.15 N·m·s/rad: every start reaches k within 0.5 % and c within 2 %
// of the truth, the starts agree to 0.1 % / 0.3 % (the thesis's figures), and NRMSE < 5 % on
// every channel. The data are written by the shipped example's [synthetic] recipe into a
// temporary folder; the truth (3.81, 0.073) is independent of the code under test.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "ahtsim/identify/finite_difference.h"
#include "ahtsim/tools/identify_tool.h"
#include "ahtsim/tools/synthetic.h"
#include "ahtsim/io/atomic_file.h"
#include "ahtsim/io/identification_file.h"

namespace ahtsim::identify {
namespace {

namespace fs = std::filesystem;

constexpr double kTrueStiffness = 3.81, kTrueDamping = 0.073;  // thesis Table 3.3

// The shipped example, re-pointed at data written into a fresh temporary folder, with three
// starts at the corners and centre of the thesis's range.
Identification synthetic_phantom(const std::string& model, const fs::path& dir) {
  fs::create_directories(dir);
  const std::string example = std::string(AHTSIM_SOURCE_DIR) + "/examples/identify/" + model + ".toml";
  const std::string copy = (dir / (model + ".toml")).string();
  io::write_file_atomically(copy, io::read_text_file(example));
  Identification id = io::read_identification_file(copy);
  id.parameters[0].starts = {2.0, 6.0, 4.0};
  id.parameters[1].starts = {0.15, 0.025, 0.09};
  id.fit.threads = 2;
  tools::write_synthetic_data(id);
  return id;
}

class PhantomRecovery : public ::testing::TestWithParam<const char*> {
 protected:
  fs::path dir_ = fs::temp_directory_path() / (std::string("ahtsim_phantom_recovery_") + GetParam() + "_" + std::to_string(::getpid()));
  void TearDown() override { fs::remove_all(dir_); }
};

TEST_P(PhantomRecovery, EveryStartReachesTheTruth) {
  const Identification id = synthetic_phantom(GetParam(), dir_);
  ASSERT_NEAR(id.synthetic.truth.size(), 2u, 0);
  const IdentificationResult r = tools::run_identification(id);
  ASSERT_EQ(r.parameters[0], "stiffness");
  for (const auto& s : r.fit.starts) {
    EXPECT_TRUE(s.converged) << s.termination;
    EXPECT_NEAR(s.fitted[0], kTrueStiffness, 0.005 * kTrueStiffness);
    EXPECT_NEAR(s.fitted[1], kTrueDamping, 0.02 * kTrueDamping);
  }
  EXPECT_EQ(r.starts_at_optimum, 3);
  EXPECT_LT(r.spread[0].spread_percent, 0.1);
  EXPECT_LT(r.spread[1].spread_percent, 0.3);
  for (const auto& c : r.channels) EXPECT_LT(c.final.nrmse_percent, 5.0) << c.name;
  // The truth lies within the linearised 95 % intervals' reach (4 standard errors).
  const auto& id95 = r.identifiability;
  EXPECT_LT(std::abs(r.fit.best_start().fitted[0] - kTrueStiffness), 4 * id95.standard_errors[0]);
  EXPECT_LT(std::abs(r.fit.best_start().fitted[1] - kTrueDamping), 4 * id95.standard_errors[1]);
  // k and c are separately identifiable (the thesis's conclusion).
  EXPECT_GT(id95.m_optimality, 0.9);
  EXPECT_GT(id95.condition_relative, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(Heads, PhantomRecovery, ::testing::Values("phantom-200g", "phantom-400g"));

TEST(PhantomObjective, JacobianMatchesACentralDifference) {
  const fs::path dir = fs::temp_directory_path() / ("ahtsim_phantom_jacobian_" + std::to_string(::getpid()));
  Identification id = synthetic_phantom("phantom-200g", dir);
  id.window_end_s = 2.0;  // 1 s of data is enough here
  id.accuracy = 1e-9;     // differences of 1e-3 θ need the integrator's noise well below them
  const SimulationObjective o = tools::prepare_objective(id);
  const std::vector<double> theta = {3.5, 0.08};
  std::vector<double> r0;
  ASSERT_TRUE(o.evaluate(theta, r0));
  // The fit's Jacobians: forward differences (its default, error O(h)) and central ones.
  Eigen::MatrixXd forward, central_fd;
  ASSERT_TRUE(finite_difference_jacobian(o, theta, r0, {false, id.fit.relative_step, {0.5, 0.005}, {20.0, 1.0}, 2}, forward));
  ASSERT_TRUE(finite_difference_jacobian(o, theta, r0, {true, id.fit.relative_step, {0.5, 0.005}, {20.0, 1.0}, 2}, central_fd));
  for (int j = 0; j < 2; ++j) {
    // An independent central difference with half the step.
    const double h = 5e-4 * theta[j];
    std::vector<double> plus = theta, minus = theta, rp, rm;
    plus[j] += h, minus[j] -= h;
    ASSERT_TRUE(o.evaluate(plus, rp) && o.evaluate(minus, rm));
    Eigen::VectorXd central(rp.size());
    for (size_t i = 0; i < rp.size(); ++i) central(i) = (rp[i] - rm[i]) / (2 * h);
    EXPECT_LT((central_fd.col(j) - central).norm() / central.norm(), 0.002) << "parameter " << j;
    EXPECT_LT((forward.col(j) - central).norm() / central.norm(), 0.03) << "parameter " << j;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ahtsim::identify
