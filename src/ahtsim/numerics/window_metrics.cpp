// Sliding-window maxima of an irregularly sampled signal (SPEC §14.2); see window_metrics.h.
#include "ahtsim/numerics/window_metrics.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "ahtsim/error.h"

namespace ahtsim {
namespace {

void require_positive(double v, const char* what, const char* name) {
  if (!std::isfinite(v) || !(v > 0)) throw Error(fmt::format("{}: {} = {:g}: must be a positive finite number", what, name, v));
}

void require_time(double t, double last, bool has_last, const char* what) {
  if (!std::isfinite(t)) throw Error(fmt::format("{}: sample time {:g} s is not finite", what, t));
  if (has_last && t < last)
    throw Error(fmt::format("{}: sample time {:g} s is before the previous sample's {:g} s (times must not decrease)", what, t, last));
}

// Index k of the step [t_k, t_{k+1}] of `samples` that holds t (t_0 ≤ t ≤ t_back).
template <class Samples>
size_t step_holding(const Samples& samples, double t) {
  size_t lo = 0, hi = samples.size();  // the first sample later than t, by bisection
  while (lo < hi) {
    const size_t mid = lo + (hi - lo) / 2;
    if (t < samples[mid].t) hi = mid;
    else lo = mid + 1;
  }
  return lo == 0 ? 0 : std::min(lo - 1, samples.size() - 2);
}

// The bounds that skip candidates are enlarged by this relative margin, so that the rounding
// of a candidate's value (its cumulative integrals' difference, the interpolant) cannot lift
// it above a bound computed from the same numbers: a candidate is skipped only when it is
// below the maximum so far by far more than rounding.
constexpr double kBoundMargin = 1e-9;

}  // namespace

SlidingWindowPowerMaximum::SlidingWindowPowerMaximum(double window_s, double exponent, double scale)
    : window_s_(window_s), exponent_(exponent), scale_(scale) {
  const char* what = "sliding-window criterion";
  require_positive(window_s, what, "window (s)");
  require_positive(scale, what, "scale");
  if (!std::isfinite(exponent) || !(exponent > 1)) throw Error(fmt::format("{}: exponent = {:g}: must be above 1", what, exponent));
}

double SlidingWindowPowerMaximum::integral_at(double t) const {
  const size_t k = step_holding(kept_, t);
  const Sample& a = kept_[k];
  const Sample& b = kept_[k + 1];
  const double h = b.t - a.t, tau = t - a.t;
  if (!(h > 0)) return a.integral;
  const double x = a.x + (b.x - a.x) * (tau / h);  // the linear interpolant at t
  return a.integral + 0.5 * (a.x + x) * tau;
}

void SlidingWindowPowerMaximum::consider(double t1, double i1, double t2, double i2) {
  const double d = t2 - t1;
  if (!(d > 0)) return;
  const double mean = (i2 - i1) / d;
  if (!(mean > 0)) return;
  const double v = d * std::pow(mean, exponent_);
  if (v > best_.value) best_ = {v, t1, t2};
}

double SlidingWindowPowerMaximum::power_less_one(double x) const {
  return exponent_ == 2.5 ? x * std::sqrt(x) : std::pow(x, exponent_ - 1);
}

void SlidingWindowPowerMaximum::add(double t, double value) {
  const char* what = "sliding-window criterion";
  require_time(t, kept_.empty() ? 0.0 : kept_.back().t, !kept_.empty(), what);
  if (!std::isfinite(value) || value < 0)
    throw Error(fmt::format("{}: value {:g} at t = {:g} s: must be a finite magnitude (>= 0)", what, value, t));
  const double x = value * scale_;
  const size_t index = front_index_ + kept_.size();
  extremes_.push_back(index, x);
  if (kept_.empty()) {
    kept_.push_back({t, x, 0.0});
    return;
  }
  const double t_prev = kept_.back().t;
  const double integral = kept_.back().integral + 0.5 * (kept_.back().x + x) * (t - t_prev);  // trapezoid
  kept_.push_back({t, x, integral});
  const size_t n = kept_.size() - 1;
  // A bound on the candidates that end at or before this sample and start at or after kept
  // sample k: x ≥ 0, so their ∫ is at most ΔI_k = I_n − I_k, and their mean is at most M_k,
  // the largest sample from k on (the interpolant lies between samples); so their value
  // d·mean^p = ∫·mean^(p−1) is at most ΔI_k·M_k^(p−1), which does not grow with k. Once it
  // is below the best so far, no later start can beat the best.
  const SampleRing<RunningExtremes::Entry>& maxima = extremes_.maxima();
  size_t m = 0;  // maxima[m]: the largest sample from kept sample i on
  double bound_factor = (1 + kBoundMargin) * power_less_one(maxima[0].x);
  if ((integral - kept_[0].integral) * bound_factor > best_.value) {
    // Windows that end at this sample: from every earlier sample within w, and of length w
    // from a point inside a step. With HIC's and RIC's exponent 2.5 a window beats the best
    // B only if ΔI⁵ > B²·d³ (v = ΔI^2.5 / d^1.5 squared): products only, pow for a new best.
    const bool hic_exponent = exponent_ == 2.5;
    // And their ∫ is at most ΔI_0, so a window of length d has value at most ΔI_0^p/d^(p−1):
    // none of length D = (ΔI_0^p / B)^(1/(p−1)) or more beats the best B. The scan starts at
    // the first sample less than D before this one (by bisection).
    size_t first = 0;
    if (best_.value > 0) {
      const double di0 = integral - kept_[0].integral;
      const double D = (1 + kBoundMargin) * (hic_exponent ? std::cbrt(di0 * di0 * di0 * di0 * di0 / (best_.value * best_.value))
                                                          : std::pow(std::pow(di0, exponent_) / best_.value, 1 / (exponent_ - 1)));
      size_t hi = n;
      while (first < hi) {  // the first i with t − t_i < D
        const size_t mid = first + (hi - first) / 2;
        if (t - kept_[mid].t >= D) first = mid + 1;
        else hi = mid;
      }
    }
    for (size_t i = first; i < n; ++i) {
      const Sample& k = kept_[i];
      if (maxima[m].index < front_index_ + i) {
        while (maxima[m].index < front_index_ + i) ++m;
        bound_factor = (1 + kBoundMargin) * power_less_one(maxima[m].x);
      }
      const double di = integral - k.integral;
      if (!(di * bound_factor > best_.value)) break;
      const double d = t - k.t;
      if (!(d <= window_s_)) continue;
      if (hic_exponent) {
        const double di2 = di * di, best_squared = best_.value * best_.value;
        if (!(di > 0) || !(di2 * di2 * di > best_squared * d * d * d)) continue;
      }
      consider(k.t, k.integral, t, integral);
    }
    // The candidates below start at or after kept sample 0: within the bound checked above.
    const double start = t - window_s_;
    if (start > kept_.front().t) consider(start, integral_at(start), t, integral);
    // Windows of length w from a sample to a point inside the new step (t_prev, t): the
    // samples in (t_prev − w, t − w), at the front of the kept ones.
    for (size_t i = 0; i < n && kept_[i].t < start; ++i) {
      const double end = kept_[i].t + window_s_;
      if (end > t_prev && end < t) consider(kept_[i].t, kept_[i].integral, end, integral_at(end));
    }
  }
  // Keep the samples a later window can reach, and the one before them (interpolation).
  while (kept_.size() >= 2 && kept_[1].t <= t - window_s_) extremes_.pop_front(front_index_++), kept_.pop_front();
}

SlidingWindowChangeMaximum::SlidingWindowChangeMaximum(double interval_s) : interval_s_(interval_s) {
  require_positive(interval_s, "largest change over an interval", "interval (s)");
}

double SlidingWindowChangeMaximum::value_at(double t) const {
  const size_t k = step_holding(kept_, t);
  const Sample& a = kept_[k];
  const Sample& b = kept_[k + 1];
  const double h = b.t - a.t;
  if (!(h > 0)) return a.x;
  return a.x + (b.x - a.x) * ((t - a.t) / h);
}

void SlidingWindowChangeMaximum::consider(double t1, double x1, double t2, double x2) {
  const double v = std::abs(x2 - x1);
  if (t2 > t1 && v > best_.value) best_ = {v, t1, t2};
}

void SlidingWindowChangeMaximum::add(double t, double x) {
  const char* what = "largest change over an interval";
  require_time(t, kept_.empty() ? 0.0 : kept_.back().t, !kept_.empty(), what);
  if (!std::isfinite(x)) throw Error(fmt::format("{}: value {:g} at t = {:g} s is not finite", what, x, t));
  extremes_.push_back(front_index_ + kept_.size(), x);
  if (kept_.empty()) {
    kept_.push_back({t, x});
    return;
  }
  const double t_prev = kept_.back().t;
  kept_.push_back({t, x});
  const size_t n = kept_.size() - 1;
  // Every candidate ends at or before this sample and starts at or after kept sample 0, so
  // both its ends lie between the smallest and the largest kept sample (the interpolant lies
  // between samples): none beats the best if their difference does not. The pairs ending at
  // this sample and starting at or after sample i differ by at most max(hi_i − x, x − lo_i),
  // with hi_i, lo_i the extremes from i on, which does not grow with i.
  const SampleRing<RunningExtremes::Entry>& maxima = extremes_.maxima();
  const SampleRing<RunningExtremes::Entry>& minima = extremes_.minima();
  const double hi = maxima[0].x, lo = minima[0].x;
  if (hi - lo + kBoundMargin * (std::abs(hi) + std::abs(lo)) > best_.value) {
    size_t m_hi = 0, m_lo = 0;
    for (size_t i = 0; i < n; ++i) {
      const Sample& k = kept_[i];
      while (maxima[m_hi].index < front_index_ + i) ++m_hi;
      while (minima[m_lo].index < front_index_ + i) ++m_lo;
      if (!(std::max(maxima[m_hi].x - x, x - minima[m_lo].x) > best_.value)) break;
      if (t - k.t <= interval_s_ && std::abs(x - k.x) > best_.value) consider(k.t, k.x, t, x);
    }
    const double start = t - interval_s_;
    if (start > kept_.front().t) consider(start, value_at(start), t, x);
    for (size_t i = 0; i < n && kept_[i].t < start; ++i) {
      const double end = kept_[i].t + interval_s_;
      if (end > t_prev && end < t) consider(kept_[i].t, kept_[i].x, end, value_at(end));
    }
  }
  while (kept_.size() >= 2 && kept_[1].t <= t - interval_s_) extremes_.pop_front(front_index_++), kept_.pop_front();
}

}  // namespace ahtsim
