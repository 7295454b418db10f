#pragma once
// The coordinates of a Model in OpenSim's order (joints in model order, each joint's
// coordinates in order), with where each one lives in the Simbody system built from the model
// (engine/simbody/simbody_system.h: joint j's coordinate i is q/u number i of the joint's
// mobilizer). Shared by the inverse kinematics and inverse dynamics tools.
#include <string>
#include <vector>

#include <Simbody.h>

#include "ahtsim/engine/simbody/simbody_system.h"
#include "ahtsim/model/model.h"

namespace ahtsim::inverse {

struct CoordinateSlot {
  std::string name;
  int joint = -1;       ///< index in model.joints
  int index = -1;       ///< index within the joint's coordinates (= mobilizer q and u index)
  bool rotational = true;
  const Coordinate* coordinate = nullptr;  ///< into the model (outlives the slot)
};

std::vector<CoordinateSlot> model_coordinates(const Model& model);

/// Value (rad or m) of a coordinate in a realized-or-not state.
double coordinate_value(const SimbodySystem& sys, const SimTK::State& s, const CoordinateSlot& c);
void set_coordinate(const SimbodySystem& sys, SimTK::State& s, const CoordinateSlot& c, double q, double u);

}  // namespace ahtsim::inverse
