// Sliding-window criteria (numerics/window_metrics.h, SPEC §14.2) against closed forms of
// HIC for a constant, a half-sine and a triangular pulse, against a brute-force O(n²)
// evaluation of the same candidate windows (the definition) on random irregular series and
// on adversarial ones for the bounds that skip candidates, and at the window length's edge
// cases.
#include "ahtsim/numerics/window_metrics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "ahtsim/error.h"

namespace ahtsim {
namespace {

struct Series {
  std::vector<double> t, x;
  std::vector<double> cumulative;  ///< ∫ from the first sample to each sample (with_integrals)
};

// Fills s.cumulative by the trapezoid rule, segment by segment (a repeated time is a segment
// of zero width: a jump).
Series with_integrals(Series s) {
  s.cumulative.assign(s.t.size(), 0.0);
  for (size_t k = 1; k < s.t.size(); ++k)
    s.cumulative[k] = s.cumulative[k - 1] + 0.5 * (s.x[k - 1] + s.x[k]) * (s.t[k] - s.t[k - 1]);
  return s;
}

// Samples of f on [t0, t1] with steps drawn uniformly in [h/2, 3h/2] (an adaptive
// integrator's irregular steps), both ends included.
Series sample(const std::function<double(double)>& f, double t0, double t1, double h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> step(0.5 * h, 1.5 * h);
  Series s;
  for (double t = t0; t < t1; t += step(rng)) s.t.push_back(t), s.x.push_back(f(t));
  s.t.push_back(t1), s.x.push_back(f(t1));
  return with_integrals(s);
}

WindowMaximum online_power(const Series& s, double w, double p = 2.5, double scale = 1.0) {
  SlidingWindowPowerMaximum m(w, p, scale);
  for (size_t i = 0; i < s.t.size(); ++i) m.add(s.t[i], s.x[i]);
  return m.maximum();
}

WindowMaximum online_change(const Series& s, double L) {
  SlidingWindowChangeMaximum m(L);
  for (size_t i = 0; i < s.t.size(); ++i) m.add(s.t[i], s.x[i]);
  return m.maximum();
}

// The candidate windows of window_metrics.h, enumerated over the whole stored series: every
// sample pair within w, and every window of length exactly w from a sample to the
// interpolant (either way). `measure(t1, t2)` is the criterion of one window.
WindowMaximum brute_force(const Series& s, double w, const std::function<double(double, double)>& measure) {
  WindowMaximum best;
  auto take = [&](double t1, double t2) {
    if (!(t2 > t1)) return;
    const double v = measure(t1, t2);
    if (v > best.value) best = {v, t1, t2};
  };
  const size_t n = s.t.size();
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 1; j < n; ++j)
      if (s.t[j] - s.t[i] <= w) take(s.t[i], s.t[j]);
    if (s.t[i] + w < s.t.back()) take(s.t[i], s.t[i] + w);
    if (s.t[i] - w > s.t.front()) take(s.t[i] - w, s.t[i]);
  }
  return best;
}

// The piecewise linear interpolant and its integral from the first sample (written out
// here independently of the class).
double interpolant(const Series& s, double t) {
  const size_t k = std::min<size_t>(std::upper_bound(s.t.begin(), s.t.end(), t) - s.t.begin(), s.t.size() - 1);
  if (k == 0) return s.x[0];
  const double h = s.t[k] - s.t[k - 1];
  return h > 0 ? s.x[k - 1] + (s.x[k] - s.x[k - 1]) * (t - s.t[k - 1]) / h : s.x[k];
}
double integral(const Series& s, double t) {
  if (!(t > s.t.front())) return 0.0;
  const size_t k = std::upper_bound(s.t.begin(), s.t.end(), t) - s.t.begin() - 1;  // t_k ≤ t
  if (k + 1 == s.t.size()) return s.cumulative[k];
  const double tau = t - s.t[k];
  const double x = s.x[k] + (s.x[k + 1] - s.x[k]) * tau / (s.t[k + 1] - s.t[k]);
  return s.cumulative[k] + 0.5 * (s.x[k] + x) * tau;
}

