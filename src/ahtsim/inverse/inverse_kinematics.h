#pragma once
// Inverse kinematics (SPEC §9.1, thesis Eq. 2.6), frame by frame, as OpenSim's
// InverseKinematicsSolver does it: Simbody's Assembler on the Simbody system built from the
// model, with
//   - a Markers assembly condition (goal Σ_i w_i ‖x_i^exp − x_i(q)‖²), one marker per model
//     marker that has a weight > 0 and a trajectory in the data; a missing observation (NaN)
//     drops that marker from that frame (Simbody's Markers ignores NaN observations);
//   - one QValue goal per coordinate task (ω_j (q_j^exp − q_j)²);
//   - locked coordinates held at their default value (Assembler::lockQ) and clamped ones kept
//     within their range (Assembler::restrictQ) — exactly OpenSim's AssemblySolver rule: a
//     coordinate's range binds only when the coordinate is clamped;
//   - the prescribed base held where the model's base pose puts it (lockMobilizer);
//   - the first frame solved by assemble() from the model's default pose, each later frame by
//     track() warm-started from the previous solution.
// Accuracy is the Assembler's (OpenSim's <accuracy>); system constraints are enforced with
// the given weight (∞ = exactly, OpenSim's default).
// Marker errors are reported per frame as OpenSim's IK log does: total squared error Σ d_i²
// (unweighted, m²), RMS = √(Σ d_i² / n) and the largest d_i with its marker, over the markers
// observed in that frame.
#include <array>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ahtsim/motion/marker_trajectories.h"
#include "ahtsim/model/model.h"
#include "ahtsim/numerics/time_series.h"

namespace ahtsim::inverse {

struct IkCoordinateGoal {
  std::string coordinate;
  double weight = 1.0;
  std::function<double(double)> value;  ///< target (rad or m) as a function of time
};

struct IkProblem {
  std::map<std::string, double> marker_weights;  ///< markers to track and their weights
  std::vector<IkCoordinateGoal> coordinate_goals;
  std::optional<std::array<double, 2>> time_range_s;  ///< frames with t in [t0, t1]
  double accuracy = 1e-5;
  double constraint_weight = 1e300;  ///< ≥ 1e300 means infinite (strict)
};

struct IkFrameError {
  double time_s = 0.0;
  double total_squared_m2 = 0.0;
  double rms_m = 0.0;
  double max_m = 0.0;
  std::string max_marker;
  size_t markers = 0;  ///< observed markers in this frame
};

struct IkSolution {
  TimeSeries coordinates;  ///< every model coordinate, rad or m (units "rad" / "m")
  std::vector<IkFrameError> errors;
  std::vector<std::string> markers_used;
};

/// Throws ahtsim::Error if no marker can be tracked, a weighted marker or coordinate is not in
/// the model, or the Assembler fails on a frame (naming the frame and time).
IkSolution solve_inverse_kinematics(const Model& model, const MarkerTrajectories& markers,
                                    const IkProblem& problem,
                                    const std::function<void(size_t, size_t)>& progress = {});

}  // namespace ahtsim::inverse
