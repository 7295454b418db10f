#pragma once
// The identification objective as a ResidualFunction (SPEC §9): θ → set the free parameters in
// the model → one forward simulation driven by the measured base motion → the simulated
// channels at the measured sample times → residuals.
//   weighted channels (Eq. 3.2, the phantom): r = (y_sim − y_exp)/σ_ch for every sample of every
//     channel in the window, so F = Σ r² is the thesis's weighted sum;
//   quasi-static markers (Eq. 4.8): the channels are marker coordinates (identify/quasi_static.h),
//     σ = 1 m, so F = Σ_t Σ_i d_{t,i}² (m²); the torso is fixed (or follows [base_motion]) and
//     the measured head load is applied by the engine;
//   acceleration magnitude (Eq. 5.2, the lamb): |a| = √(Σ_ch y_ch²) over the accelerometer
//     channels listed; r = (|a|_sim − |a|_exp)/√n over the n samples of the one shaking period
//     with the largest measured |a| (T = 1/f, centred on the sample of largest |a|, clipped to
//     the window), so F = (1/n) Σ (|a|_sim − |a|_exp)².
// With `resample_hz`, the simulated channels are first sampled at the recording's own times
// and resampled by the same anti-aliasing filter as the data, so contact peaks sharper than
// the filter are compared like with like.
// The period's frequency f is the file's shake_frequency_hz, or else the mean frequency of the
// measured base motion's fore-aft position over the window (its upward mean crossings).
//
// prepare_objective() takes the files' contents already read (IdentificationInputs, read by
// io/identification_inputs.h), checks everything against the identification (parameter names,
// base motion, channels, window) and runs one simulation at the first start, so that a bad
// file fails before any fitting starts or any output is written.
#include <memory>
#include <string>
#include <vector>

#include "ahtsim/engine/engine.h"
#include "ahtsim/identify/identification.h"
#include "ahtsim/identify/residual_function.h"
#include "ahtsim/model/model.h"
#include "ahtsim/motion/marker_trajectories.h"
#include "ahtsim/motion/spline_base_motion.h"
#include "ahtsim/numerics/time_series.h"

namespace ahtsim::identify {

/// What the files of an identification hold, read but not yet checked against it.
struct IdentificationInputs {
  Model model;  ///< the identification's `model`, before its `set` values
  /// Measured planar base poses (columns x m, y m, pitch rad); no rows when the
  /// identification has no [base_motion] (the marker objective's fixed torso).
  TimeSeries base_poses;
  /// The IMU recording: one column per Identification::channels entry, named after the
  /// channel, in SI units (Eq. 3.2, Eq. 5.2).
  TimeSeries recording;
  MarkerTrajectories markers;  ///< the measured head markers (Eq. 4.8)
  /// The measured head load (Eq. 4.8): columns force_x, force_y (N) and torque_z (N*m).
  TimeSeries head_load;
};

/// The measured channels in the window (SI units, after resampling), on the recording's clock.
struct MeasuredData {
  std::vector<double> time_s;
  std::vector<std::vector<double>> channels;  ///< one per Identification::channels entry
  std::vector<std::string> units;             ///< SI unit per channel
  double sample_rate_hz = 0.0;                ///< after resampling
  double original_rate_hz = 0.0;
  /// The recording's own sample times (before resampling), when it was resampled: the
  /// simulated channels are sampled there and resampled the same way, so that both sides of
  /// the objective went through the same anti-aliasing filter.
  std::vector<double> recording_time_s;
  std::string resampling;                     ///< what was done, for the report
};

/// The simulated channels at the measured times.
struct SimulatedChannels {
  bool ok = true;
  std::string failure;
  std::vector<std::vector<double>> channels;
  RunResult run;  ///< the whole run (peaks, solver statistics)
};

class SimulationObjective final : public ResidualFunction {
 public:
  int parameter_count() const override { return static_cast<int>(fields_.size()); }
  int residual_count() const override;
  bool evaluate(const std::vector<double>& theta, std::vector<double>& residuals) const override;

  /// A model with θ applied (the identification's fixed `set` values included).
  Model model_with(const std::vector<double>& theta) const;
  /// The residuals of simulated channels; false when a value is not finite.
  bool residuals_of(const SimulatedChannels& sim, std::vector<double>& residuals) const;
  /// One simulation with θ (or with extra assignments by name) sampled at the data times.
  SimulatedChannels simulate(const std::vector<double>& theta) const;
  SimulatedChannels simulate_model(const Model& model) const;

  const Identification& identification() const { return id_; }
  const Model& base_model() const { return model_; }
  const MeasuredData& data() const { return data_; }
  /// The measured base-motion spline; only when the file has [base_motion].
  const SplineBaseMotion& base_motion() const { return *base_; }
  /// What drives the torso (the spline, or the fixed pose of the marker objective).
  const std::string& base_motion_description() const { return base_description_; }
  /// The simulation's t = 0 on the recording clock.
  double start_time_s() const { return t0_; }
  /// The applied head load (Eq. 4.8), or null.
  const std::shared_ptr<const HeadLoad>& head_load() const { return head_load_; }
  const std::string& engine_note() const { return engine_note_; }
  /// Measured |a| (Eq. 5.2) or nothing (Eq. 3.2).
  const std::vector<double>& measured_magnitude() const { return measured_magnitude_; }
  /// Sample range [begin, end) of the objective's period (Eq. 5.2) or the whole window.
  std::pair<int, int> objective_samples() const { return objective_samples_; }
  double period_frequency_hz() const { return period_frequency_hz_; }
  /// |a| of simulated channels (Eq. 5.2), over every sample.
  static std::vector<double> magnitude(const std::vector<std::vector<double>>& channels);

  friend SimulationObjective prepare_objective(const Identification& id, const IdentificationInputs& inputs);

 private:
  SimulationObjective() = default;
  Identification id_;
  Model model_;                                  ///< with the fixed sets applied
  std::vector<std::vector<int>> fields_;         ///< field positions per free parameter
  std::shared_ptr<const SplineBaseMotion> base_;
  std::shared_ptr<const BaseMotion> drive_;      ///< what the engine runs: base_ or a fixed pose
  std::string base_description_;
  double t0_ = 0.0;
  std::shared_ptr<const HeadLoad> head_load_;
  std::shared_ptr<const Engine> engine_;
  std::string engine_note_;
  SolverOptions solver_;
  Protocol protocol_;
  MeasuredData data_;
  std::vector<double> measured_magnitude_;
  std::pair<int, int> objective_samples_{0, 0};
  double period_frequency_hz_ = 0.0;
};

/// Checks everything; throws ahtsim::Error naming the file and field.
SimulationObjective prepare_objective(const Identification& id, const IdentificationInputs& inputs);

/// The measured base motion of an identification: its base poses smoothed by the spline of
/// SPEC §5.1 (the identification's cutoff or smoothing λ).
std::shared_ptr<const SplineBaseMotion> measured_base_motion(const Identification& id, const TimeSeries& base_poses);

/// Mean frequency (Hz) of a signal from its upward crossings of its mean; 0 when it
/// crosses fewer than twice.
double mean_crossing_frequency_hz(const std::vector<double>& time_s, const std::vector<double>& values);

/// Linear interpolation of `values` on `grid` (increasing) at t; clamped at the ends.
double interpolate(const std::vector<double>& grid, const std::vector<double>& values, double t);

}  // namespace ahtsim::identify
