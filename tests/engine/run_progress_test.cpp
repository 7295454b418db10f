// A run's progress (SolverOptions::progress, the `simulate` progress line): both engines
// report from their integrator steps, in time order, through settling (negative times) and
// the shake, never past its end; the outputs are the same with and without it. The interval
// is set to zero so the test depends on step counts, not on how fast the machine is.
#include <gtest/gtest.h>

#include "ahtsim/engine/engine.h"
#include "ahtsim/io/model_file.h"

namespace ahtsim {
namespace {

TEST(RunProgress, BothEnginesReportTimesInOrderThroughSettlingAndShake) {
  const Model model = io::load_model("infant-4.5mo");
  Protocol p = Protocol::for_model(model, 0.3);
  p.output_step_s = 0.01;
  for (const char* name : {"chain", "simbody"}) {
    SolverOptions quiet;
    quiet.accuracy = 1e-6;
    SolverOptions reporting = quiet;
    reporting.progress_interval_s = 0;
    std::vector<double> times;
    std::vector<long> steps;
    reporting.progress = [&](double t, long n) { times.push_back(t), steps.push_back(n); };
    const RunResult a = make_engine(name)->run(model, FixedBaseMotion(), p, quiet);
    const RunResult b = make_engine(name)->run(model, FixedBaseMotion(), p, reporting);
    ASSERT_TRUE(a.ok && b.ok) << name;
    ASSERT_GE(times.size(), 2u) << name << ": " << b.stats.steps_taken << " steps";
    EXPECT_LT(times.front(), 0.0) << name;  // settling
    EXPECT_GT(times.back(), 0.0) << name;   // shaking
    EXPECT_LE(times.back(), p.duration_s + 1e-12) << name;
    for (size_t i = 1; i < times.size(); ++i) {
      EXPECT_GE(times[i], times[i - 1]) << name;
      EXPECT_GT(steps[i], steps[i - 1]) << name;
    }
    EXPECT_EQ(a.peaks[PeakId::kAngularVelocity].value, b.peaks[PeakId::kAngularVelocity].value) << name;
  }
}

}  // namespace
}  // namespace ahtsim
