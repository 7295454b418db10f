#pragma once
// Body-fixed X-Y-Z (1-2-3) Euler angles, the rotation convention of SPEC §1 (OpenSim
// CustomJoint; Simbody's BodyRotationSequence X, Y, Z): rotate by q1 about x, then by q2 about
// the new y, then by q3 about the newest z, so R = Rx(q1) · Ry(q2) · Rz(q3), and a vector v
// given in the rotated (child) frame is R·v in the fixed (parent) frame.
//
// A rigid transform here is (R, p): x_parent = R · x_child + p. "3 translations + 1-2-3 Euler
// angles" of a transform are p (in the parent frame) and the angles of R.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ahtsim::numerics {

/// R = Rx(q1) Ry(q2) Rz(q3) for body-fixed angles (q1, q2, q3) (rad).
Eigen::Matrix3d rotation_from_body_xyz(const Eigen::Vector3d& angles_rad);

/// The body-fixed X-Y-Z angles of a rotation matrix, with q2 in [-π/2, π/2] and q1, q3 in
/// (-π, π]. At the gimbal lock |q2| = π/2 the split between q1 and q3 is not unique: q3 = 0
/// is returned. `rotation` must be orthonormal with determinant +1 (not checked).
Eigen::Vector3d body_xyz_from_rotation(const Eigen::Matrix3d& rotation);

}  // namespace ahtsim::numerics
