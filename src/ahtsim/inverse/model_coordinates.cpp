#include "ahtsim/inverse/model_coordinates.h"

namespace ahtsim::inverse {

std::vector<CoordinateSlot> model_coordinates(const Model& model) {
  std::vector<CoordinateSlot> out;
  for (size_t j = 0; j < model.joints.size(); ++j)
    for (size_t i = 0; i < model.joints[j].coordinates.size(); ++i) {
      const Coordinate& c = model.joints[j].coordinates[i];
      out.push_back({c.name, static_cast<int>(j), static_cast<int>(i), coordinate_is_rotation(model.joints[j], i), &c});
    }
  return out;
}

double coordinate_value(const SimbodySystem& sys, const SimTK::State& s, const CoordinateSlot& c) {
  return sys.joint_mobods[c.joint].getOneQ(s, c.index);
}

void set_coordinate(const SimbodySystem& sys, SimTK::State& s, const CoordinateSlot& c, double q, double u) {
  sys.joint_mobods[c.joint].setOneQ(s, c.index, q);
  sys.joint_mobods[c.joint].setOneU(s, c.index, u);
}

}  // namespace ahtsim::inverse
