#pragma once
// Body-fixed X-Y-Z (1-2-3) Euler angles of SPEC §1 (OpenSim CustomJoint semantics): the
// rotation R = Rx(a1) · Ry(a2) · Rz(a3), i.e. first about the frame's x axis, then about the
// once-rotated y axis, then about the twice-rotated z axis. A point's coordinates in the child
// frame map to the parent frame as p_parent = t + R · p_child (t: the child origin in the
// parent, the three translations applied before the rotations).
#include <Eigen/Core>

namespace ahtsim::numerics {

/// R = Rx(angles[0]) · Ry(angles[1]) · Rz(angles[2]) (rad).
Eigen::Matrix3d rotation_from_xyz_body_fixed(const Eigen::Vector3d& angles_rad);

/// The angles (a1, a2, a3) with R = Rx(a1) · Ry(a2) · Rz(a3), a2 in [−π/2, π/2] and a1, a3 in
/// (−π, π]. At the gimbal lock (|a2| = π/2) only a1 ± a3 is defined: a3 is set to 0 there.
/// `R` must be a rotation matrix (orthonormal, det +1); it is not re-orthonormalised.
Eigen::Vector3d xyz_body_fixed_from_rotation(const Eigen::Matrix3d& R);

}  // namespace ahtsim::numerics
