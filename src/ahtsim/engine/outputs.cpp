// The peak output quantities (SPEC §6): one row each, see outputs.h.
#include "ahtsim/engine/outputs.h"

#include <algorithm>
#include <cmath>

#include "ahtsim/engine/injury_criteria.h"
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

PeakValue window_value(const WindowMaximum& m) { return {m.value, m.end_s}; }
PeakValue hic15(const InjuryCriteria& c) { return window_value(c.hic15()); }
PeakValue hic36(const InjuryCriteria& c) { return window_value(c.hic36()); }
PeakValue ric36(const InjuryCriteria& c) { return window_value(c.ric36()); }
PeakValue delta_angular_velocity(const InjuryCriteria& c) { return window_value(c.delta_angular_velocity()); }
PeakValue bric(const InjuryCriteria& c) { return {c.bric(), c.bric_time_s()}; }

const std::array<PeakQuantity, kPeakCount> kTable = {{
    {PeakId::kAngularVelocity, "peak_angular_velocity_rad_per_s", "peak_angular_velocity_time_s", "rad/s",
     "peak |ω|", "peak |omega| head", 2, "largest magnitude of the head's angular velocity in ground (SPEC §6)",
     angular_velocity, nullptr, PeakNeeds::kKinematics, true},
    {PeakId::kAngularAcceleration, "peak_angular_acceleration_rad_per_s2", "peak_angular_acceleration_time_s", "rad/s^2",
     "peak |α|", "peak |alpha| head", 1, "largest magnitude of the head's angular acceleration in ground (SPEC §6)",
     angular_acceleration, nullptr, PeakNeeds::kHeadAccelerations, true},
    {PeakId::kLinearAcceleration, "peak_linear_acceleration_mps2", "peak_linear_acceleration_time_s", "m/s^2",
     "peak |a| head COM", "peak |a| head COM", 1, "largest magnitude of the head COM's linear acceleration in ground (SPEC §6)",
     linear_acceleration, nullptr, PeakNeeds::kHeadAccelerations, false},
    {PeakId::kContactForce, "max_contact_force_N", "max_contact_force_time_s", "N",
     "max contact force", "max contact force", 2, "largest normal force of any contact pair (SPEC §4)",
     contact_force, nullptr, PeakNeeds::kKinematics, false},
    // The criteria of SPEC §14.2 (engine/injury_criteria.h); each time is the end of the
    // window that sets it (BrIC: when one of its components last rose).
    {PeakId::kHic15, "hic15", "hic15_time_s", "",
     "HIC15", "HIC15 head COM", 2, "head injury criterion of |a|/g over windows up to 15 ms (NHTSA; SPEC §14.2)",
     nullptr, hic15, PeakNeeds::kHeadAccelerationsEveryStep, false},
    {PeakId::kHic36, "hic36", "hic36_time_s", "",
     "HIC36", "HIC36 head COM", 2, "head injury criterion of |a|/g over windows up to 36 ms (NHTSA; SPEC §14.2)",
     nullptr, hic36, PeakNeeds::kHeadAccelerationsEveryStep, false},
    {PeakId::kBric, "bric", "bric_time_s", "",
     "BrIC", "BrIC", 3, "brain injury criterion of the peak |omega| per axis (Takhounts et al. 2013; SPEC §14.2)",
     nullptr, bric, PeakNeeds::kKinematics, false},
    {PeakId::kRic36, "ric36", "ric36_time_s", "",
     "RIC36", "RIC36 head", 0, "rotational injury criterion of |alpha| in rad/s^2 over windows up to 36 ms (Kimpara & Iwamoto 2012; SPEC §14.2)",
     nullptr, ric36, PeakNeeds::kHeadAccelerationsEveryStep, false},
    {PeakId::kDeltaAngularVelocity, "peak_delta_angular_velocity_rad_per_s", "peak_delta_angular_velocity_time_s", "rad/s",
     "peak Δ|ω|", "peak delta|omega| head", 2, "largest change of the head's |omega| within the stated interval (36 ms [assumption], engine/injury_criteria.h; SPEC §14.2)",
     nullptr, delta_angular_velocity, PeakNeeds::kKinematics, false},
}};

}  // namespace

const std::array<PeakQuantity, kPeakCount>& peak_quantities() { return kTable; }

}  // namespace ahtsim
