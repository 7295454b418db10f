#pragma once
// OpenSim ExternalForces bound to a model and their data (by io/external_loads_binding.h,
// from io/osim/external_loads_file.h), and applied as OpenSim 4's ExternalForce::computeForce
// applies them:
//   - each force, point and torque component is a function of time through the data file's
//     samples, as ExternalForce::extendConnectToModel builds it: one sample → a constant,
//     two or three → piecewise linear, four or more → an interpolating natural cubic GCV
//     spline (GCVSpline(3, …), error variance 0; Simbody's SplineFitter, numerics/gcv_spline.h).
//     The load data are not filtered: OpenSim 4 filters only the coordinates
//     (lowpass_cutoff_frequency_for_coordinates); the load-kinematics file and its cutoff are
//     no longer used by OpenSim 4 and are ignored here too (with a note);
//   - the force and the torque are expressed in force_expressed_in_body and re-expressed in
//     ground at the current pose; the point is expressed in point_expressed_in_body and
//     re-expressed in applied_to_body at the current pose (so a point given in ground is
//     the ground point at that instant); no point: the body origin;
//   - the force acts at that point of applied_to_body, the torque on applied_to_body;
//   - the data must cover the solve times (to kLoadTimeTolerance_s): Simbody's spline is not
//     defined outside its samples (OpenSim's release build extrapolates it; ahtsim refuses).
// Frames are model bodies by name (OpenSim 4 also accepts "/bodyset/<name>"), or ground.
// Unlike OpenSim 4, which warns and assumes ground, an unknown force_expressed_in_body /
// point_expressed_in_body is an error: a silently misplaced load changes every torque.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "ahtsim/engine/simbody/simbody_system.h"
#include "ahtsim/model/model.h"
#include "ahtsim/numerics/time_series.h"

namespace ahtsim::inverse {

/// A model frame: a body index, or −1 for ground (a model without a body named "ground").
using FrameIndex = int;

/// The body's name, or "ground" for −1.
std::string frame_name(const Model& model, FrameIndex frame);

struct ExternalLoad {
  std::string name;
  FrameIndex applied_to = -1, force_frame = -1, point_frame = -1;
  bool has_force = false, has_point = false, has_torque = false;
  std::array<std::function<double(double)>, 3> force, point, torque;  ///< of time (s)
  std::array<std::string, 3> force_columns, point_columns, torque_columns;
};

/// How far (s) a solve time may lie outside the load data and still use the end sample
/// (e.g. the −2e-7 s of OpenSim's resampled coordinates against loads sampled from 0 s).
constexpr double kLoadTimeTolerance_s = 1e-6;

struct ExternalLoadSet {
  std::vector<ExternalLoad> loads;
  std::string datafile;
  double data_first_s = 0, data_last_s = 0;  ///< span of the data samples
  std::vector<std::string> notes;
};

/// Adds the loads at time `t` (state realized to Position at least) to `body_forces`
/// (Simbody's rigid-body force vector, spatial forces in ground).
void apply_external_loads(const ExternalLoadSet& set, const SimbodySystem& sys, const SimTK::State& s, double t,
                          SimTK::Vector_<SimTK::SpatialVec>& body_forces);

}  // namespace ahtsim::inverse
