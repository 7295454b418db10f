#pragma once
// Mass properties of homogeneous solid primitives, centred on their own origin with the
// axes of SPEC §1 (x anterior, y superior along a segment, z right):
//   - elliptic cylinder, semi-axes a (x) and b (z), depth h (along y) — thesis Eq. 4.4, the
//     lamb's vertebra segments (SPEC §10, §11.3):
//       m = ρ π a b h,  I_xx = m(3b² + h²)/12,  I_yy = m(a² + b²)/4,  I_zz = m(3a² + h²)/12;
//   - solid circular cylinder of radius r along y (a = b = r), the phantom's collars and
//     steel masses (SPEC §11.4);
//   - rectangular box (prism) of sides (x, y, z): I_xx = m(y² + z²)/12, …, the phantom's
//     acrylic block and IMU box, the torso of SPEC §5.3.
// A mass can be given instead of a density (the shape then fixes only the distribution).
#include <string>

#include "ahtsim/anatomy/mass_properties.h"

namespace ahtsim::anatomy {

/// Either a density (kg/m³) or a mass (kg): exactly one must be positive.
struct MassSpec {
  double density_kg_per_m3 = 0.0;
  double mass_kg = 0.0;
};

MassProperties elliptic_cylinder(double semi_axis_x_m, double semi_axis_z_m, double depth_y_m,
                                 const MassSpec& mass);
MassProperties solid_cylinder(double radius_m, double length_y_m, const MassSpec& mass);
MassProperties box(const Eigen::Vector3d& sides_m, const MassSpec& mass);

}  // namespace ahtsim::anatomy
