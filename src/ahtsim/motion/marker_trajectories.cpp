#include "ahtsim/motion/marker_trajectories.h"

namespace ahtsim {

int MarkerTrajectories::find(const std::string& name) const {
  for (size_t i = 0; i < marker_names.size(); ++i)
    if (marker_names[i] == name) return static_cast<int>(i);
  return -1;
}

}  // namespace ahtsim
