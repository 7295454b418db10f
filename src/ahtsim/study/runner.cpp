#include "ahtsim/study/runner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace ahtsim::study {
namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
}  // namespace

std::vector<std::pair<long, std::string>> extreme_trials(const std::vector<TrialResult>& trials, double fraction, int min) {
  std::vector<const TrialResult*> ok;
  for (const auto& t : trials)
    if (t.status == TrialStatus::kOk) ok.push_back(&t);
  const size_t n = std::min(ok.size(), std::max<size_t>(static_cast<size_t>(min), static_cast<size_t>(std::ceil(fraction * ok.size()))));
  std::vector<std::pair<long, std::string>> out;
  for (const PeakId id : kExtremeMetrics) {
    std::vector<const TrialResult*> v = ok;
    std::stable_sort(v.begin(), v.end(), [&](const TrialResult* a, const TrialResult* b) { return a->peaks[id].value > b->peaks[id].value; });
    for (size_t i = 0; i < n; ++i) out.emplace_back(v[i]->index, peak_quantity(id).name);
  }
  return out;
}

void run_parallel(long count, int threads, const std::function<TrialResult(long)>& compute,
                  const std::function<void(const TrialResult&)>& sink) {
  std::atomic<long> next{0};
  std::mutex sink_mutex;
  std::exception_ptr error;
  auto worker = [&] {
    for (long k; (k = next.fetch_add(1)) < count;) {
      TrialResult r;
      try {
        r = compute(k);
      } catch (...) {
        std::lock_guard<std::mutex> lock(sink_mutex);
        if (!error) error = std::current_exception();
        next = count;
        return;
      }
      std::lock_guard<std::mutex> lock(sink_mutex);
      if (error) return;
      try {
        sink(r);
      } catch (...) {
        error = std::current_exception();  // e.g. the store's disk is full: stop every worker
        next = count;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int i = 1; i < std::max(1, threads); ++i) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

void run_trials(const PreparedStudy& study, const std::vector<long>& indices, int threads,
                const std::function<void(const TrialResult&)>& sink, const SolverOptions* solver) {
  run_parallel(static_cast<long>(indices.size()), threads, [&](long k) {
    return solver ? run_trial(study, indices[k], *solver) : run_trial(study, indices[k]);
  }, sink);
}

std::vector<long> remaining_trials(const PreparedStudy& study, const std::set<long>& finished) {
  std::vector<long> todo;
  for (long i = 0; i < study.study.trials; ++i)
    if (!finished.count(i)) todo.push_back(i);
  return todo;
}

long check_extremes(const PreparedStudy& study, Store& store, int threads) {
  const std::vector<TrialResult> all = store.trials();
  if (static_cast<long>(all.size()) != study.study.trials) return 0;
  SolverOptions tight = study.study.solver;
  tight.accuracy /= 10.0;
  const auto extremes = extreme_trials(all, study.study.extremes_fraction, study.study.extremes_min);
  // A grown store's earlier extremes that are no longer extreme go (SPEC §8: the top of all N).
  store.keep_only_extremes({extremes.begin(), extremes.end()}, tight.accuracy);
  std::set<std::pair<long, std::string>> stored;
  for (const auto& x : store.extremes())
    if (x.accuracy == tight.accuracy) stored.insert({x.trial, x.metric});
  std::vector<long> indices;
  std::vector<std::string> metrics;
  for (const auto& e : extremes)
    if (!stored.count(e)) indices.push_back(e.first), metrics.push_back(e.second);
  std::vector<TrialResult> results;
  run_trials(study, indices, threads, [&](const TrialResult& r) { results.push_back(r); }, &tight);
  // Results arrive in any order; a trial may be extreme by both metrics.
  for (const auto& r : results)
    for (size_t i = 0; i < indices.size(); ++i)
      if (indices[i] == r.index) store.put_extreme(r.index, metrics[i], tight.accuracy, r.peaks);
  return static_cast<long>(extremes.size());
}

RunSummary run_study(const PreparedStudy& study, Store& store, const RunOptions& o) {
  const auto start = Clock::now();
  RunSummary summary;
  std::vector<long> todo;
  for (long i : remaining_trials(study, store.finished_trials()))
    if (i % o.ranks == o.rank) todo.push_back(i);
  long total_mine = 0;
  for (long i = o.rank; i < study.study.trials; i += o.ranks) ++total_mine;
  summary.trials_skipped = total_mine - static_cast<long>(todo.size());
  long finished = summary.trials_skipped;
  auto last_report = Clock::now();
  run_trials(study, todo, o.threads, [&](const TrialResult& r) {
    store.put(r);
    ++finished;
    if (o.progress && seconds_since(last_report) > 1.0) {
      last_report = Clock::now();
      o.progress(finished, total_mine, (finished - summary.trials_skipped) / std::max(seconds_since(start), 1e-9));
    }
  });
  summary.trials_run = static_cast<long>(todo.size());
  if (o.check_extremes && o.rank == 0) summary.extremes_checked = check_extremes(study, store, o.threads);
  summary.wall_s = seconds_since(start);
  if (o.progress) o.progress(finished, total_mine, summary.trials_run / std::max(summary.wall_s, 1e-9));
  store.record_run(summary.wall_s, std::max(1, o.threads), o.ranks, summary.trials_run);
  return summary;
}

}  // namespace ahtsim::study
