#pragma once
// Contact onset angles (SPEC §11.1, §11.3): with every rotational joint coordinate of the
// model set to the same angle θ and the base still, the first |θ| in flexion (θ < 0) and in
// extension (θ > 0) at which each contact pair's surfaces touch. Computed by forward
// kinematics on the Simbody system (a scan at 0.005° then bisection to 1e-12 rad).
#include <optional>
#include <string>
#include <vector>

#include "ahtsim/model/model.h"

namespace ahtsim::analysis {

struct ContactOnset {
  std::string pair;
  std::optional<double> flexion_joint_angle_rad;    ///< θ < 0, or none within 90°/joint
  std::optional<double> extension_joint_angle_rad;  ///< θ > 0
  bool touching_at_neutral = false;
  int rotational_joints = 0;  ///< the head turns by this many × θ (serial sagittal chain)
};

std::vector<ContactOnset> contact_onsets(const Model& model);

}  // namespace ahtsim::analysis
