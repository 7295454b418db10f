// The chain engine's integration loop allocates nothing per step: a shake twice as
// long takes thousands more steps but only a handful more heap allocations (the contact
// event list growing). Counted by replacing the global operator new in the test binary.
#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "ahtsim/engine/engine.h"
#include "ahtsim/io/model_file.h"
#include "ahtsim/io/shaker_file.h"
#include "ahtsim/shaker/arm_motion.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
// The nothrow form too (std::stable_sort's temporary buffer takes it and returns it with
// the plain delete above): under AddressSanitizer, whose runtime provides every operator new
// not replaced here, its block would otherwise be freed by a delete it did not come from.
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n ? n : 1);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace ahtsim {
namespace {

struct Counted {
  long allocations;
  long steps;
};

Counted run_counted(const Model& model, const BaseMotion& motion, double duration_s) {
  Protocol p = Protocol::for_model(model, duration_s);
  p.output_step_s = duration_s;  // peaks only, as in a study
  const auto engine = make_engine("chain");
  const long before = g_allocations.load();
  const RunResult r = engine->run(model, motion, p, SolverOptions{});
  const long after = g_allocations.load();
  EXPECT_TRUE(r.ok) << r.failure;
  return {after - before, r.stats.steps_taken};
}

TEST(ChainAllocations, IntegrationLoopDoesNotAllocatePerStep) {
  const Model model = io::load_model("infant-4.5mo");
  const shaker::ShakerArm arm = io::load_shaker("adult-male-50th");
  const shaker::ShakerArmMotion motion(arm, arm.arc_shake);
  const Counted shorter = run_counted(model, motion, 1.0);
  const Counted longer = run_counted(model, motion, 2.0);
  ASSERT_GT(longer.steps - shorter.steps, 1000);
  // A few dozen at most: the contact-event list grows (one entry per impact, doubling).
  EXPECT_LT(longer.allocations - shorter.allocations, 40)
      << "steps " << shorter.steps << " → " << longer.steps << ", allocations " << shorter.allocations << " → " << longer.allocations;
}

}  // namespace
}  // namespace ahtsim
