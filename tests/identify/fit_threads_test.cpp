// The fit's threads (identify/fit.h, identify/parallel.h): idle threads are lent to the
// running starts' finite-difference Jacobians — observed as more evaluations of one start
// running at once than the one thread a start owns, both with threads idle from the outset
// and with the thread of a start that finished —, never more threads work than asked for, and
// the result is bit for bit the same on 1 thread and on 3 — for an analytic function and for
// the simulation objective (the phantom).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include <gtest/gtest.h>

#include "ahtsim/identify/fit.h"
#include "ahtsim/identify/parallel.h"
#include "ahtsim/identify/simulation_objective.h"
#include "ahtsim/tools/synthetic.h"
#include "ahtsim/io/identification_file.h"
#include "ahtsim/tools/identify_tool.h"
#include "support/phantom_identification.h"

namespace ahtsim::identify {
namespace {

namespace fs = std::filesystem;

TEST(ThreadBudget, LendsIdleThreadsUpToAFairShare) {
  ThreadBudget b(4, 2);
  b.task_started();
  b.task_started();           // two starts running: each may borrow ⌈4/2⌉ − 1 = 1
  EXPECT_EQ(b.borrow(3), 1);
  EXPECT_EQ(b.borrow(3), 1);
  EXPECT_EQ(b.borrow(3), 0);  // none idle
  b.give_back(2);
  b.task_finished();          // one start left: it may borrow all 3 others
  b.give_back(1);             // its worker's thread
  EXPECT_EQ(b.borrow(5), 3);
  EXPECT_EQ(b.borrow(1), 0);
  b.give_back(3);
  EXPECT_EQ(b.borrow(0), 0);
}

// r_i = exp(−a t_i) sin(b t_i) + c t_i − y_i (three parameters, central differences: 6
// evaluations per Jacobian); counts how many evaluations run at once.
class Counting final : public ResidualFunction {
 public:
  Counting() {
    for (int i = 0; i < 50; ++i) t_.push_back(0.04 * i), y_.push_back(std::exp(-0.7 * 0.04 * i) * std::sin(3.0 * 0.04 * i) + 0.2 * 0.04 * i);
  }
  int parameter_count() const override { return 3; }
  int residual_count() const override { return static_cast<int>(t_.size()); }
  bool evaluate(const std::vector<double>& th, std::vector<double>& r) const override {
    const int now = ++running_;
    for (int seen = most_; now > seen && !most_.compare_exchange_weak(seen, now);) {}
    std::this_thread::sleep_for(std::chrono::microseconds(200));  // long enough to overlap
    r.resize(t_.size());
    for (size_t i = 0; i < t_.size(); ++i) r[i] = std::exp(-th[0] * t_[i]) * std::sin(th[1] * t_[i]) + th[2] * t_[i] - y_[i];
    --running_;
    return true;
  }
  int most() const { return most_; }

 private:
  std::vector<double> t_, y_;
  mutable std::atomic<int> running_{0}, most_{0};
};

// The residuals of Counting, with truth θ* = (0.7, 3.0, 0.2) (r(θ*) = 0 exactly), observing
// how many evaluations of the start that began far from θ* run at once. "Far": some
// coordinate more than 0.1 % from θ*, so the evaluations of a start begun at θ* (converged at
// once) and those of the final Jacobian at the optimum (fit.cpp, on every thread, outside the
// starts) never count. The Jacobian's evaluations (points differing from the last other far
// point in one coordinate by a finite-difference step) meet at a barrier of `group`
// evaluations, waiting at most 100 ms for the group to fill: evaluations that can run at once
// then do, and without lending every wait times out, so the count stays 1.
class LendingProbe final : public ResidualFunction {
 public:
  explicit LendingProbe(int group) : group_(group) {
    for (int i = 0; i < 50; ++i) t_.push_back(0.04 * i), y_.push_back(std::exp(-0.7 * 0.04 * i) * std::sin(3.0 * 0.04 * i) + 0.2 * 0.04 * i);
  }
  int parameter_count() const override { return 3; }
  int residual_count() const override { return static_cast<int>(t_.size()); }
  bool evaluate(const std::vector<double>& th, std::vector<double>& r) const override {
    const std::vector<double> truth = {0.7, 3.0, 0.2};
    bool far = false;
    for (int j = 0; j < 3; ++j) far = far || std::abs(th[j] - truth[j]) > 1e-3 * std::abs(truth[j]);
    if (far) {
      std::unique_lock<std::mutex> lock(mutex_);
      most_far_ = std::max(most_far_, ++far_running_);
      if (is_perturbation_of_base(th)) {
        const long round = round_;
        if (++arrived_ >= group_) {
          arrived_ = 0;
          ++round_;
          released_.notify_all();
        } else if (!released_.wait_for(lock, std::chrono::milliseconds(100), [&] { return round_ != round; })) {
          --arrived_;  // timed out: leave the barrier
        }
      } else {
        base_ = th;
      }
    }
    r.resize(t_.size());
    for (size_t i = 0; i < t_.size(); ++i) r[i] = std::exp(-th[0] * t_[i]) * std::sin(th[1] * t_[i]) + th[2] * t_[i] - y_[i];
    if (far) {
      std::lock_guard<std::mutex> lock(mutex_);
      --far_running_;
    }
    return true;
  }
  /// Most evaluations of the far start seen running at once.
  int most_far() const { return most_far_; }

