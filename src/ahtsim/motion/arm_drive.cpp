#include "ahtsim/motion/arm_drive.h"

#include <cmath>

#include <fmt/format.h>

#include "ahtsim/error.h"
#include "ahtsim/laws/coordinate_limit.h"

namespace ahtsim {

double torque_ramp(double t, double ramp_s) {
  if (t <= 0.0) return ramp_s > 0.0 ? 0.0 : 1.0;
  if (!(ramp_s > 0.0) || t >= ramp_s) return 1.0;
  const double u = t / ramp_s;
  return u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
}

ArmTorqueEvaluator::ArmTorqueEvaluator(const ArmTorqueProfile& profile) : profile_(profile) {
  for (int j = 0; j < 3; ++j) {
    const JointTorqueProfile& p = profile_.joints[j];
    if (p.knot_time_s.empty()) continue;
    if (p.knot_time_s.size() != p.knot_torque_Nm.size() || p.knot_time_s.size() < 2)
      throw Error(fmt::format("torque profile, joint {}: a knot spline needs at least two knots and one torque per time", j));
    ScalarFunction f;
    f.kind = FunctionKind::kSimmSpline;
    f.x = p.knot_time_s;
    f.y = p.knot_torque_Nm;
    splines_[j] = std::make_shared<numerics::FunctionEvaluator>(f);
  }
}

std::array<double, 3> ArmTorqueEvaluator::at(double t) const {
  const double r = torque_ramp(t, profile_.ramp_s);
  std::array<double, 3> out{0, 0, 0};
  if (r == 0.0) return out;
  for (int j = 0; j < 3; ++j) {
    double p = 0.0;
    if (splines_[j]) {
      p = (*splines_[j])(t, 0);
    } else {
      for (const TorqueHarmonic& h : profile_.joints[j].harmonics)
        p += h.amplitude_Nm * std::sin(2.0 * M_PI * h.frequency_hz * t + h.phase_rad);
    }
    out[j] = r * p;
  }
  return out;
}

std::array<double, 3> arm_applied_torques(const ArmDrive& d, const ArmTorqueEvaluator& profile,
                                          const std::array<double, 3>& static_Nm, double t, std::array<bool, 3>* bound) {
  std::array<double, 3> tau = profile.at(t);
  for (int j = 0; j < 3; ++j) {
    const double v = d.arms * tau[j] + (d.profile.add_static_torque ? static_Nm[j] : 0.0);
    const double hi = d.arms * d.limit_positive_Nm[j], lo = -d.arms * d.limit_negative_Nm[j];
    const bool clamp = v > hi || v < lo;
    if (bound) (*bound)[j] = clamp;
    tau[j] = clamp ? (v > hi ? hi : lo) : v;
  }
  return tau;
}

double arm_range_torque(const ArmDrive& d, int j, double q, double qd) {
  const ArmRange& r = d.ranges[j];
  CoordinateLimitForce f;
  f.upper_limit = r.upper_rad, f.lower_limit = r.lower_rad, f.transition = r.transition_rad;
  f.upper_stiffness = f.lower_stiffness = d.arms * r.stiffness_Nm_per_rad;
  f.damping = d.arms * r.damping_Nms_per_rad;
  return f.upper_stiffness > 0 ? laws::coordinate_limit_force(f, q, qd) : 0.0;
}

void check_arm_drive(const ArmDrive& d) {
  if (d.arms < 1) throw Error("torque-driven arm: arms = " + std::to_string(d.arms) + ": must be at least 1");
  for (int i = 0; i < 3; ++i) {
    const ArmDriveSegment& s = d.segments[i];
    if (!(s.length_m > 0) || !(s.mass_kg > 0) || !(s.inertia_zz_kgm2 > 0))
      throw Error("torque-driven arm: segment " + std::to_string(i) + " needs a positive length, mass and inertia");
    if (!(d.limit_positive_Nm[i] > 0) || !(d.limit_negative_Nm[i] > 0))
      throw Error("torque-driven arm: joint " + std::to_string(i) + " needs positive torque limits");
  }
}

std::string ArmDrive::describe() const {
  const char* names[3] = {"shoulder", "elbow", "wrist"};
  std::string s = fmt::format("torque-driven arm ({} arms as one, SPEC §14.1); ramp {} s{}", arms, profile.ramp_s,
                              profile.add_static_torque ? ", plus the static torque" : ", no static torque added");
  for (int j = 0; j < 3; ++j) {
    const JointTorqueProfile& p = profile.joints[j];
    if (!p.knot_time_s.empty())
      s += fmt::format("; {}: spline of {} knots", names[j], p.knot_time_s.size());
    else {
      s += fmt::format("; {}:", names[j]);
      if (p.harmonics.empty()) s += " 0";
      for (const TorqueHarmonic& h : p.harmonics)
        s += fmt::format(" {} N·m at {} Hz, phase {} rad;", h.amplitude_Nm, h.frequency_hz, h.phase_rad);
      if (s.back() == ';') s.pop_back();
    }
  }
  return s;
}

}  // namespace ahtsim
