#pragma once
// Inverse dynamics (SPEC §2, thesis Eq. 2.7): τ = M(q) q̈ − G(q) − C(q, q̇) − τ_ext, the
// generalized forces that produce a known motion, with the coordinates prepared as OpenSim 4's
// InverseDynamicsTool prepares them (opensim-core OpenSim/Tools/InverseDynamicsTool.cpp::run,
// Common/Storage.cpp pad/lowpassIIR/resample, Common/Signal.cpp Pad/LowpassIIR,
// Common/GCVSplineSet):
//   1. if the cutoff f_c ≥ 0: pad every column (time included) by N/2 samples by odd
//      reflection (numerics/reflection_pad.h); if the (padded) times are not exactly equally
//      spaced (mean step − smallest step > machine ε, as in files written with 8 decimals),
//      resample every column on the smallest step from the first padded time with the quintic
//      GCV spline (Storage::resample(dt, 5)); then low-pass each column with the 3rd-order
//      Butterworth filter forward and backward at that step (numerics/butterworth_lowpass.h);
//   2. degrees → radians for rotational coordinates (a linear map, so before or after the
//      filter is the same);
//   3. a quintic GCV spline per coordinate (numerics/gcv_spline.h, error variance 0: OpenSim's
//      GCVSplineSet(5, ...)) over the (padded, filtered) samples gives q, q̇ = s', q̈ = s'';
//      coordinates absent from the file stay at their default value (OpenSim: a Constant);
//   4. the solve times are the prepared samples from the one at or before the start of the
//      time range to the one at or before its end (Storage::findIndex), so with the filter they
//      are the resampled times (e.g. −2e-7 s for a first sample written as 0). Unlike OpenSim,
//      the range is clipped to the span of the given samples: padded samples are never solved.
// Then at each time Simbody's SimbodyMatterSubsystem::calcResidualForceIgnoringConstraints
// with the applied forces of the system (gravity, the model's joint laws and contacts) gives
// τ, exactly as OpenSim's InverseDynamicsSolver does. The base is prescribed by the model's
// base pose (held still). External loads (an external_loads_file, inverse/external_loads.h)
// are added to the applied body forces at each time, so τ = τ_without − Jᵀ·F; like OpenSim's
// ExternalForces (not members of the model's ForceSet) they are never removed by
// forces_to_exclude.
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ahtsim/model/model.h"
#include "ahtsim/numerics/time_series.h"

namespace ahtsim::inverse {

struct ExternalLoadSet;

struct IdProblem {
  double lowpass_cutoff_hz = -1.0;  ///< < 0: no filter
  std::optional<std::array<double, 2>> time_range_s;
  /// OpenSim's forces_to_exclude: "All" (every force but gravity), group names that match
  /// nothing ahtsim imports ("Muscles", "Actuators"), or names of joint laws.
  std::vector<std::string> forces_to_exclude;
  std::shared_ptr<const ExternalLoadSet> external_loads;  ///< none when null
};

struct IdSolution {
  TimeSeries generalized_forces;  ///< <coordinate>_moment (N·m) / <coordinate>_force (N)
  std::vector<std::string> notes; ///< e.g. which exclusions matched nothing, resampling
  double sample_step_s = 0.0;     ///< the filter's step (when filtered)
  bool resampled = false;
};

/// `coordinates` in radians / metres (columns named as model coordinates; others are
/// ignored with a note). Throws ahtsim::Error for too few samples, a bad cutoff or an
/// exclusion ahtsim cannot apply.
IdSolution solve_inverse_dynamics(const Model& model, const TimeSeries& coordinates, const IdProblem& problem,
                                  const std::function<void(size_t, size_t)>& progress = {});

/// The columns prepared by steps 1–3 above (exposed for tests): times and the spline of
/// each column.
struct PreparedCoordinates {
  std::vector<double> times;  ///< the samples the splines pass through
  std::vector<std::string> names;
  std::vector<std::function<double(double, int)>> splines;  ///< (t, derivative order)
  double step_s = 0.0;
  bool resampled = false;
  double data_first_s = 0.0, data_last_s = 0.0;  ///< span of the given (unpadded) samples
};
PreparedCoordinates prepare_coordinates(const TimeSeries& coordinates, double lowpass_cutoff_hz);

}  // namespace ahtsim::inverse
