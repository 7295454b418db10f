#pragma once
// ahtsim Model → OpenSim 4.x model file (.osim) that OpenSim can load and simulate:
//  - bodies (mass, mass_center, inertia about the COM), gravity, markers;
//  - every joint as a CustomJoint (a joint without coordinates as a WeldJoint) with its own
//    PhysicalOffsetFrames; a joint of fixed axes becomes the SpatialTransform with axes
//    x y z x y z, LinearFunction(1, 0) on the driven axes and Constant(0) elsewhere —
//    exactly the FunctionBased mobilizer ahtsim builds — and reads back as the same joint;
//  - the prescribed base: a body named "ground" is OpenSim's Ground; any other base body
//    (the torso) hangs from Ground by a CustomJoint "<base>_base" whose coordinates
//    <base>_pitch (rotation about z), <base>_x, <base>_y (translations) are the three of
//    ahtsim's base motion, written locked at 0 (OpenSim then holds the torso still, as
//    ahtsim's settling phase does). To shake it in OpenSim, unlock them and prescribe them
//    (prescribed = true with a prescribed_function, e.g. a SimmSpline of the base columns
//    of ahtsim's timeseries.sto), or drive them with a kinematic motion file;
//  - passive laws: exponential → ExpressionBasedCoordinateForce (osim_neck_law.h), linear
//    → SpringGeneralizedForce; expression, limit and bushing forces as the same OpenSim
//    forces; each contact pair → a HuntCrossleyForce with one ContactParameters per
//    surface (per-surface stiffness and dissipation, as Simbody combines them) and
//    ContactSphere / ContactHalfSpace geometry;
//  - what OpenSim has no component for (base and head body, settling time, description,
//    IMUs) as ahtsim annotation comments (osim_annotation.h). Parameters and sources are
//    not written (their values are in the fields).
#include <string>

#include "ahtsim/model/model.h"

namespace ahtsim::io {

std::string format_osim(const Model& model);
void write_osim_file(const Model& model, const std::string& path);

}  // namespace ahtsim::io
