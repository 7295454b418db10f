#pragma once
// The peak output quantities of a run (SPEC §6), declared once. Every place that lists
// peaks loops over peak_quantities(): the recorder (how each is obtained from an
// Observation), RunResult, summary.json, the CLI's run summary, a study's trials, its
// SQLite columns and CSV export, its statistics and the report. Adding a peak is one row
// here (and, when it needs something an engine does not observe yet, a field of
// Observation that the engines fill). Names follow docs/vocabulary.md: the name carries
// the unit, and the same name is the struct index, the JSON key, the CSV header and the
// SQLite column.
#include <array>
#include <cstddef>
#include <string>

namespace ahtsim {

struct Observation;
class InjuryCriteria;

/// Index of a peak quantity in peak_quantities() (and in every PerPeak).
enum class PeakId : std::size_t {
  kAngularVelocity,      ///< max |ω| of the head in ground
  kAngularAcceleration,  ///< max |α| of the head in ground
  kLinearAcceleration,   ///< max |a| of the head COM in ground
  kContactForce,         ///< max normal force of any contact pair
  kHic15,                ///< HIC over windows up to 15 ms (SPEC §14.2)
  kHic36,                ///< HIC over windows up to 36 ms
  kBric,                 ///< brain injury criterion BrIC
  kRic36,                ///< rotational injury criterion over windows up to 36 ms
  kDeltaAngularVelocity, ///< largest change of |ω| over the stated interval
};
inline constexpr std::size_t kPeakCount = 9;

/// One value per peak quantity, indexed by PeakId, in table order.
template <class T>
struct PerPeak {
  std::array<T, kPeakCount> values{};
  T& operator[](PeakId id) { return values[static_cast<std::size_t>(id)]; }
  const T& operator[](PeakId id) const { return values[static_cast<std::size_t>(id)]; }
  auto begin() { return values.begin(); }
  auto end() { return values.end(); }
  auto begin() const { return values.begin(); }
  auto end() const { return values.end(); }
};

/// A peak's value (in its quantity's unit) and when it occurred.
struct PeakValue {
  double value = 0.0;
  double time_s = 0.0;
};

/// What an engine must evaluate for a quantity: positions and velocities only, the head's
/// accelerations where they could set the peak (the chain engine skips them elsewhere), or
/// the head's accelerations at every observation in the window (the windowed criteria of
/// SPEC §14.2 integrate them).
enum class PeakNeeds { kKinematics, kHeadAccelerations, kHeadAccelerationsEveryStep };

/// One row of the table.
struct PeakQuantity {
  PeakId id;
  const char* name;       ///< "peak_angular_velocity_rad_per_s": JSON key, CSV header, SQLite column
  const char* time_name;  ///< "peak_angular_velocity_time_s": when it occurred (s)
  const char* unit;       ///< "rad/s" (ASCII); "" for a dimensionless criterion
  const char* label;      ///< report label, Unicode: "peak |ω|"
  const char* text_label; ///< terminal label, ASCII: "peak |omega| head"
  int decimals;           ///< printed decimals (terminal and report tables)
  const char* doc;        ///< one line: what it is
  /// How the recorder obtains the instantaneous value whose maximum over the analysis
  /// window is the peak (magnitudes are ≥ 0); nullptr for a criterion over windows.
  double (*observe)(const Observation& observation);
  /// For a criterion over windows of the head's history (SPEC §14.2; observe is nullptr):
  /// its value so far and when it was reached (the end of its window), from the recorder's
  /// running criteria.
  PeakValue (*criterion)(const InjuryCriteria& criteria);
  PeakNeeds needs;
  /// The recorder keeps the model's state at the peak (PeakContext) to explain it.
  bool explained;
};

/// The table, in PeakId order.
const std::array<PeakQuantity, kPeakCount>& peak_quantities();
inline const PeakQuantity& peak_quantity(PeakId id) { return peak_quantities()[static_cast<std::size_t>(id)]; }

}  // namespace ahtsim