double power_of(const Series& s, double t1, double t2, double p) {
  const double mean = (integral(s, t2) - integral(s, t1)) / (t2 - t1);
  return mean > 0 ? (t2 - t1) * std::pow(mean, p) : 0.0;
}
double hic_of(const Series& s, double t1, double t2) { return power_of(s, t1, t2, 2.5); }

TEST(SlidingWindowPowerMaximum, ConstantPulseLongerThanTheWindowIsLevelToThe2_5TimesW) {
  // |a|/g = 4 for 50 ms (the rest of the record at rest), w = 15 ms and 36 ms: HIC = 4^2.5·w.
  const double level = 4.0;
  Series s = sample([&](double) { return level; }, 0.0, 0.05, 1e-4, 1);
  for (double w : {0.015, 0.036}) {
    const WindowMaximum m = online_power(s, w);
    EXPECT_NEAR(m.value, std::pow(level, 2.5) * w, 1e-12 * std::pow(level, 2.5) * w) << w;
    EXPECT_NEAR(m.end_s - m.start_s, w, 1e-12) << w;
  }
}

TEST(SlidingWindowPowerMaximum, ConstantPulseShorterThanTheWindowIsLevelToThe2_5TimesItsDuration) {
  // A 10 ms record (the analysis window) of a constant, w = 15 ms: the whole record.
  const Series s = sample([](double) { return 2.0; }, 0.0, 0.01, 1e-4, 2);
  EXPECT_NEAR(online_power(s, 0.015).value, std::pow(2.0, 2.5) * 0.01, 1e-12);
}

TEST(SlidingWindowPowerMaximum, HalfSineMatchesItsAnalyticMaxima) {
  // a = A sin(πt/T) on [0, T]. A window of half-width d centred on the peak (the best
  // window of each length, the pulse being symmetric and concave) has ∫ = (2AT/π) sin x
  // with x = πd/T, so
  //   HIC(x) = A^2.5 (2T/π)^2.5 sin^2.5(x) / (2xT/π)^1.5,
  // largest where tan x = (5/3) x (x* ≈ 1.05279, a window of 0.6702 T): the unconstrained
  // maximum when 2x*T/π ≤ w, and HIC(πw/2T) otherwise.
  double x_star = 1.0;  // the fixed point of x = atan(5x/3) on (0, π/2), a contraction there
  for (int i = 0; i < 200; ++i) x_star = std::atan(5.0 / 3.0 * x_star);
  const double A = 50.0;
  auto hic_centred = [&](double T, double x) {
    return std::pow(A, 2.5) * std::pow(2 * T / M_PI, 2.5) * std::pow(std::sin(x), 2.5) / std::pow(2 * x * T / M_PI, 1.5);
  };
  for (double T : {0.010, 0.020, 0.060}) {
    const Series s = sample([&](double t) { return std::max(0.0, A * std::sin(M_PI * t / T)); }, 0.0, T, T / 4000, 3);
    for (double w : {0.015, 0.036}) {
      const double width = 2 * x_star * T / M_PI;
      const double expected = width <= w ? hic_centred(T, x_star) : hic_centred(T, M_PI * w / (2 * T));
      const WindowMaximum m = online_power(s, w);
      EXPECT_NEAR(m.value / expected, 1.0, 2e-6) << "T " << T << " w " << w;
      EXPECT_NEAR(0.5 * (m.start_s + m.end_s), T / 2, T / 1000) << "centred, T " << T << " w " << w;
      EXPECT_NEAR(m.end_s - m.start_s, std::min(width, w), T / 500) << "T " << T << " w " << w;
    }
  }
  EXPECT_NEAR(x_star, 1.05279, 1e-5);  // tan(1.05279) = 1.75465 = (5/3)·1.05279
}

