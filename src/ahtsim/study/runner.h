#pragma once
// Runs a study's trials on several threads into its store, resuming where an earlier run
// stopped: trials already in the store are skipped, each finished trial is committed at
// once, and a failed trial is stored with its reason. Afterwards the most extreme trials
// are re-simulated at tenfold tighter accuracy (SPEC §2: solver convergence of the extremes).
#include <array>
#include <functional>
#include <set>
#include <vector>
#include <string>

#include "ahtsim/study/store.h"
#include "ahtsim/study/trial.h"

namespace ahtsim::study {

struct RunOptions {
  int threads = 1;
  /// Only trials with index % ranks == rank (a share of an MPI run); 1 and 0 for all.
  int ranks = 1;
  int rank = 0;
  bool check_extremes = true;
  /// How long the store waits for another process's write lock (study/store.h).
  double store_busy_timeout_s = Store::kDefaultBusyTimeout_s;
  /// Called about once a second and at the end: done (including earlier runs), total, rate.
  std::function<void(long done, long total, double trials_per_s)> progress;
};

struct RunSummary {
  long trials_run = 0;       ///< this run
  long trials_skipped = 0;   ///< already in the store
  double wall_s = 0.0;
  long extremes_checked = 0;
};

RunSummary run_study(const PreparedStudy& study, Store& store, const RunOptions& options);

/// Runs the given trials on `threads` threads, handing each result to `sink` (calls to
/// `sink` never overlap). The building block of run_study() and of the MPI runner.
void run_trials(const PreparedStudy& study, const std::vector<long>& indices, int threads,
                const std::function<void(const TrialResult&)>& sink, const SolverOptions* solver = nullptr);

/// Computes `count` results, compute(k) for k = 0 … count − 1, on `threads` threads, handing
/// each to `sink` (calls to `sink` never overlap; an exception from either stops every
/// worker and is rethrown). run_trials() is this on trial indices.
void run_parallel(long count, int threads, const std::function<TrialResult(long)>& compute,
                  const std::function<void(const TrialResult&)>& sink);

/// The trials of the study not yet in `finished`, in index order.
std::vector<long> remaining_trials(const PreparedStudy& study, const std::set<long>& finished);

/// Re-simulates the extreme trials not yet re-checked at accuracy / 10 into the store
/// (needs every trial stored); returns how many extremes there are.
long check_extremes(const PreparedStudy& study, Store& store, int threads);

/// The peaks by which trials count as extreme (SPEC §8's study outputs): peak |α| and |ω|.
inline constexpr std::array<PeakId, 2> kExtremeMetrics = {PeakId::kAngularAcceleration, PeakId::kAngularVelocity};

/// The trials to re-check: the top `fraction` (at least `min`) by each of kExtremeMetrics of
/// the ok trials, as (trial, metric) pairs, metric the quantity's name.
std::vector<std::pair<long, std::string>> extreme_trials(const std::vector<TrialResult>& trials, double fraction, int min);

}  // namespace ahtsim::study