 private:
  bool is_perturbation_of_base(const std::vector<double>& th) const {
    if (base_.empty()) return false;
    int differing = 0;
    for (int j = 0; j < 3; ++j)
      if (th[j] != base_[j]) differing += std::abs(th[j] - base_[j]) <= 1e-4 * std::max(std::abs(base_[j]), 1e-2) ? 1 : 2;
    return differing == 1;
  }
  int group_;
  std::vector<double> t_, y_;
  mutable std::mutex mutex_;
  mutable std::condition_variable released_;
  mutable std::vector<double> base_;
  mutable int far_running_ = 0, most_far_ = 0, arrived_ = 0;
  mutable long round_ = 0;
};

void expect_identical(const FitResult& a, const FitResult& b) {
  ASSERT_EQ(a.starts.size(), b.starts.size());
  for (size_t s = 0; s < a.starts.size(); ++s) {
    EXPECT_EQ(a.starts[s].fitted, b.starts[s].fitted) << "start " << s;  // bit for bit
    EXPECT_EQ(a.starts[s].objective, b.starts[s].objective) << "start " << s;
    EXPECT_EQ(a.starts[s].iterations, b.starts[s].iterations) << "start " << s;
    EXPECT_EQ(a.starts[s].evaluations, b.starts[s].evaluations) << "start " << s;
  }
  EXPECT_EQ(a.best, b.best);
  EXPECT_EQ(a.residuals, b.residuals);
  EXPECT_TRUE(a.jacobian == b.jacobian);
}

TEST(FitThreads, SameResultOnOneAndThreeThreadsAndNeverMoreThanAskedFor) {
  FitOptions s;
  s.central_differences = true;
  s.relative_step = 1e-5;
  const std::vector<std::vector<double>> starts = {{0.2, 2.5, 0.0}, {1.5, 3.5, 0.5}, {1.0, 2.0, -0.3}, {0.5, 3.2, 0.1}};
  const std::vector<double> lower = {0.0, 1.0, -1.0}, upper = {2.0, 5.0, 1.0};
  std::vector<FitResult> results;
  for (int threads : {1, 3}) {
    const Counting f;
    s.threads = threads;
    results.push_back(fit_least_squares(f, starts, lower, upper, s));
    EXPECT_LE(f.most(), threads);
    EXPECT_GE(f.most(), 1);
  }
  for (const auto& st : results[0].starts) EXPECT_NEAR(st.fitted[0], 0.7, 1e-5);  // the truth
  expect_identical(results[0], results[1]);
}

TEST(FitThreads, IdleThreadsAreLentToTheRunningStartsJacobians) {
  FitOptions s;
  s.central_differences = true;  // 6 evaluations per Jacobian
  s.relative_step = 1e-5;
  const std::vector<double> lower = {0.0, 1.0, -1.0}, upper = {2.0, 5.0, 1.0};
  const std::vector<double> far_start = {1.5, 3.5, 0.5}, truth = {0.7, 3.0, 0.2};
  {
    // One start on 3 threads: the 2 threads no start uses are idle from the outset, and the
    // fair share ⌈3/1⌉ − 1 = 2 lets its Jacobians run on 3.
    const LendingProbe f(3);
    s.threads = 3;
    const FitResult r = fit_least_squares(f, {far_start}, lower, upper, s);
    EXPECT_NEAR(r.best_start().fitted[0], 0.7, 1e-5);
    EXPECT_EQ(f.most_far(), 3) << "a start owns one thread; more at once means lent threads";
  }
  {
    // Two starts on 2 threads, none idle at first: the start at the truth converges at once
    // and its worker, out of starts, gives its thread to the budget; the far start's later
    // Jacobians borrow it (⌈2/1⌉ − 1 = 1) and run on 2.
    const LendingProbe f(2);
    s.threads = 2;
    const FitResult r = fit_least_squares(f, {truth, far_start}, lower, upper, s);
    EXPECT_LE(r.starts[0].iterations, 1);
    EXPECT_NEAR(r.starts[1].fitted[0], 0.7, 1e-5);
    EXPECT_EQ(f.most_far(), 2) << "the finished start's thread was not lent";
  }
}

TEST(FitThreads, PhantomFitIsBitIdenticalOnOneAndThreeThreads) {
  const fs::path dir = fs::temp_directory_path() / ("ahtsim_fit_threads_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string file = (dir / "phantom.toml").string();
  std::ofstream(file) << R"(format = "ahtsim-identify/1"
name = "phantom, short"
model = "phantom-200g"
[solver]
accuracy = 1e-6
output_step_s = 0.002
[base_motion]
file = "base.csv"
cutoff_hz = 12.0
)" + ahtsim_test::phantom_imu_data_section() + R"([window]
start_s = 0.5
end_s = 1.2
[[parameters]]
name = "stiffness"
lower = 0.5
upper = 20.0
starts = [2.0, 6.0, 4.0]
[[parameters]]
name = "damping"
lower = 0.005
upper = 1.0
starts = [0.025, 0.15, 0.06]
[fit]
max_iterations = 6
[synthetic]
truth = { stiffness = 3.81, damping = 0.073 }
rate_hz = 100.0
duration_s = 1.3
seed = 1
)" + ahtsim_test::synthetic_shake_recipe();
  const Identification id = io::read_identification_file(file);
  tools::write_synthetic_data(id);
  const SimulationObjective o = tools::prepare_objective(id);
  FitOptions s = id.fit;
  std::vector<FitResult> results;
  for (int threads : {1, 3}) {
    s.threads = threads;
    results.push_back(fit_least_squares(o, {id.start(0), id.start(1), id.start(2)},
                                        {0.5, 0.005}, {20.0, 1.0}, s));
  }
  fs::remove_all(dir);
  EXPECT_GT(results[0].starts[0].evaluations, 3);
  expect_identical(results[0], results[1]);
}

}  // namespace
}  // namespace ahtsim::identify
