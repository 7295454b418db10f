#pragma once
// Running maxima over sliding windows of an irregularly sampled signal, computed online
// (one sample at a time, no stored series beyond the samples inside one window): the
// windowed-average power of the head injury criterion family and the largest change of a
// signal over an interval (SPEC §14.2). Both treat the signal as piecewise linear between
// samples (the integrator's step ends), and both evaluate the same candidate windows:
//   - every pair of samples t_i < t_j with t_j − t_i ≤ w;
//   - every window of length exactly w with one end at a sample and the other between two
//     samples (the interpolant there), so that a window limit that falls between steps
//     still counts.
// Per sample the cost is at most the number of samples inside the window, O(n·w/h) in all
// (the samples kept are those of one window, SampleRing), and usually O(1): a bound on every
// window ending at the new sample, from the largest sample inside the window (a monotone
// queue of running maxima, RunningExtremes), skips the candidates that cannot beat the
// maximum so far. The bounds hold in exact arithmetic; in floating point a skipped
// candidate's computed value can exceed its computed bound only by rounding (a few ulps of
// the interpolant and of the cumulative integral's differences), so the maximum equals the
// one over all candidates to that rounding, and the window reported can differ only between
// candidates that tie within it.
#include <cstddef>
#include <vector>

namespace ahtsim {

/// The samples inside one window, oldest first: a ring over a vector whose capacity (a power
/// of two) only grows, so that a run allocates only until its densest window is held (the
/// engines' integration loops allocate nothing per step).
template <class T>
class SampleRing {
 public:
  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  T& operator[](size_t i) { return data_[(head_ + i) & (data_.size() - 1)]; }
  const T& operator[](size_t i) const { return data_[(head_ + i) & (data_.size() - 1)]; }
  const T& front() const { return (*this)[0]; }
  const T& back() const { return (*this)[size_ - 1]; }
  void pop_front() { head_ = (head_ + 1) & (data_.size() - 1), --size_; }
  void pop_back() { --size_; }
  void push_back(const T& x) {
    if (size_ == data_.size()) {
      std::vector<T> grown(data_.empty() ? 64 : 2 * data_.size());
      for (size_t i = 0; i < size_; ++i) grown[i] = (*this)[i];
      data_.swap(grown), head_ = 0;
    }
    data_[(head_ + size_) & (data_.size() - 1)] = x, ++size_;
  }

 private:
  std::vector<T> data_;
  size_t head_ = 0, size_ = 0;
};

/// The largest (and smallest) of the samples inside a sliding window, for every suffix of it:
/// a monotone queue of the samples that no later sample exceeds (falls below), numbered by
/// their position in the series. The largest of samples first..last is the first entry
/// numbered ≥ first; each sample enters and leaves each queue once.
class RunningExtremes {
 public:
  struct Entry {
    size_t index;  ///< position of the sample in the series
    double x;
  };
  explicit RunningExtremes(bool track_minimum) : track_minimum_(track_minimum) {}
  void push_back(size_t index, double x) {
    while (!maxima_.empty() && maxima_.back().x <= x) maxima_.pop_back();
    maxima_.push_back({index, x});
    if (!track_minimum_) return;
    while (!minima_.empty() && minima_.back().x >= x) minima_.pop_back();
    minima_.push_back({index, x});
  }
  /// Forgets the sample numbered `index` (the oldest one kept).
  void pop_front(size_t index) {
    if (!maxima_.empty() && maxima_.front().index == index) maxima_.pop_front();
    if (!minima_.empty() && minima_.front().index == index) minima_.pop_front();
  }
  const SampleRing<Entry>& maxima() const { return maxima_; }  ///< x decreasing, index increasing
  const SampleRing<Entry>& minima() const { return minima_; }  ///< x increasing (if tracked)

 private:
  bool track_minimum_;
  SampleRing<Entry> maxima_, minima_;
};

/// One window [start_s, end_s] and the criterion's value over it.
struct WindowMaximum {
  double value = 0.0;
  double start_s = 0.0;
  double end_s = 0.0;
};

/// max over windows t₁ < t₂, t₂ − t₁ ≤ w, of (t₂ − t₁)·[(1/(t₂ − t₁)) ∫ x dt]^p with x ≥ 0
/// the signal scaled by `scale` (HIC_w: x = |a|/g, p = 2.5; RIC_w: x = |α|, p = 2.5; SPEC
/// §14.2). The integral is the trapezoid rule between samples, i.e. exact for the piecewise
/// linear interpolant; between a sample and a point inside a step (the windows of length w)
/// it is the integral of that interpolant (a quadratic in the step's fraction). The
/// criterion's maximum over continuous t₁, t₂ lies within O(h²) of this one.
class SlidingWindowPowerMaximum {
 public:
  /// window_s > 0, exponent > 1, scale > 0; throws ahtsim::Error otherwise.
  SlidingWindowPowerMaximum(double window_s, double exponent, double scale = 1.0);
  /// Adds a sample; times must not decrease (an equal time is a jump of the interpolant), and
  /// value must be finite and ≥ 0 (a magnitude). Throws ahtsim::Error otherwise.
  void add(double time_s, double value);
  /// The largest value so far (0 with fewer than two samples).
  const WindowMaximum& maximum() const { return best_; }
  double window_s() const { return window_s_; }

 private:
  struct Sample {
    double t, x, integral;  ///< time, scaled value, ∫ x from the first sample to t
  };
  double integral_at(double t) const;  ///< ∫ x up to t, t within the kept samples
  void consider(double t1, double i1, double t2, double i2);
  double power_less_one(double x) const;  ///< x^(p − 1), x ≥ 0
  double window_s_, exponent_, scale_;
  SampleRing<Sample> kept_;  ///< samples with t ≥ latest − w, and the one before them
  size_t front_index_ = 0;   ///< position in the series of kept_[0]
  RunningExtremes extremes_{false};
  WindowMaximum best_;
};

/// max over t₁ < t₂, t₂ − t₁ ≤ L, of |x(t₂) − x(t₁)| for the piecewise linear interpolant of
/// the samples (Δω of SPEC §14.2 with x = |ω|). Because x(t₂) − x(t₁) is linear on each
/// pair of steps, its maximum over continuous t₁, t₂ is attained at one of the candidate
/// windows above: the result is exact for the interpolant.
class SlidingWindowChangeMaximum {
 public:
  /// interval_s > 0; throws ahtsim::Error otherwise.
  explicit SlidingWindowChangeMaximum(double interval_s);
  /// As SlidingWindowPowerMaximum::add, but any finite value.
  void add(double time_s, double value);
  const WindowMaximum& maximum() const { return best_; }
  double interval_s() const { return interval_s_; }

 private:
  struct Sample {
    double t, x;
  };
  double value_at(double t) const;
  void consider(double t1, double x1, double t2, double x2);
  double interval_s_;
  SampleRing<Sample> kept_;
  size_t front_index_ = 0;  ///< position in the series of kept_[0]
  RunningExtremes extremes_{true};
  WindowMaximum best_;
};

}  // namespace ahtsim
