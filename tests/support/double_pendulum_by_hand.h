#pragma once
// A known analytic motion of a planar double pendulum and its closed-form inverse dynamics
// (Lagrange's equations), for tests of inverse dynamics: two equal links of mass m, length l
// and COM inertia I (0 for OpenSim's double_pendulum point masses), COM and next joint at l
// below each joint, angles from the downward vertical, q2 relative to link 1.
#include <array>
#include <cmath>

namespace ahtsim::test {

struct DoublePendulumMotion {
  double q1, q2, v1, v2, a1, a2;
};

/// q1 = 0.6 sin(2π t), q2 = 0.4 cos(2π 1.7 t) − 0.1, with their derivatives.
inline DoublePendulumMotion double_pendulum_motion(double t) {
  const double w1 = 2 * M_PI * 1.0, w2 = 2 * M_PI * 1.7;
  return {0.6 * std::sin(w1 * t),       0.4 * std::cos(w2 * t) - 0.1, 0.6 * w1 * std::cos(w1 * t),
          -0.4 * w2 * std::sin(w2 * t), -0.6 * w1 * w1 * std::sin(w1 * t), -0.4 * w2 * w2 * std::cos(w2 * t)};
}

/// The joint torques that produce the motion under gravity g (no other load).
inline std::array<double, 2> double_pendulum_torques(const DoublePendulumMotion& m, double mass, double l,
                                                     double I, double g) {
  const double c2 = std::cos(m.q2), h = mass * l * l * std::sin(m.q2);
  const double M11 = 2 * I + mass * l * l + mass * (2 * l * l + 2 * l * l * c2);
  const double M12 = I + mass * (l * l + l * l * c2), M22 = I + mass * l * l;
  const double g1 = 2 * mass * l * g * std::sin(m.q1) + mass * l * g * std::sin(m.q1 + m.q2);
  const double g2 = mass * l * g * std::sin(m.q1 + m.q2);
  return {M11 * m.a1 + M12 * m.a2 - h * (2 * m.v1 * m.v2 + m.v2 * m.v2) + g1,
          M12 * m.a1 + M22 * m.a2 + h * m.v1 * m.v1 + g2};
}

}  // namespace ahtsim::test
