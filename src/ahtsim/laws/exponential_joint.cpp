#include "ahtsim/laws/exponential_joint.h"

#include <cmath>

namespace ahtsim::laws {
namespace {

// Exponent beyond which a branch continues linearly (SPEC §13).
constexpr double kMaxExponent = 40.0;

// One exponential branch g(u) = k (exp(B u) − 1) for u ≥ 0, continued linearly past
// B u = kMaxExponent, with its slope.
TorqueAndSlope branch(double k, double B, double u) {
  const double z = B * u;
  if (z <= kMaxExponent) {
    const double e = std::exp(z);
    return {k * (e - 1.0), k * B * e};
  }
  const double e = std::exp(kMaxExponent);
  const double u0 = kMaxExponent / B;
  return {k * (e - 1.0) + k * B * e * (u - u0), k * B * e};
}

// Cubic Hermite on [a, b] with values/slopes (pa, ma), (pb, mb), evaluated at x.
TorqueAndSlope hermite(double a, double b, double pa, double ma, double pb, double mb, double x) {
  const double h = b - a;
  const double s = (x - a) / h;
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s;
  const double h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  const double value = h00 * pa + h10 * h * ma + h01 * pb + h11 * h * mb;
  const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1;
  const double d01 = -6 * s2 + 6 * s, d11 = 3 * s2 - 2 * s;
  const double slope = (d00 * pa + d01 * pb) / h + d10 * ma + d11 * mb;
  return {value, slope};
}

// T(φ), with the blend's ends from `ends` when given, else computed here.
TorqueAndSlope elastic_torque(const ExponentialLaw& law, const ExponentialBlendEnds* ends, double phi) {
  const double delta = law.blend_half_width_rad;
  const double ke = law.k_extension_Nm, Be = law.B_extension_per_rad;
  const double kf = law.k_flexion_Nm, Bf = law.B_flexion_per_rad;
  if (phi >= delta) return branch(ke, Be, phi);
  if (phi <= -delta) {
    // T(φ) = −k_f (exp(−B_f φ) − 1) = −g_f(−φ), so T′(φ) = g_f′(−φ).
    TorqueAndSlope g = branch(kf, Bf, -phi);
    return {-g.torque_Nm, g.slope_Nm_per_rad};
  }
  const double m0 = ends ? ends->slope_at_zero_Nm_per_rad : 0.5 * (kf * Bf + ke * Be);
  if (phi >= 0) {
    TorqueAndSlope end = ends ? ends->extension_end : branch(ke, Be, delta);
    return hermite(0.0, delta, 0.0, m0, end.torque_Nm, end.slope_Nm_per_rad, phi);
  }
  TorqueAndSlope g = ends ? ends->flexion_end : branch(kf, Bf, delta);
  return hermite(-delta, 0.0, -g.torque_Nm, g.slope_Nm_per_rad, 0.0, m0, phi);
}

}  // namespace

TorqueAndSlope exponential_elastic_torque(const ExponentialLaw& law, double phi) { return elastic_torque(law, nullptr, phi); }

TorqueAndSlope exponential_elastic_torque(const ExponentialLaw& law, const ExponentialBlendEnds& ends, double phi) {
  return elastic_torque(law, &ends, phi);
}

ExponentialBlendEnds exponential_blend_ends(const ExponentialLaw& law) {
  const double delta = law.blend_half_width_rad;
  const double ke = law.k_extension_Nm, Be = law.B_extension_per_rad;
  const double kf = law.k_flexion_Nm, Bf = law.B_flexion_per_rad;
  return {branch(ke, Be, delta), branch(kf, Bf, delta), 0.5 * (kf * Bf + ke * Be)};
}

double exponential_joint_torque(const ExponentialLaw& law, double angle, double rate) {
  return -exponential_elastic_torque(law, angle - law.zero_angle_rad).torque_Nm -
         law.damping_Nms_per_rad * rate;
}

double exponential_joint_torque(const ExponentialLaw& law, const ExponentialBlendEnds& ends, double angle, double rate) {
  return -elastic_torque(law, &ends, angle - law.zero_angle_rad).torque_Nm - law.damping_Nms_per_rad * rate;
}

TorquePartials exponential_joint_torque_partials(const ExponentialLaw& law, double angle) {
  return {-exponential_elastic_torque(law, angle - law.zero_angle_rad).slope_Nm_per_rad,
          -law.damping_Nms_per_rad};
}

double extension_range_of_motion(const ExponentialLaw& law, double torque) {
  return std::log1p(torque / law.k_extension_Nm) / law.B_extension_per_rad;
}

double flexion_range_of_motion(const ExponentialLaw& law, double torque) {
  return std::log1p(torque / law.k_flexion_Nm) / law.B_flexion_per_rad;
}

// ∫₀^φ T(s) ds by 2-point Gauss–Legendre on the blend (exact on its cubics) and by the
// closed form on the exponential branches.
double exponential_elastic_energy(const ExponentialLaw& e, double phi) {
  const double d = e.blend_half_width_rad;
  auto gauss = [&](double a, double b) {
    const double m = 0.5 * (a + b), h = 0.5 * (b - a), x = h / std::sqrt(3.0);
    return h * (exponential_elastic_torque(e, m - x).torque_Nm + exponential_elastic_torque(e, m + x).torque_Nm);
  };
  if (std::abs(phi) <= d) return gauss(0.0, phi);
  const double blend = phi > 0 ? gauss(0.0, d) : gauss(0.0, -d);
  // Branch beyond ±δ: T = k(e^{Bu} − 1) with u = |φ|; ∫_δ^u = k[(e^{Bu} − e^{Bδ})/B − (u − δ)].
  const double u = std::abs(phi);
  const double k = phi > 0 ? e.k_extension_Nm : e.k_flexion_Nm, B = phi > 0 ? e.B_extension_per_rad : e.B_flexion_per_rad;
  return blend + k * ((std::exp(B * u) - std::exp(B * d)) / B - (u - d));
}

}  // namespace ahtsim::laws
