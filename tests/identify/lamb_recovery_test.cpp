// Lamb recovery on synthetic data (SPEC §9): lamb1 at its Table 5.4 values shaken once hard
// enough for head–torso contact (|a| ≈ 220 m/s², the thesis's 200–250 m/s²), the
// accelerometer's a_x, a_z with noise, fitted with the acceleration-magnitude objective of
// Eq. 5.2 for k, B_f, B_e, c and K_cont. With contact the response is very sensitive to the
// parameters (the thesis's lamb estimates varied widely, Table 5.4), so the fit starts 3 %
// from the truth. All five are recovered (the data's noise is small), and yet the
// identifiability measures report the problem as poorly conditioned — strongly interacting
// parameters, unlike the phantom's k and c (phantom_recovery_test.cpp, M-optimality > 0.9).
// The simulated channels pass through the same 250 → 100 Hz anti-aliasing filter as the
// data; without that, the filtered contact peaks alone left F ≈ 2.9 at the truth.
#include <filesystem>

#include <gtest/gtest.h>

#include "ahtsim/tools/identify_tool.h"
#include "ahtsim/tools/synthetic.h"
#include "ahtsim/io/atomic_file.h"
#include "ahtsim/io/identification_file.h"

namespace ahtsim::identify {
namespace {

namespace fs = std::filesystem;

TEST(LambRecovery, RecoveredAndPoorConditioningReported) {
  const fs::path dir = fs::temp_directory_path() / ("ahtsim_lamb_recovery_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string copy = (dir / "lamb1.toml").string();
  io::write_file_atomically(copy, io::read_text_file(std::string(AHTSIM_SOURCE_DIR) + "/examples/identify/lamb1.toml"));
  Identification id = io::read_identification_file(copy);
  id.synthetic.duration_s = 2.2;  // one hard shake is enough: the largest |a| comes at t ≈ 1.8 s
  id.window_end_s = 2.1;
  id.fit.threads = 2;
  // Truth: thesis Table 5.4, Lamb1 (the model's values).
  const std::vector<std::pair<std::string, double>> truth = {
      {"k", 0.29}, {"B_flexion", 19.72}, {"B_extension", 13.71}, {"damping", 0.18}, {"contact_stiffness", 0.21e6}};
  const std::vector<double> offset = {1.03, 0.97, 1.03, 0.97, 1.03};
  ASSERT_EQ(id.parameters.size(), truth.size());
  for (size_t j = 0; j < truth.size(); ++j) {
    ASSERT_EQ(id.parameters[j].name, truth[j].first);
    id.parameters[j].starts = {truth[j].second * offset[j]};
  }
  tools::write_synthetic_data(id);
  const IdentificationResult r = tools::run_identification(id);
  const auto& best = r.fit.best_start();
  EXPECT_LT(best.objective, 0.01 * best.initial_objective);
  const Identifiability& a = r.identifiability;
  // Every parameter recovered, within 1 % and within 4 linearised standard errors.
  for (size_t j = 0; j < truth.size(); ++j) {
    EXPECT_NEAR(best.fitted[j], truth[j].second, 0.01 * truth[j].second) << truth[j].first;
    EXPECT_LT(std::abs(best.fitted[j] - truth[j].second), 4 * a.standard_errors[j]) << truth[j].first;
  }
  // Five parameters from one period of |a|: strongly interacting, poorly conditioned.
  EXPECT_LT(a.m_optimality, 0.01);
  EXPECT_LT(a.condition_relative, 1e-3);
  // The magnitude fits the objective period.
  EXPECT_LT(r.channels.back().final.nrmse_percent, 5.0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ahtsim::identify
