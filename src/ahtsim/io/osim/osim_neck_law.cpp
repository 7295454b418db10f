#include "ahtsim/io/osim/osim_neck_law.h"

#include <cmath>
#include <regex>

#include "ahtsim/io/osim/osim_text.h"

namespace ahtsim::io::osim {
namespace {

constexpr double kMaxExponent = 40.0;  // as laws/exponential_joint.cpp (SPEC §13)

std::string n(double v) { return "(" + number_text(v) + ")"; }

struct Branch {
  double value, slope;
};
Branch branch_at(double k, double B, double u) {
  const double z = std::min(B * u, kMaxExponent);
  return {k * (std::exp(z) - 1.0) + k * B * std::exp(kMaxExponent) * std::max(u - kMaxExponent / B, 0.0),
          k * B * std::exp(z)};
}

std::string branch_text(double k, double B, const std::string& u) {
  return "(" + n(k) + "*(exp(min(" + n(B) + "*" + u + ",40))-1)+" + n(k * B * std::exp(kMaxExponent)) + "*max(" + u +
         "-" + n(kMaxExponent / B) + ",0))";
}

}  // namespace

std::string exponential_law_expression(const ExponentialLaw& l) {
  const double d = l.blend_half_width_rad;
  const double m0 = 0.5 * (l.k_flexion_Nm * l.B_flexion_per_rad + l.k_extension_Nm * l.B_extension_per_rad);
  const Branch e = branch_at(l.k_extension_Nm, l.B_extension_per_rad, d);
  const Branch f = branch_at(l.k_flexion_Nm, l.B_flexion_per_rad, d);
  const double a2 = (3 * e.value - 2 * m0 * d - d * e.slope) / (d * d);
  const double a3 = (d * e.slope + m0 * d - 2 * e.value) / (d * d * d);
  const double b2 = (2 * m0 * d - 3 * f.value + d * f.slope) / (d * d);
  const double b3 = (m0 * d - 2 * f.value + d * f.slope) / (d * d * d);
  const std::string P = "(q-" + n(l.zero_angle_rad) + ")";
  const std::string D = n(d);
  return "-(step(" + P + "-" + D + ")*" + branch_text(l.k_extension_Nm, l.B_extension_per_rad, P) + "-step(-" + P + "-" +
         D + ")*" + branch_text(l.k_flexion_Nm, l.B_flexion_per_rad, "(-" + P + ")") + "+step(" + P + ")*(1-step(" + P +
         "-" + D + "))*" + P + "*(" + n(m0) + "+" + P + "*(" + n(a2) + "+" + P + "*" + n(a3) + "))+(1-step(" + P +
         "))*(1-step(-" + P + "-" + D + "))*" + P + "*(" + n(m0) + "+" + P + "*(" + n(b2) + "+" + P + "*" + n(b3) +
         ")))-" + n(l.damping_Nms_per_rad) + "*qdot";
}

std::optional<ExponentialLaw> recognise_exponential_law(const std::string& x) {
  // Pick the parameters out where the writer puts them, then demand an exact re-write.
  static const std::regex kNum(R"(\(([-+0-9.eE]+|[-+]?inf|nan)\))");
  std::vector<double> v;
  for (std::sregex_iterator it(x.begin(), x.end(), kNum), end; it != end; ++it)
    v.push_back(std::strtod((*it)[1].str().c_str(), nullptr));
  // Order in the text: θ0, δ, k_e, B_e, ... (first occurrences), see the writer above.
  if (v.size() < 10) return std::nullopt;
  ExponentialLaw l;
  l.zero_angle_rad = v[0];
  l.blend_half_width_rad = v[1];
  l.k_extension_Nm = v[2];
  l.B_extension_per_rad = v[3];
  // After the extension branch (k, B, θ0, k B e⁴⁰, θ0, 40/B) come θ0, δ, k_f, B_f.
  size_t i = 4;
  while (i < v.size() && v[i] != l.k_extension_Nm * l.B_extension_per_rad * std::exp(kMaxExponent)) ++i;
  i += 3;  // θ0, 40/B_e ... then θ0, δ
  for (; i + 3 < v.size(); ++i) {
    ExponentialLaw t = l;
    t.k_flexion_Nm = v[i];
    t.B_flexion_per_rad = v[i + 1];
    t.damping_Nms_per_rad = v.back();
    if (!(t.k_flexion_Nm > 0) || !(t.B_flexion_per_rad > 0) || !(t.k_extension_Nm > 0) || !(t.B_extension_per_rad > 0) ||
        !(t.blend_half_width_rad > 0))
      continue;
    if (exponential_law_expression(t) == x) return t;
  }
  return std::nullopt;
}

}  // namespace ahtsim::io::osim
