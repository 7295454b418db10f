#include "ahtsim/identify/identification.h"

#include <algorithm>

namespace ahtsim::identify {

std::string to_string(ObjectiveKind kind) {
  switch (kind) {
    case ObjectiveKind::kWeightedChannels: return "weighted channels (Eq. 3.2)";
    case ObjectiveKind::kAccelerationMagnitude: return "acceleration magnitude over the largest period (Eq. 5.2)";
    case ObjectiveKind::kMarkerDistance: return "quasi-static marker distances under the measured head load (Eq. 4.8)";
  }
  return "?";
}

int Identification::starts() const {
  size_t n = 1;
  for (const auto& p : parameters) n = std::max(n, p.starts.size());
  return static_cast<int>(n);
}

std::vector<double> Identification::start(int s) const {
  std::vector<double> out;
  for (const auto& p : parameters) out.push_back(p.starts.size() == 1 ? p.starts[0] : p.starts[s]);
  return out;
}

}  // namespace ahtsim::identify
