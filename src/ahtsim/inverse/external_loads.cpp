#include "ahtsim/inverse/external_loads.h"

namespace ahtsim::inverse {
namespace {

const SimTK::MobilizedBody& mobod(const SimbodySystem& sys, FrameIndex i) {
  return i < 0 ? static_cast<const SimTK::MobilizedBody&>(sys.matter.getGround()) : sys.mobods[static_cast<size_t>(i)];
}

SimTK::Vec3 at(const std::array<std::function<double(double)>, 3>& f, double t) { return {f[0](t), f[1](t), f[2](t)}; }

}  // namespace

std::string frame_name(const Model& model, FrameIndex frame) {
  return frame < 0 ? std::string("ground") : model.bodies[static_cast<size_t>(frame)].name;
}

void apply_external_loads(const ExternalLoadSet& set, const SimbodySystem& sys, const SimTK::State& s, double t,
                          SimTK::Vector_<SimTK::SpatialVec>& body_forces) {
  for (const ExternalLoad& l : set.loads) {
    const SimTK::MobilizedBody& body = mobod(sys, l.applied_to);
    if (l.has_force) {
      const SimTK::Vec3 force = mobod(sys, l.force_frame).expressVectorInGroundFrame(s, at(l.force, t));
      SimTK::Vec3 station(0);  // default: the body origin
      if (l.has_point) station = mobod(sys, l.point_frame).findStationLocationInAnotherBody(s, at(l.point, t), body);
      body.applyForceToBodyPoint(s, station, force, body_forces);
    }
    if (l.has_torque)
      body.applyBodyTorque(s, mobod(sys, l.force_frame).expressVectorInGroundFrame(s, at(l.torque, t)), body_forces);
  }
}

}  // namespace ahtsim::inverse
