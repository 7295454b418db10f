#pragma once
// What a study store says (SPEC §7, §8): trial counts by status, the
// kinetic filter's exclusions, empirical CDFs of peak |α| and |ω|, exceedance probabilities
// of the age-scaled thresholds with 95 % intervals, the fractions inside the injury regions,
// sensitivity factors, the Appendix D convergence check and the re-checked extremes.
#include <ostream>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ahtsim/injury/thresholds.h"
#include "ahtsim/study/statistics.h"
#include "ahtsim/study/store.h"

namespace ahtsim::study {

struct StudySummary {
  std::string name, engine, engine_note, version, accuracy, seed, age;
  long trials_planned = 0, trials_stored = 0, ok = 0, invalid_sample = 0, solver_failed = 0;
  bool kinetic_filter = false;
  double strength_factor = 1.0;
  long excluded_by_filter = 0;  ///< ok trials beyond the shaker's strength
  injury::InjuryThresholds thresholds{};
  std::vector<std::string> inputs;  ///< random variable names
  /// Statistics of one set of trials: every ok trial, or those within the shaker's strength.
  struct Block {
    long trials = 0;
    Ecdf alpha, omega;
    Proportion alpha_over_concussion, omega_over_concussion, alpha_over_sdh, omega_over_sdh;
    Proportion in_concussion_region, in_sdh_region;
    Eigen::MatrixXd sensitivity;  ///< |ρ|, inputs × {α, ω}
    ConvergenceTrace alpha_convergence, omega_convergence;
    std::vector<double> alpha_values, omega_values;  ///< in trial order
    std::vector<long> trial_indices;
  };
  Block all;                    ///< every ok trial (without the filter: design d)
  std::optional<Block> within_strength;  ///< with the kinetic filter (design e), when on and any trial passes
  long extremes_checked = 0;
  double extremes_max_change_alpha = 0.0;  ///< relative, |tight − nominal| / nominal
  double extremes_max_change_omega = 0.0;
  std::vector<std::string> failure_examples;  ///< a few reasons, for the user
};

/// Throws ahtsim::Error when the store has no ok trial to summarise.
StudySummary summarise_store(const Store& store);
void print_study_summary(std::ostream& out, const StudySummary& summary);
/// Every trial as CSV: trial, status, reason, one column per input, then the outputs.
std::string format_trials_csv(const Store& store);

}  // namespace ahtsim::study
