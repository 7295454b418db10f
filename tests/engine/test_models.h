#pragma once
// Small models built in code for engine tests (independent of the shipped model files).
#include <cmath>

#include "ahtsim/model/model.h"
#include "ahtsim/model/validate.h"

namespace ahtsim::testing {

/// A base body with `links` identical links hanging on z-pins below it: link i's joint is
/// `length_m` below the previous link's joint, each link's COM `length_m` below its joint.
inline Model hanging_chain(int links, double mass_kg, double length_m, double inertia_kgm2) {
  Model m;
  m.name = "chain";
  m.base_body = "base";
  m.head_body = "link" + std::to_string(links);
  m.bodies.push_back({"base", 1.0, {0, 0, 0}, {1, 1, 1, 0, 0, 0}});
  for (int i = 1; i <= links; ++i) {
    const std::string n = "link" + std::to_string(i);
    m.bodies.push_back({n, mass_kg, {0, -length_m, 0}, {inertia_kgm2, inertia_kgm2, inertia_kgm2, 0, 0, 0}});
    Joint j;
    j.name = "pin" + std::to_string(i);
    j.parent = i == 1 ? "base" : "link" + std::to_string(i - 1);
    j.child = n;
    j.frame_in_parent.position_m = {0, i == 1 ? 0.0 : -length_m, 0};
    Coordinate q;  // rotation about z from 0 at rest, unbounded
    q.name = "q" + std::to_string(i);
    j.coordinates.push_back(q);
    m.joints.push_back(j);
  }
  m.initial_state.settle_duration_s = 0.0;
  validate(m, "test model");
  return m;
}

}  // namespace ahtsim::testing
