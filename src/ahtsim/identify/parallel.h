#pragma once
// A minimal fork–join loop: runs task(i) for i = 0 … n−1 on up to `threads` threads (the
// caller's thread is one of them), each thread taking the next index from an atomic counter.
// The first exception thrown by a task stops the remaining indices and is rethrown here.
// (The study runner keeps its own loop because it funnels results into a store under a
// lock; this one has no sink.)
//
// Nested loops share threads through a ThreadBudget: a worker of an outer loop (the fit's
// starts) that finds no index left hands its thread to the budget, and an inner loop (a
// start's finite-difference Jacobian) borrows idle threads from it for the duration of the
// loop — so that when fewer starts than threads remain, their Jacobian columns use the freed
// threads. Working threads never exceed the budget's total. Which thread runs an index never
// changes what the index computes, so results do not depend on the thread count.
#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace ahtsim::identify {

/// Threads to use when a setting says 0 ("every core").
inline int resolve_threads(int requested) {
  if (requested > 0) return requested;
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

/// Idle threads of a fixed total, lent to the inner loops of the outer loop's running tasks.
class ThreadBudget {
 public:
  ThreadBudget(int total, int idle) : total_(total), idle_(idle) {}
  int total() const { return total_; }
  /// Borrows up to `wanted` idle threads, but no more than a fair share ⌈total / running⌉ − 1
  /// (`running`: outer tasks under way, each of which may borrow); returns how many (maybe 0).
  int borrow(int wanted) {
    const int running = std::max(1, running_.load());
    wanted = std::min(wanted, (total_ + running - 1) / running - 1);
    int idle = idle_.load();
    while (wanted > 0 && idle > 0) {
      const int take = std::min(wanted, idle);
      if (idle_.compare_exchange_weak(idle, idle - take)) return take;
    }
    return 0;
  }
  void give_back(int n) { idle_.fetch_add(n); }
  void task_started() { running_.fetch_add(1); }
  void task_finished() { running_.fetch_sub(1); }

 private:
  int total_;
  std::atomic<int> idle_;
  std::atomic<int> running_{0};
};

/// `donate_to`: the tasks count as running in that budget, and each worker gives its thread
/// to it once no index is left (threads beyond min(threads, n) must be counted idle already).
template <class Task>
void parallel_for(int n, int threads, const Task& task, ThreadBudget* donate_to = nullptr) {
  std::atomic<int> next{0};
  std::mutex error_mutex;
  std::exception_ptr error;
  auto worker = [&] {
    for (int i; (i = next.fetch_add(1)) < n;) {
      if (donate_to) donate_to->task_started();
      try {
        task(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        next = n;
      }
      if (donate_to) donate_to->task_finished();
    }
    if (donate_to) donate_to->give_back(1);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min(std::max(1, threads), n); ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace ahtsim::identify
