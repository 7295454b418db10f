#pragma once
// An identification problem as plain, validated data (SPEC §9; thesis §2.4.2, §3.2.2, §5.4):
// which model, which measured base (torso) motion drives it, which measured sensor channels
// it must reproduce, which parameters are free (bounds, starting values), the objective and
// the window. Read from an identification file by io/identification_file.h; consumed by
// identify/simulation_objective.h (residuals), identify/fit.h (the Ceres fit) and
// identify/sensitivity.h (one-at-a-time sweeps).
//
// Time: the IMU recording and the base-motion file share one clock. Shaking time t = 0 is
// the base motion's first sample (the simulation starts at the onset of shaking, SPEC §9);
// the window and every reported time are in the recording's clock.
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ahtsim::identify {

/// The objective functions of SPEC §9.
enum class ObjectiveKind {
  kWeightedChannels,       ///< Eq. 3.2: Σ_t Σ_ch (y_sim − y_exp)² / σ_ch² (the phantom)
  kAccelerationMagnitude,  ///< Eq. 5.2: (1/n) Σ_t (|a|_sim − |a|_exp)² over the period with the largest |a| (the lamb)
  kMarkerDistance,         ///< Eq. 4.8: Σ_t Σ_i d_{t,i}², measured vs model head markers under the measured head load
};
std::string to_string(ObjectiveKind kind);

/// One measured channel and the simulated output it is compared with.
struct Channel {
  std::string name;            ///< label in reports, e.g. "a_x"
  std::string simulated;       ///< column of the simulated time series, e.g. "head_imu_accel_x"
  std::string file_column;     ///< column of the measured CSV
  std::string unit;            ///< unit of the file's numbers (empty: the CSV header's)
  bool negate = false;         ///< the channel is minus the file column (an axis mounted reversed)
  double sigma = 1.0;          ///< weight σ of Eq. 3.2, in SI units of the channel
  /// Marker objective (Eq. 4.8): the channel is coordinate `marker_axis` (0 x, 1 y, 2 z, ground,
  /// m) of the model marker `marker`, measured by the TRC trajectory `file_column`.
  std::string marker;
  int marker_axis = -1;
};

/// The quasi-static marker objective's inputs (SPEC §9, Eq. 4.8; thesis §4.4.2): measured
/// head-marker trajectories (TRC) and the measured head load (CSV or .sto) applied to the
/// head. The identification's `channels` are generated from `markers` (one per marker and
/// axis, σ = 1 m so that F = Σ d²).
struct QuasiStaticInputs {
  /// One head marker: the model marker `name` (defined here when `body` is given — the
  /// experiment's marker fixture, e.g. located from CT — else already in the model) and its
  /// trajectory `trc` in the marker file.
  struct MeasuredMarker {
    std::string name;
    std::string trc;
    std::string body;                          ///< empty: the model has the marker
    std::array<double, 3> position_m{0, 0, 0};  ///< in the body frame, when body is given
  };
  std::string marker_file;  ///< TRC
  std::vector<MeasuredMarker> markers;
  std::string axes = "xyz";                                  ///< which coordinates d includes
  std::string load_file;                                     ///< CSV (units in the header) or .sto
  std::string load_time_column = "time";
  std::string force_x_column = "force_x", force_y_column = "force_y", torque_z_column = "torque_z";
  std::string force_unit;   ///< N (default: the CSV header's, else N)
  std::string torque_unit;  ///< N*m or N*mm (default: the CSV header's, else N*m)
  std::string load_frame = "head";                           ///< "head" (load cell on the skull) or "ground"
  std::array<double, 3> load_point_m{0, 0, 0};               ///< on the head body, head frame
  /// The torso held still at this planar pose (x m, y m, pitch rad) in the marker lab frame,
  /// when the file has no [base_motion].
  std::array<double, 3> fixed_base_pose{0, 0, 0};
};

/// A free parameter: a model parameter name or a field path (model/fields.h).
struct FreeParameter {
  std::string name;
  double lower = 0.0;
  double upper = 0.0;
  std::vector<double> starts;  ///< one per start (or one value used by every start)
  std::optional<double> sd;    ///< σ for standard-score sweeps (default: the model parameter's sd)
};

/// Options of the least-squares solver and its finite-difference Jacobian.
struct FitOptions {
  int max_iterations = 100;
  double function_tolerance = 1e-6;    ///< Ceres: |ΔF| / F below this stops (above the simulation's noise in F)
  double parameter_tolerance = 1e-6;   ///< Ceres: |Δθ| / (|θ| + tol) below this stops
  double gradient_tolerance = 1e-12;
  bool central_differences = false;    ///< forward differences (one simulation per parameter), or central (two)
  double relative_step = 1e-3;         ///< FD step h_i = relative_step · max(|θ_i|, 1e-3 (upper − lower))
  int threads = 0;                     ///< 0 = every core
};

/// One-at-a-time sweeps (SPEC §9).
enum class SweepKind { kStandardScore, kPercent };
struct SensitivityOptions {
  SweepKind kind = SweepKind::kStandardScore;
  std::vector<double> steps = {-2, -1, 0, 1, 2};  ///< standard scores z, or percent changes
  std::vector<std::string> parameters;           ///< default: the free parameters
};

/// How to make the synthetic data an example ships (documented in the file, SPEC-free:
/// `ahtsim identify FILE --synthesize`). Nothing here is measured: every number is the
/// file's [assumption] and io/identification_file.cpp requires it (no default here), so that
/// the recipe that made a shipped recording is all in that file.
struct SyntheticRecipe {
  bool present = false;
  std::vector<std::pair<std::string, double>> truth;  ///< parameter values of the "truth"
  double rate_hz = 0;              ///< sample rate of the synthetic recording
  unsigned long long seed = 0;     ///< Gaussian noise seed
  std::vector<double> noise_sd;    ///< per channel (SI); empty: each channel's σ
  double duration_s = 0;
  // Base motion (tools/synthetic.h): x(t) = A r(t) [sin(2π f t) + h₂ sin(4π f t + φ₂)],
  // y(t) = ρ A r(t) sin(4π f t), pitch = P r(t) sin(2π f t + φ_P), r(t) a raised-cosine ramp
  // over ramp_s; sampled at rate_hz with Gaussian marker noise base_noise_m on x and y.
  double frequency_hz = 0;               ///< f
  double amplitude_m = 0;                ///< A
  double second_harmonic = 0;            ///< h₂, relative to A
  double second_harmonic_phase_rad = 0;  ///< φ₂
  double y_amplitude_ratio = 0;          ///< ρ: the vertical (second-harmonic) amplitude over A
  double pitch_amplitude_rad = 0;        ///< P
  double pitch_phase_rad = 0;            ///< φ_P
  double ramp_s = 0;
  double base_noise_m = 0;
  // Quasi-static files (Eq. 4.8): the head load as knots (times and values, linear between
  // them, every list as long as load_time_s; a missing force/torque list is zero), written
  // at rate_hz; the model markers under that load get Gaussian noise marker_noise_m (m) on
  // every coordinate. The base is the file's fixed pose (no base-motion file is written).
  std::vector<double> load_time_s;
  std::vector<double> load_force_x_N, load_force_y_N, load_torque_z_Nm;
  double marker_noise_m = 0;
};

struct Identification {
  std::string name;
  std::string origin;              ///< the file it was read from
  std::string model;               ///< reference model name or model file path
  std::vector<std::pair<std::string, double>> sets;  ///< fixed changes to the model, in order
  std::string engine = "auto";
  double accuracy = 1e-7;          ///< integrator relative tolerance
  double output_step_s = 1e-3;     ///< simulation output grid (interpolated to the data times)
  // Measured base motion (SPEC §5.1): a planar pose CSV or an OpenSim .mot/.sto (e.g. from
  // `ahtsim ik`), read by io/base_motion_storage.h and smoothed by the spline.
  std::string base_motion_file;
  std::string base_format;         ///< "csv", "mot", "sto", or "" (by the file's extension)
  /// .mot/.sto columns for x, y, pitch; unset: the ones ending _tx, _ty, _rz.
  std::optional<std::array<std::string, 3>> base_columns;
  std::optional<double> base_cutoff_hz;
  std::optional<double> base_smoothing_lambda;
  // Measured IMU channels.
  std::string data_file;
  std::string time_column = "time";
  std::string time_unit = "s";
  std::optional<double> resample_hz;  ///< anti-aliased resampling before fitting (250 → 100 Hz)
  std::vector<Channel> channels;
  double window_start_s = 0.0;
  double window_end_s = 0.0;
  ObjectiveKind objective = ObjectiveKind::kWeightedChannels;
  std::optional<double> shake_frequency_hz;  ///< Eq. 5.2's period; default: from the base motion
  QuasiStaticInputs quasi_static;            ///< Eq. 4.8 only
  std::vector<FreeParameter> parameters;
  FitOptions fit;
  SensitivityOptions sensitivity;
  SyntheticRecipe synthetic;

  int starts() const;  ///< number of starts (the longest `starts` list)
  /// Start s of every parameter (a one-value list is used by every start).
  std::vector<double> start(int s) const;
};

}  // namespace ahtsim::identify