TEST(SlidingWindowPowerMaximum, TriangularPulseMatchesItsAnalyticMaximum) {
  // a = A (1 − |t − τ|/τ) on [0, 2τ]: a centred window of half-width d = uτ has
  // ∫ = 2Aτ u (1 − u/2), HIC = A^2.5 · 2τ · u (1 − u/2)^2.5, largest at u = 4/7:
  // HIC = A^2.5 · 2τ · (4/7)(5/7)^2.5 over a window of 8τ/7 (≤ w here).
  const double A = 30.0, tau = 0.01;
  const Series s = sample([&](double t) { return A * (1 - std::abs(t - tau) / tau); }, 0.0, 2 * tau, 2e-6, 4);
  const double expected = std::pow(A, 2.5) * 2 * tau * (4.0 / 7.0) * std::pow(5.0 / 7.0, 2.5);
  const WindowMaximum m = online_power(s, 0.015);
  EXPECT_NEAR(m.value / expected, 1.0, 1e-6);
  EXPECT_NEAR(m.end_s - m.start_s, 8 * tau / 7, 1e-5);
}

TEST(SlidingWindowPowerMaximum, EqualsBruteForceOnRandomIrregularSeries) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> level(0.0, 20.0);
  for (unsigned seed = 0; seed < 20; ++seed) {
    // Random magnitudes at irregular steps of 0.05–1.5 ms (coarser than the window lets
    // samples pairs alone miss the window limit).
    Series s = sample([&](double) { return level(rng); }, 0.0, 0.12, seed % 2 ? 2e-3 : 3e-4, 100 + seed);
    for (double w : {0.015, 0.036}) {
      const WindowMaximum online = online_power(s, w, 2.5, 1.0);
      const WindowMaximum brute = brute_force(s, w, [&](double t1, double t2) { return hic_of(s, t1, t2); });
      EXPECT_NEAR(online.value, brute.value, 1e-9 * brute.value) << "seed " << seed << " w " << w;
      EXPECT_NEAR(online.start_s, brute.start_s, 1e-12) << "seed " << seed << " w " << w;
      EXPECT_NEAR(online.end_s, brute.end_s, 1e-12) << "seed " << seed << " w " << w;
    }
  }
}

// Series that stress the bounds that skip candidates (window_metrics.h): isolated spikes on
// a zero background, plateaus at equal levels (many windows tie), stretches of exact zeros,
// a rising ramp (each new sample a new window maximum), and a descending staircase; steps
// irregular, some times repeated (jumps).
std::vector<Series> adversarial_series(double lo, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Series> all;
  auto series = [&](const std::function<double(double)>& f, double h) {
    Series s = sample(f, 0.0, 0.2, h, static_cast<unsigned>(rng()));
    for (size_t i = 1; i + 1 < s.t.size(); i += 37) s.t[i] = s.t[i - 1];  // repeated times: jumps
    all.push_back(with_integrals(s));
  };
  for (double h : {2e-4, 1.3e-3}) {
    // Spikes: one sample in ~40 at a random height up to 200 (and below zero where the
    // criterion allows), the rest 0.
    series([&](double) { return u(rng) < 0.025 ? lo + (200 - lo) * u(rng) : 0.0; }, h);
    // Plateaus of 10 ms at levels 0, 5 or 12 (equal levels recur), and bursts of spikes.
    series([&](double t) { const int k = static_cast<int>(t / 0.01) % 4; return k == 3 ? (u(rng) < 0.1 ? 60.0 : 0.0) : 5.0 * k + (k == 2 ? 2 : 0); }, h);
    // Zero, then a ramp, then a plateau at its top, then zero again, with lo inside.
    series([&](double t) { return t < 0.05 ? 0.0 : t < 0.1 ? 400 * (t - 0.05) : t < 0.15 ? 20.0 : (t < 0.17 ? lo : 0.0); }, h);
    // A descending staircase (every window's best start at its oldest sample) with noise.
    series([&](double t) { return std::max(0.0, 100 - 500 * t) + u(rng); }, h);
  }
  return all;
}

