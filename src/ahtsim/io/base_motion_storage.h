#pragma once
// Measured base motion from an OpenSim motion file (.mot / .sto), e.g. the result of
// `ahtsim ik` on torso markers (the thesis's pipeline, SPEC §5.1 and §9.1): three named
// coordinate columns are mapped to the planar base pose x, y, pitch and fitted by
// SplineBaseMotion (motion/spline_base_motion.h) exactly like a CSV base pose.
//
// Column choice: `columns` = {x, y, pitch} names when given (`--base-columns X,Y,PITCH`);
// otherwise the file's one column ending in "_tx", its one ending in "_ty" and its one ending
// in "_rz" (OpenSim's names for the x/y translations and the rotation about z of a
// PlanarJoint, FreeJoint or CustomJoint, e.g. torso_tx, torso_ty, torso_rz). Anything
// ambiguous or missing is an error that lists the file's columns.
// Units: x and y are metres (Storage files are SI); pitch is in degrees when the header says
// inDegrees=yes, else radians. The coordinates are taken as the base pose in the model's
// ground frame (x anterior, y superior, pitch about z: SPEC §1) — a torso IK in a lab frame
// whose axes differ must be expressed in those axes first.
// Shaking time 0 is the file's first sample.
#include <array>
#include <memory>
#include <optional>
#include <string>

#include "ahtsim/motion/spline_base_motion.h"
#include "ahtsim/numerics/time_series.h"

namespace ahtsim::io {

using BaseColumns = std::array<std::string, 3>;

/// The pose columns x_m, y_m, pitch_rad (SI) read from the storage file.
TimeSeries read_planar_pose_storage(const std::string& path, const std::optional<BaseColumns>& columns);

/// A base motion from a .csv (io/base_motion_csv.h; `columns` must be empty) or a .mot/.sto
/// file, chosen by the file's extension.
std::unique_ptr<SplineBaseMotion> read_base_motion(const std::string& path, double cutoff_hz,
                                                   const std::optional<BaseColumns>& columns);

}  // namespace ahtsim::io
