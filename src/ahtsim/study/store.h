#pragma once
// The result store of a study: one SQLite file holding the study's provenance and every
// trial (inputs, peaks, torques, status), written as trials finish, each in its own
// transaction, so an interrupted run loses nothing finished and a resumed run redoes
// nothing (SQLite's journal makes each commit atomic; WAL mode, synchronous=NORMAL).
//
// Tables: meta(key, value) — study text and fingerprint, model file, version, seed, engine,
// accuracy; variables(position, name, distribution, mean, sd, lower, upper);
// trials(trial PRIMARY KEY, status, reason, outputs...) — every peak quantity of
// engine/outputs.h and its time, steps, the shaker's peak torques, within_strength, named
// as docs/vocabulary.md says; trial_inputs(trial, position, value); extremes(trial, metric,
// accuracy, peaks...) — re-simulations at tighter accuracy, metric the name of the peak
// that made the trial extreme; runs(...) — wall times, threads, ranks (bookkeeping, not
// results). A store of an older layout is upgraded in place, in one transaction, when it
// is opened (renamed columns, times it did not keep left empty), or refused with how to
// re-run when it lacks an output.
// Two stores of the same study hold identical meta, variables, trials, trial_inputs and
// extremes tables whatever the thread or rank count (results_digest()).
//
// One writer at a time: a read-write Store claims its file for its lifetime with an exclusive
// flock(2) on PATH.lock (which names the holder: pid and host), so a second `study run` on the
// same store fails at once with an ahtsim::Error saying the store is in use by another run,
// instead of duplicating its trials. The kernel drops the claim when the holding process ends,
// even when it is killed, so an interrupted run never blocks its resume; the lock file is
// removed on release. Any other process writing the SQLite file (e.g. the sqlite3 shell in a
// transaction) is waited for up to busy_timeout_s (SQLite's busy timeout), then reported as
// "in use by another process". Readers (summary, export, report) take no claim: WAL lets them
// read while a run writes.
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "ahtsim/study/trial.h"

struct sqlite3;

namespace ahtsim::study {

class Store {
 public:
  /// Seconds a store waits for another process's write lock on the SQLite file.
  static constexpr double kDefaultBusyTimeout_s = 10.0;
  /// Opens or creates `path` for `study`, claiming it (see above). An existing store must
  /// have been made by the same study text (its number of trials aside), model and ahtsim
  /// version, else ahtsim::Error says what differs; a larger number of trials grows the store; a store claimed by another run, or write-locked by another process for
  /// longer than `busy_timeout_s`, is an ahtsim::Error saying it is in use.
  Store(const std::string& path, const PreparedStudy& study, const std::string& model_text,
        double busy_timeout_s = kDefaultBusyTimeout_s);
  /// Opens an existing store read-only (summary, export, report); an older layout is
  /// upgraded in place first (which needs write access, else ahtsim::Error says what to do).
  static Store open_read_only(const std::string& path);
  ~Store();
  Store(Store&&) noexcept;
  Store(const Store&) = delete;
  Store& operator=(const Store&) = delete;

  const std::string& path() const { return path_; }
  /// Indices already stored.
  std::set<long> finished_trials() const;
  /// Writes one trial in its own transaction (a trial already stored is an error).
  void put(const TrialResult& trial);
  /// A re-simulation of `trial` at `accuracy`, made because of peak `metric` (a quantity's name).
  void put_extreme(long trial, const std::string& metric, double accuracy, const PerPeak<PeakValue>& peaks);
  void record_run(double wall_s, int threads, int ranks, long trials_run);
  /// Removes the re-simulations at `accuracy` of trials no longer among the extremes (a
  /// grown store's extremes are then those of a fresh run of its N).
  void keep_only_extremes(const std::set<std::pair<long, std::string>>& current, double accuracy);
  /// The number of trials the store is for: the largest N any run on it asked for (a store
  /// grows with a larger --trials and is never truncated by a smaller one).
  long trials_requested() const;

  /// Rare-event evaluations (study/rare_event_study.h): trials at input points an OpenTURNS
  /// method chose, in table evaluations(point, trial), keyed by the point (the exact bits of
  /// its values), each in its own transaction, so that a resumed estimate re-simulates none.
  void put_evaluation(const std::string& point_key, const TrialResult& trial);
  std::vector<std::pair<std::string, TrialResult>> evaluations() const;
  /// Sets (or replaces) one meta value, e.g. a rare-event study's result.
  void put_meta(const std::string& key, const std::string& value);

  std::string meta(const std::string& key) const;
  std::vector<std::string> variable_names() const;
  std::vector<TrialResult> trials() const;  ///< in index order
  /// The trials table's output columns (after trial, status, reason), in TrialResult order.
  static std::vector<std::string> trial_output_columns();
  struct Extreme {
    long trial;
    std::string metric;
    double accuracy;
    PerPeak<double> peaks;  ///< NaN where the store's layout did not keep one
  };
  std::vector<Extreme> extremes() const;
  /// A text digest of every results table, in key order (for identity checks).
  std::string results_digest() const;

 private:
  Store(std::string path, sqlite3* db) : path_(std::move(path)), db_(db) {}
  void exec(const std::string& sql) const;
  void open_claimed(const PreparedStudy& study, const std::string& model_text);
  std::string path_;
  sqlite3* db_ = nullptr;
  double busy_timeout_s_ = kDefaultBusyTimeout_s;
  int claim_fd_ = -1;  ///< the flock(2)ed PATH.lock of a read-write store, else -1
};

}  // namespace ahtsim::study
