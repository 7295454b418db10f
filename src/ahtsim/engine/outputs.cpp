// The peak output quantities (SPEC §6): one row each, see outputs.h.
#include "ahtsim/engine/outputs.h"

#include <algorithm>
#include <cmath>

#include "ahtsim/engine/recorder.h"

namespace ahtsim {
namespace {

double norm(const std::array<double, 3>& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

double angular_velocity(const Observation& o) { return norm(o.head_angular_velocity); }
double angular_acceleration(const Observation& o) { return norm(o.head_angular_acceleration); }
double linear_acceleration(const Observation& o) { return norm(o.head_linear_acceleration); }
double contact_force(const Observation& o) {
  double f = 0.0;  // no pair (or none in contact): 0
  for (double x : o.contact_forces_N) f = std::max(f, x);
  return f;
}

const std::array<PeakQuantity, kPeakCount> kTable = {{
    {PeakId::kAngularVelocity, "peak_angular_velocity_rad_per_s", "peak_angular_velocity_time_s", "rad/s",
     "peak |ω|", "peak |omega| head", 2, "largest magnitude of the head's angular velocity in ground (SPEC §6)",
     angular_velocity, PeakNeeds::kKinematics, true},
    {PeakId::kAngularAcceleration, "peak_angular_acceleration_rad_per_s2", "peak_angular_acceleration_time_s", "rad/s^2",
     "peak |α|", "peak |alpha| head", 1, "largest magnitude of the head's angular acceleration in ground (SPEC §6)",
     angular_acceleration, PeakNeeds::kHeadAccelerations, true},
    {PeakId::kLinearAcceleration, "peak_linear_acceleration_mps2", "peak_linear_acceleration_time_s", "m/s^2",
     "peak |a| head COM", "peak |a| head COM", 1, "largest magnitude of the head COM's linear acceleration in ground (SPEC §6)",
     linear_acceleration, PeakNeeds::kHeadAccelerations, false},
    {PeakId::kContactForce, "max_contact_force_N", "max_contact_force_time_s", "N",
     "max contact force", "max contact force", 2, "largest normal force of any contact pair (SPEC §4)",
     contact_force, PeakNeeds::kKinematics, false},
}};

}  // namespace

const std::array<PeakQuantity, kPeakCount>& peak_quantities() { return kTable; }

}  // namespace ahtsim
