#pragma once
// OpenSim's CoordinateLimitForce (OpenSim/Simulation/Model/CoordinateLimitForce.cpp), in SI
// units (OpenSim's file gives rotational limits, widths, stiffnesses and damping per
// degree; the importer converts them). With the quintic step
//     S(x; x₀, x₁, y₀, y₁) = y₀ + (y₁ − y₀) s(u),  s(u) = 10u³ − 15u⁴ + 6u⁵,  u = (x − x₀)/(x₁ − x₀)
// clamped to [0, 1] (SimTK::Function::Step),
//     K_up(q) = S(q; q_up, q_up + w, 0, K_u),   K_low(q) = S(q; q_low − w, q_low, K_l, 0)
//     f = −K_up (q − q_up) + K_low (q_low − q) − c (K_up/K_u + K_low/K_l) q̇
// (w the transition width, c the damping).
#include "ahtsim/model/model.h"

namespace ahtsim::laws {

/// SimTK::Function::Step's smooth step from y0 at x0 to y1 at x1.
inline double quintic_step(double x, double x0, double x1, double y0, double y1) {
  if (x <= x0) return y0;
  if (x >= x1) return y1;
  const double u = (x - x0) / (x1 - x0);
  return y0 + (y1 - y0) * u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
}

/// Generalized force of the limit (N·m or N) at coordinate value q and speed qdot.
inline double coordinate_limit_force(const CoordinateLimitForce& f, double q, double qdot) {
  const double k_up = quintic_step(q, f.upper_limit, f.upper_limit + f.transition, 0.0, f.upper_stiffness);
  const double k_low = quintic_step(q, f.lower_limit - f.transition, f.lower_limit, f.lower_stiffness, 0.0);
  const double on_up = f.upper_stiffness > 0 ? k_up / f.upper_stiffness : 0.0;
  const double on_low = f.lower_stiffness > 0 ? k_low / f.lower_stiffness : 0.0;
  return -k_up * (q - f.upper_limit) + k_low * (f.lower_limit - q) - f.damping * (on_up + on_low) * qdot;
}

}  // namespace ahtsim::laws
