#include "ahtsim/motion/arm_drive.h"

#include <cmath>

#include <fmt/format.h>

#include "ahtsim/error.h"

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
