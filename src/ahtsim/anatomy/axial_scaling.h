#pragma once
// Scaling a generic spine model to a subject (SPEC §10; thesis §5.3.1): every joint is stretched
// along its axis (the parent joint frame's y) by an amount chosen by linear least squares so
// that the model's landmarks, in the neutral pose, match the subject's measured ones; then the
// stretch is locked into the joint frames (stretch_axially, spinal_joint.h).
//
// Both landmark sets are compared in the base bone's frame: the measured landmarks are mapped
// into the subject's base frame, built by the base's frame rule from the measured base
// landmarks (so the measurement may be in any coordinate system, e.g. the CT scanner's). A
// landmark on bone b moves with every stretch between the base and b:
//     x_model(s) = x0 + Σ_{joints j below b} s_j · u_j,   u_j = axis of joint j in the base frame,
// and s minimises Σ |x_model − x_measured|². With `equal_stretch` one amount is shared by all
// joints (the thesis's "uniform amounts"; the only choice when only the most distal bone is
// measured), otherwise each joint has its own (needs landmarks on every moving bone).
#include <map>
#include <string>
#include <vector>

#include "ahtsim/anatomy/model_builder.h"

namespace ahtsim::anatomy {

struct ScalingInput {
  /// Measured landmark positions per bone, one common coordinate system (m).
  std::map<std::string, Landmarks> measured;
  bool equal_stretch = true;
};

struct LandmarkResidual {
  std::string bone, landmark;
  double before_m = 0.0, after_m = 0.0;  ///< distance model–measured before/after scaling
};

struct ScalingResult {
  std::vector<double> stretch_m;  ///< per joint, in AnatomyBuild::joints order
  std::vector<LandmarkResidual> residuals;
  double rms_before_m = 0.0, rms_after_m = 0.0;
};

/// Fits the stretches and applies them to `build.joints[*].joint` (and `used`). Throws
/// ahtsim::Error when the base's measured landmarks are missing, no moving bone has a measured
/// landmark that the model also has, or per-joint stretches are not all determined.
ScalingResult fit_axial_stretch(AnatomyBuild& build, FrameRule base_rule, const ScalingInput& input);

}  // namespace ahtsim::anatomy
