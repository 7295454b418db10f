#include "ahtsim/anatomy/solid_shapes.h"

#include <cmath>
#include <sstream>

#include "ahtsim/error.h"

namespace ahtsim::anatomy {
namespace {

double mass_of(double volume_m3, const MassSpec& spec, const std::string& shape) {
  const bool by_density = spec.density_kg_per_m3 > 0, by_mass = spec.mass_kg > 0;
  if (by_density == by_mass)
    throw Error(shape + ": give exactly one positive density or mass (got density " +
                std::to_string(spec.density_kg_per_m3) + " kg/m³, mass " +
                std::to_string(spec.mass_kg) + " kg)");
  return by_density ? spec.density_kg_per_m3 * volume_m3 : spec.mass_kg;
}

void check_dimension(double value, const std::string& shape, const std::string& what) {
  if (!(value > 0) || !std::isfinite(value))
    throw Error(shape + ": " + what + " must be positive, got " + std::to_string(value) + " m");
}

std::string describe(const std::string& shape, const MassSpec& spec) {
  std::ostringstream s;
  s << shape << (spec.density_kg_per_m3 > 0 ? " at density " : " of mass ")
    << (spec.density_kg_per_m3 > 0 ? spec.density_kg_per_m3 : spec.mass_kg)
    << (spec.density_kg_per_m3 > 0 ? " kg/m³" : " kg");
  return s.str();
}

}  // namespace

MassProperties elliptic_cylinder(double a, double b, double h, const MassSpec& spec) {
  const std::string shape = "elliptic cylinder";
  check_dimension(a, shape, "semi-axis a (x)");
  check_dimension(b, shape, "semi-axis b (z)");
  check_dimension(h, shape, "depth h (y)");
  MassProperties out;
  out.mass_kg = mass_of(M_PI * a * b * h, spec, shape);
  const double m = out.mass_kg;
  out.inertia_kgm2.diagonal() << m * (3 * b * b + h * h) / 12, m * (a * a + b * b) / 4,
      m * (3 * a * a + h * h) / 12;  // thesis Eq. 4.4 (SPEC §10)
  std::ostringstream s;
  s << describe(shape, spec) << ", a = " << a << " m (x), b = " << b << " m (z), h = " << h
    << " m (y) (thesis Eq. 4.4)";
  out.source = s.str();
  return out;
}

MassProperties solid_cylinder(double r, double length, const MassSpec& spec) {
  check_dimension(r, "solid cylinder", "radius");
  check_dimension(length, "solid cylinder", "length");
  MassProperties out = elliptic_cylinder(r, r, length, spec);
  std::ostringstream s;
  s << describe("solid cylinder", spec) << ", r = " << r << " m, length " << length
    << " m along y";
  out.source = s.str();
  return out;
}

MassProperties box(const Eigen::Vector3d& sides, const MassSpec& spec) {
  check_dimension(sides.x(), "box", "side x");
  check_dimension(sides.y(), "box", "side y");
  check_dimension(sides.z(), "box", "side z");
  MassProperties out;
  out.mass_kg = mass_of(sides.prod(), spec, "box");
  const Eigen::Vector3d s2 = sides.cwiseProduct(sides);
  out.inertia_kgm2.diagonal() << s2.y() + s2.z(), s2.z() + s2.x(), s2.x() + s2.y();
  out.inertia_kgm2 *= out.mass_kg / 12;
  std::ostringstream s;
  s << describe("box", spec) << ", sides " << sides.x() << " x " << sides.y() << " x "
    << sides.z() << " m";
  out.source = s.str();
  return out;
}

}  // namespace ahtsim::anatomy
