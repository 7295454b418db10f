#pragma once
// A minimal fork–join loop: runs task(i) for i = 0 … n−1 on up to `threads` threads (the
// caller's thread is one of them), each thread taking the next index from an atomic counter.
// The first exception thrown by a task stops the remaining indices and is rethrown here.
// (The study runner keeps its own loop because it funnels results into a store under a
// lock; this one has no sink.)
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

template <class Task>
void parallel_for(int n, int threads, const Task& task) {
  std::atomic<int> next{0};
  std::mutex error_mutex;
  std::exception_ptr error;
  auto worker = [&] {
    for (int i; (i = next.fetch_add(1)) < n;) {
      try {
        task(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        next = n;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min(std::max(1, threads), n); ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace ahtsim::identify
