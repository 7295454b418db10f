// The table of peak quantities (engine/outputs.h) and the recorder that loops over it:
// names follow docs/vocabulary.md (unit in the name), and the recorded peaks of a few
// hand-made observations are the magnitudes worked out by hand.
#include "ahtsim/engine/outputs.h"

#include <set>
#include <string>

#include <gtest/gtest.h>

#include "ahtsim/engine/recorder.h"
#include "ahtsim/io/model_file.h"

namespace ahtsim {
namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

TEST(PeakQuantities, TableIsInIdOrderWithUniqueNamesCarryingTheirUnit) {
  // docs/vocabulary.md: the suffix of each unit.
  const std::pair<const char*, const char*> suffix_of_unit[] = {
      {"rad/s", "_rad_per_s"}, {"rad/s^2", "_rad_per_s2"}, {"m/s^2", "_mps2"}, {"N", "_N"}, {"", ""}};
  std::set<std::string> names;
  for (size_t i = 0; i < kPeakCount; ++i) {
    const PeakQuantity& q = peak_quantities()[i];
    EXPECT_EQ(static_cast<size_t>(q.id), i) << q.name;
    EXPECT_EQ(&peak_quantity(q.id), &q);
    EXPECT_TRUE(names.insert(q.name).second) << q.name;
    EXPECT_TRUE(names.insert(q.time_name).second) << q.time_name;
    EXPECT_TRUE(ends_with(q.time_name, "_time_s")) << q.time_name;
    bool known = false;
    for (const auto& [unit, suffix] : suffix_of_unit)
      if (q.unit == std::string(unit)) {
        known = true;
        EXPECT_TRUE(ends_with(q.name, suffix)) << q.name << " in " << unit;
      }
    EXPECT_TRUE(known) << q.name << ": unit " << q.unit << " has no suffix rule";
  }
}

TEST(PeakQuantities, RecorderTakesEachMaximumMagnitudeInsideTheWindow) {
  const Model m = io::load_model("infant-4.5mo");
  ASSERT_GE(m.pairs.size(), 2u);
  Protocol p = Protocol::for_model(m, 1.0);  // window [0, 1] s
  Recorder rec(m, p);
  Observation o(m);
  auto at = [&](double t, std::array<double, 3> w, std::array<double, 3> a, std::array<double, 3> lin, double f0, double f1,
                double head_angle) {
    o.time_s = t;
    o.head_angular_velocity = w, o.head_angular_acceleration = a, o.head_linear_acceleration = lin;
    o.contact_forces_N.assign(m.pairs.size(), 0.0);
    o.contact_forces_N[0] = f0, o.contact_forces_N[1] = f1;
    o.head_angle_rel_torso_rad = head_angle;
    rec.observe(o, false);
  };
  at(0.1, {0, 0, -3}, {0, 0, 100}, {3, 4, 0}, 2, 7, -0.5);
  at(0.2, {0, 0, 5}, {0, 0, -50}, {0, 0, 0}, 1, 0, -0.9);
  at(1.5, {0, 0, 100}, {0, 0, 1e6}, {100, 0, 0}, 50, 50, 0.0);  // outside the window
  RunResult r;
  rec.finish(r);
  EXPECT_EQ(r.peaks[PeakId::kAngularVelocity].value, 5.0);
  EXPECT_EQ(r.peaks[PeakId::kAngularVelocity].time_s, 0.2);
  EXPECT_EQ(r.peaks[PeakId::kAngularVelocity].at.head_angle_rel_torso_rad, -0.9);
  EXPECT_EQ(r.peaks[PeakId::kAngularAcceleration].value, 100.0);
  EXPECT_EQ(r.peaks[PeakId::kAngularAcceleration].time_s, 0.1);
  EXPECT_EQ(r.peaks[PeakId::kAngularAcceleration].at.head_angle_rel_torso_rad, -0.5);
  EXPECT_EQ(r.peaks[PeakId::kLinearAcceleration].value, 5.0);  // |(3, 4, 0)|
  EXPECT_EQ(r.peaks[PeakId::kContactForce].value, 7.0);        // the larger pair
  EXPECT_EQ(r.peaks[PeakId::kContactForce].time_s, 0.1);
}

TEST(PeakQuantities, EveryInstantInTheWindowCountsForTheCriteriaOverWindows) {
  // HIC and RIC integrate |a| and |α| over windows (SPEC §14.2): no instant in the analysis
  // window can be skipped, whatever its head accelerations.
  const Model m = io::load_model("infant-4.5mo");
  Recorder rec(m, Protocol::for_model(m, 1.0));
  Observation o(m);
  o.time_s = 0.1;
  o.head_angular_acceleration = {0, 0, 100};
  o.head_linear_acceleration = {3, 4, 0};
  rec.observe(o, false);
  Observation estimate(m);
  EXPECT_TRUE(rec.could_set_peak(estimate, 0.75));
  bool integrated = false;
  for (const PeakQuantity& q : peak_quantities()) integrated |= q.needs == PeakNeeds::kHeadAccelerationsEveryStep;
  EXPECT_TRUE(integrated);
}

}  // namespace
}  // namespace ahtsim