TEST(SlidingWindowPowerMaximum, EqualsBruteForceOnAdversarialSeries) {
  // The maximum equals the definition's (all candidate windows, integrals summed from the
  // first sample independently of the class) to rounding; where windows tie (plateaus) the
  // one reported may differ, so it is checked to attain the maximum by the definition.
  unsigned seed = 0;
  for (const Series& s : adversarial_series(0.0, 31)) {
    for (double w : {0.015, 0.036}) {
      const WindowMaximum online = online_power(s, w);
      const WindowMaximum brute = brute_force(s, w, [&](double t1, double t2) { return hic_of(s, t1, t2); });
      ASSERT_GT(brute.value, 0.0);
      EXPECT_NEAR(online.value, brute.value, 1e-12 * brute.value) << "series " << seed << " w " << w;
      EXPECT_NEAR(hic_of(s, online.start_s, online.end_s), brute.value, 1e-12 * brute.value) << "series " << seed << " w " << w;
      EXPECT_LE(online.end_s - online.start_s, w * (1 + 1e-12)) << "series " << seed << " w " << w;
    }
    ++seed;
  }
}

TEST(SlidingWindowPowerMaximum, OtherExponentsEqualBruteForce) {
  // The bounds for an exponent other than HIC's 2.5 (pow instead of the product forms).
  unsigned seed = 0;
  for (const Series& s : adversarial_series(0.0, 53)) {
    for (double p : {1.5, 2.0, 4.0}) {
      const WindowMaximum online = online_power(s, 0.036, p);
      const WindowMaximum brute = brute_force(s, 0.036, [&](double t1, double t2) { return power_of(s, t1, t2, p); });
      EXPECT_NEAR(online.value, brute.value, 1e-12 * brute.value) << "series " << seed << " p " << p;
    }
    ++seed;
  }
}

TEST(SlidingWindowPowerMaximum, ScaleAndWindowEdges) {
  // Two samples exactly w apart (binary-exact times): the pair counts.
  {
    SlidingWindowPowerMaximum m(0.25, 2.5, 0.5);
    m.add(0.0, 8.0), m.add(0.25, 8.0);  // scaled: 4
    EXPECT_DOUBLE_EQ(m.maximum().value, std::pow(4.0, 2.5) * 0.25);
  }
  // Samples farther apart than w: only windows of length w inside the step, whose mean is
  // the interpolant's (here level 4 → 4^2.5·w).
  {
    SlidingWindowPowerMaximum m(0.1, 2.5);
    m.add(0.0, 4.0), m.add(0.25, 4.0);
    EXPECT_NEAR(m.maximum().value, std::pow(4.0, 2.5) * 0.1, 1e-12);
    EXPECT_NEAR(m.maximum().end_s - m.maximum().start_s, 0.1, 1e-15);
  }
  // One sample, or zero signal: 0. A repeated time is a jump, not an error.
  {
    SlidingWindowPowerMaximum m(0.015, 2.5);
    m.add(1.0, 3.0);
    EXPECT_EQ(m.maximum().value, 0.0);
    m.add(1.0, 5.0);
    EXPECT_EQ(m.maximum().value, 0.0);
    SlidingWindowPowerMaximum z(0.015, 2.5);
    for (int i = 0; i < 100; ++i) z.add(1e-3 * i, 0.0);
    EXPECT_EQ(z.maximum().value, 0.0);
  }
}

