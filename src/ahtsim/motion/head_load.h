#pragma once
// A prescribed external load on the head body: the measured forces and torque at the head
// fixture of the quasi-static experiments (SPEC §9, Eq. 4.8; thesis §4.4.2: "the forces and
// torques that were measured experimentally were prescribed as external force boundary
// constraints"). Like BaseMotion it is a boundary condition of a run, plain data, no I/O:
// the identification tool reads the load file into this struct and the engine applies it.
//
// The load is a sagittal force (x, y) applied at a point fixed on the head body plus a
// torque about z, sampled on the shaking clock (t = 0 the start of the run; settling holds
// the load at its value at t = 0, as the base is held at its pose at t = 0). Between samples
// it is interpolated linearly; outside them it is held at the first / last sample.
// Frame: the force and torque components are expressed either in the head body's frame
// (the load cell is fixed to the skull and turns with it, as the thesis's Nano17 did:
// "expressed in the head fixture frame of reference") or in ground.
#include <string>
#include <vector>

#include "ahtsim/model/model.h"

namespace ahtsim {

enum class LoadFrame { kHead, kGround };
std::string to_string(LoadFrame frame);

/// The load at one instant: force (N) and torque about z (N·m), in the load's frame.
struct HeadLoadSample {
  double force_x_N = 0.0;
  double force_y_N = 0.0;
  double torque_z_Nm = 0.0;
};

struct HeadLoad {
  LoadFrame frame = LoadFrame::kHead;
  Vec3 point_m{0, 0, 0};  ///< where the force acts, in the head body's frame
  std::vector<double> time_s;  ///< shaking clock, strictly increasing, ≥ 1 sample
  std::vector<double> force_x_N, force_y_N, torque_z_Nm;
  std::string source;  ///< for messages and provenance

  /// Throws ahtsim::Error (naming `source`) for empty or mismatched series, non-increasing
  /// times or non-finite values.
  void validate() const;
  /// Linear interpolation at t, held constant beyond the samples.
  HeadLoadSample at(double time_s) const;
  /// One line for provenance.
  std::string describe() const;
};

}  // namespace ahtsim
