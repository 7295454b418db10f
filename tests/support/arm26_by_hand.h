#pragma once
// OpenSim's arm26 model (../shared/data/opensim-models/arm26.osim) typed in from its XML with
// the Model types only: an independent cross-check of the .osim importer and a way to run the
// arm26 IK/ID comparisons without it. Numbers are copied from arm26.osim (bodies, joint
// frames, CustomJoint rotation axes, markers, gravity); muscles are left out (the ID setup
// excludes them). A CustomJoint's single rotation about `axis` becomes a rotation_z coordinate
// between joint frames turned so that their z is the axis (both frames turned alike, so the
// pose at q = 0 is OpenSim's). The weld of `base` to ground at (0, 0.8, 0) hangs below a
// prescribed, still "ground" body at the origin.
#include <Simbody.h>

#include "ahtsim/model/model.h"
#include "ahtsim/model/validate.h"

namespace ahtsim::testing {

inline Vec3 xyz_turning_z_to(const SimTK::Vec3& axis) {
  const SimTK::Rotation R(SimTK::UnitVec3(axis), SimTK::ZAxis);
  const SimTK::Vec3 a = R.convertRotationToBodyFixedXYZ();
  return {a[0], a[1], a[2]};
}

inline Model arm26_by_hand() {
  Model m;
  m.name = "arm26-by-hand";
  m.gravity_mps2 = {0, -9.8066, 0};
  m.base_body = "ground";
  m.head_body = "r_ulna_radius_hand";
  m.bodies = {{"ground", 1.0, {0, 0, 0}, {1, 1, 1, 0, 0, 0}},
              {"base", 1e-9, {0, 0, 0}, {1e-12, 1e-12, 1e-12, 0, 0, 0}},
              {"r_humerus", 1.864572, {0, -0.180496, 0}, {0.01481, 0.004551, 0.013193, 0, 0, 0}},
              {"r_ulna_radius_hand", 1.534315, {0, -0.181479, 0}, {0.019281, 0.001571, 0.020062, 0, 0, 0}}};
  Joint offset;
  offset.name = "offset";
  offset.parent = "ground";
  offset.child = "base";
  offset.frame_in_parent.position_m = {0, 0.8, 0};
  Joint shoulder;
  shoulder.name = "r_shoulder";
  shoulder.parent = "base";
  shoulder.child = "r_humerus";
  shoulder.frame_in_parent.position_m = {-0.017545, -0.007, 0.17};
  shoulder.frame_in_parent.orientation_rad = shoulder.frame_in_child.orientation_rad =
      xyz_turning_z_to({-0.05889802, 0.0023, 0.99826136});
  shoulder.coordinates = {{"r_shoulder_elev", Axis::kRotationZ, 0, 0, -1.57079633, 3.14159265}};
  Joint elbow;
  elbow.name = "r_elbow";
  elbow.parent = "r_humerus";
  elbow.child = "r_ulna_radius_hand";
  elbow.frame_in_parent.position_m = {0.0061, -0.2904, -0.0123};
  elbow.frame_in_parent.orientation_rad = elbow.frame_in_child.orientation_rad =
      xyz_turning_z_to({0.04940001, 0.03660001, 0.99810825});
  elbow.coordinates = {{"r_elbow_flex", Axis::kRotationZ, 0, 0, 0, 2.26892803}};
  m.joints = {offset, shoulder, elbow};
  m.markers = {{"r_acromion", "base", {-0.01256, 0.04, 0.17}},
               {"r_humerus_epicondyle", "r_humerus", {0.005, -0.2904, 0.03}},
               {"r_radius_styloid", "r_ulna_radius_hand", {-0.0011, -0.23559, 0.0943}}};
  m.initial_state.settle_duration_s = 0.0;
  validate(m, "arm26 by hand");
  return m;
}

}  // namespace ahtsim::testing
