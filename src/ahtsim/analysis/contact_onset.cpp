#include "ahtsim/analysis/contact_onset.h"

#include <cmath>

#include "ahtsim/engine/simbody/simbody_system.h"

namespace ahtsim::analysis {
namespace {

struct Posed {
  const Model& m;
  FixedBaseMotion base;  // declared before sys, which keeps a reference to it
  SimbodySystem sys;
  SimTK::State state;

  explicit Posed(const Model& model) : m(model), sys(model, base), state(sys.make_state(model, 0.0)) {}

  // Signed gap of a pair (m): negative when the surfaces overlap.
  double gap(const ContactPair& pr, double theta) {
    for (size_t ji = 0; ji < m.joints.size(); ++ji)
      for (size_t i = 0; i < m.joints[ji].coordinates.size(); ++i)
        sys.joint_mobods[ji].setOneQ(state, static_cast<int>(i),
                                     coordinate_is_rotation(m.joints[ji], i) ? theta : 0.0);
    sys.system.realize(state, SimTK::Stage::Position);
    const ContactSurface& a = m.surfaces[pr.surface1_index];
    const ContactSurface& b = m.surfaces[pr.surface2_index];
    auto centre = [&](const ContactSurface& s) {
      return sys.mobods[s.body_index].findStationLocationInGround(state, to_transform(s.frame).p());
    };
    if (a.shape == ShapeKind::kSphere && b.shape == ShapeKind::kSphere)
      return (centre(a) - centre(b)).norm() - a.radius_m - b.radius_m;
    const ContactSurface& plane = a.shape == ShapeKind::kHalfSpace ? a : b;
    const ContactSurface& ball = a.shape == ShapeKind::kHalfSpace ? b : a;
    const SimTK::Rotation R = sys.mobods[plane.body_index].getBodyRotation(state) * to_transform(plane.frame).R();
    const SimTK::Vec3 outward = -(R.x().asVec3());
    return SimTK::dot(centre(ball) - centre(plane), outward) - ball.radius_m;
  }

  std::optional<double> first_touch(const ContactPair& pr, double direction) {
    const double step = direction * 0.005 * M_PI / 180.0, limit = M_PI / 2;
    double prev = 0.0;
    for (double th = step; std::abs(th) <= limit; th += step) {
      if (gap(pr, th) <= 0) {
        double lo = prev, hi = th;
        for (int i = 0; i < 60; ++i) {
          const double mid = 0.5 * (lo + hi);
          (gap(pr, mid) <= 0 ? hi : lo) = mid;
        }
        return 0.5 * (lo + hi);
      }
      prev = th;
    }
    return std::nullopt;
  }
};

}  // namespace

std::vector<ContactOnset> contact_onsets(const Model& model) {
  Posed posed(model);
  int rotational = 0;
  for (const auto& j : model.joints)
    for (size_t i = 0; i < j.coordinates.size(); ++i) rotational += coordinate_is_rotation(j, i) ? 1 : 0;
  std::vector<ContactOnset> out;
  for (const auto& pr : model.pairs) {
    ContactOnset o;
    o.pair = pr.name;
    o.rotational_joints = rotational;
    o.touching_at_neutral = posed.gap(pr, 0.0) <= 0;
    if (!o.touching_at_neutral) {
      o.flexion_joint_angle_rad = posed.first_touch(pr, -1.0);
      o.extension_joint_angle_rad = posed.first_touch(pr, +1.0);
    }
    out.push_back(o);
  }
  return out;
}

}  // namespace ahtsim::analysis