TEST(SlidingWindowPowerMaximum, RejectsBadArgumentsAndSamples) {
  EXPECT_THROW(SlidingWindowPowerMaximum(0.0, 2.5), Error);
  EXPECT_THROW(SlidingWindowPowerMaximum(-0.015, 2.5), Error);
  EXPECT_THROW(SlidingWindowPowerMaximum(0.015, 1.0), Error);
  EXPECT_THROW(SlidingWindowPowerMaximum(0.015, 2.5, 0.0), Error);
  SlidingWindowPowerMaximum m(0.015, 2.5);
  m.add(0.0, 1.0);
  EXPECT_THROW(m.add(-1e-3, 1.0), Error);
  EXPECT_THROW(m.add(1e-3, -1.0), Error);
  EXPECT_THROW(m.add(1e-3, std::nan("")), Error);
  try {
    m.add(-2e-3, 1.0);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("before the previous sample"), std::string::npos) << e.what();
  }
}

TEST(SlidingWindowChangeMaximum, LinearRampChangesByItsSlopeTimesTheInterval) {
  // x = 300 t (rad/s) over 0.2 s, irregular steps: the interpolant is exact, Δ = 300·L.
  const Series s = sample([](double t) { return 300 * t; }, 0.0, 0.2, 1.7e-3, 5);
  for (double L : {0.01, 0.036, 0.5}) {
    const WindowMaximum m = online_change(s, L);
    EXPECT_NEAR(m.value, 300 * std::min(L, 0.2), 1e-10) << L;
  }
}

TEST(SlidingWindowChangeMaximum, SineChangesByTwiceItsAmplitudeTimesSinOfPiFL) {
  // x = W sin(2πft): x(t + L/2) − x(t − L/2) = 2W cos(2πft) sin(πfL), largest 2W sin(πfL)
  // (L below half a period); and a descent counts as a change.
  const double W = 40.0, f = 3.0;
  const Series s = sample([&](double t) { return W * std::sin(2 * M_PI * f * t); }, 0.0, 1.0, 2e-5, 6);
  for (double L : {0.01, 0.036, 0.1}) {
    EXPECT_NEAR(online_change(s, L).value / (2 * W * std::sin(M_PI * f * L)), 1.0, 1e-6) << L;
  }
}

TEST(SlidingWindowChangeMaximum, EqualsBruteForceOnRandomIrregularSeries) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> level(-30.0, 30.0);
  for (unsigned seed = 0; seed < 20; ++seed) {
    const Series s = sample([&](double) { return level(rng); }, 0.0, 0.15, seed % 2 ? 2e-3 : 3e-4, 200 + seed);
    for (double L : {0.005, 0.036}) {
      const WindowMaximum online = online_change(s, L);
      const WindowMaximum brute =
          brute_force(s, L, [&](double t1, double t2) { return std::abs(interpolant(s, t2) - interpolant(s, t1)); });
      EXPECT_NEAR(online.value, brute.value, 1e-9 * brute.value) << "seed " << seed << " L " << L;
    }
  }
  EXPECT_THROW(SlidingWindowChangeMaximum(0.0), Error);
}

TEST(SlidingWindowChangeMaximum, EqualsBruteForceOnAdversarialSeries) {
  // As the power maximum's test, with negative spikes and a negative stretch.
  unsigned seed = 0;
  for (const Series& s : adversarial_series(-150.0, 41)) {
    for (double L : {0.005, 0.036}) {
      const auto change = [&](double t1, double t2) { return std::abs(interpolant(s, t2) - interpolant(s, t1)); };
      const WindowMaximum online = online_change(s, L);
      const WindowMaximum brute = brute_force(s, L, change);
      ASSERT_GT(brute.value, 0.0);
      EXPECT_NEAR(online.value, brute.value, 1e-12 * brute.value) << "series " << seed << " L " << L;
      EXPECT_NEAR(change(online.start_s, online.end_s), brute.value, 1e-12 * brute.value) << "series " << seed << " L " << L;
      EXPECT_LE(online.end_s - online.start_s, L * (1 + 1e-12)) << "series " << seed << " L " << L;
    }
    ++seed;
  }
}

}  // namespace
}  // namespace ahtsim
