#pragma once
// Synthetic "measurements" for examples and tests — never real data, and every file written
// says so in its header. From an identification file's [synthetic] recipe:
//  1. a recorded-like planar base (torso) pose, sampled at rate_hz for duration_s:
//       r(t) = ½ (1 − cos(π t / ramp_s)) for t < ramp_s, else 1 (a smooth onset)
//       x(t) = A r(t) [sin(2π f t) + h₂ sin(4π f t + φ₂)],  y(t) = ρ A r(t) sin(4π f t),
//       pitch(t) = P r(t) sin(2π f t + φ_P)  (every symbol a recipe field, identify/identification.h),
//     plus independent Gaussian noise of base_noise_m on x and y (marker noise);
//  2. the model (with the recipe's truth values) simulated under the spline of that pose,
//     exactly as the identification will drive it, each channel sampled at rate_hz and
//     Gaussian noise of noise_sd (when not given: the channel's σ, e.g. the stationary sensor
//     noise of SPEC §9) added.
// Noise: Box–Muller from the study layer's reproducible uniforms (study/sampling.h), stream
// = channel index (base: 1000 + coordinate), so a seed gives the same numbers on every platform.
#include <string>

#include "ahtsim/identify/identification.h"
#include "ahtsim/numerics/time_series.h"

namespace ahtsim::tools {

/// Columns x [m], y [m], pitch [rad] (io/csv_file.h's planar pose).
TimeSeries synthetic_base_pose(const identify::SyntheticRecipe& recipe);

/// Columns named by each channel's file column, in SI units, on the recording's clock; the
/// base motion file of `id` must exist (write synthetic_base_pose first).
TimeSeries synthetic_recording(const identify::Identification& id);

/// Gaussian samples N(0, sd²), reproducible from (seed, stream).
std::vector<double> gaussian_noise(unsigned long long seed, unsigned long long stream, size_t count, double sd);

/// Quasi-static marker files (Eq. 4.8): the head load sampled at rate_hz from the recipe's
/// knots (columns named as [head_load] says, in its units), written first; then the model with
/// the truth values, torso fixed, under that load: its markers sampled at rate_hz with
/// Gaussian noise marker_noise_m (stream = channel index), as a TRC file in mm. Returns the paths.
std::vector<std::string> write_synthetic_quasi_static(const identify::Identification& id);

/// Writes the base pose and the recording named by `id` (atomically, with a "SYNTHETIC"
/// header naming the command; the pose as CSV, or as an OpenSim motion file in degrees when
/// the base motion file is .mot/.sto — columns base_motion.columns or base_tx, base_ty, base_rz); returns the paths written. Throws ahtsim::Error without a
/// [synthetic] section.
std::vector<std::string> write_synthetic_data(const identify::Identification& id);

}  // namespace ahtsim::tools
