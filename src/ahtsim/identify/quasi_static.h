#pragma once
// The quasi-static marker objective's inputs and outputs (SPEC §9, Eq. 4.8, Eq. 4.9; thesis
// §4.4.2): the head held by an external load measured at the head fixture, the torso fixed,
// the head markers tracked optically.
//
// What the thesis did, and what this does: "the forces and torques that were measured
// experimentally were prescribed as external force boundary constraints ... a forward
// dynamics simulation was performed and the model-predicted and experimental marker
// positions were compared" (§4.4.2, Fig. 4.8). So the model is not solved for static
// equilibrium frame by frame: it is simulated forward in time under the measured load
// (motion/head_load.h, applied by the engine), with its damping, because "although
// quasi-static loading was assumed, the head was loaded at a non-zero velocity, which meant
// that damping in the joints needed to be modelled" (§4.4.3). The thesis started from an IK
// pose; here the run settles with the torso still under the load's first sample (the
// engines' settling phase), i.e. it starts at the equilibrium that load holds.
//
// Clocks: the marker file, the load file and (when given) the base-motion file share one
// clock. The simulation's t = 0 is the base motion's first sample, or, with the torso fixed,
// the load's first sample.
//
// Marker positions of the model come from the recorded base pose and coordinates of the run
// (forward kinematics of the Simbody system built from the model), so they are the same
// whichever engine ran.
#include <memory>
#include <string>
#include <vector>

#include "ahtsim/identify/identification.h"
#include "ahtsim/model/model.h"
#include "ahtsim/motion/head_load.h"
#include "ahtsim/motion/marker_trajectories.h"
#include "ahtsim/numerics/time_series.h"

namespace ahtsim::identify {

struct MeasuredData;

/// The model with the identification's fixture markers added ([[markers.marker]] with a
/// body), checked: every listed marker exists. Throws ahtsim::Error naming the field.
void add_fixture_markers(const Identification& id, Model& model);

/// The measured marker coordinates (m, lab frame = model ground) of every marker channel, in
/// the window, from the marker file's trajectories `trc`. Throws for a missing marker, a
/// window outside the record or a missing sample inside it (naming file, marker, frame and time).
MeasuredData marker_data(const Identification& id, const MarkerTrajectories& trc);

/// The head load on the simulation clock (recording time − t0_s) from the head-load file's
/// SI columns force_x [N], force_y [N], torque_z [N*m] (io/identification_inputs.h reads
/// them), checked to cover [t0_s, window end].
std::shared_ptr<const HeadLoad> measured_head_load(const Identification& id, const TimeSeries& load, double t0_s);

/// Model marker coordinates (m, ground) for every marker channel of `channels` at the times
/// `sim_times_s` (simulation clock), from the run's base_x, base_y, base_pitch and coordinate
/// columns (linear interpolation between output samples).
std::vector<std::vector<double>> simulated_marker_channels(const Model& model, const TimeSeries& run,
                                                           const std::vector<Channel>& channels,
                                                           const std::vector<double>& sim_times_s);

/// Marker RMSE of Eq. 4.9 per marker, √(Σ_t d_t² / n), and over all, √(F / (M n)), F = Σ_t Σ_i d²,
/// from the marker channels (d² summed over each marker's axes).
struct MarkerRmse {
  std::vector<std::string> markers;
  std::vector<double> rmse_m;
  double total_m = 0.0;
};
MarkerRmse marker_rmse_of(const std::vector<Channel>& channels, const std::vector<std::vector<double>>& simulated,
                          const std::vector<std::vector<double>>& measured);

}  // namespace ahtsim::identify
