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

/// Index of a peak quantity in peak_quantities() (and in every PerPeak).
enum class PeakId : std::size_t {
  kAngularVelocity,      ///< max |ω| of the head in ground
  kAngularAcceleration,  ///< max |α| of the head in ground
  kLinearAcceleration,   ///< max |a| of the head COM in ground
  kContactForce,         ///< max normal force of any contact pair
};
inline constexpr std::size_t kPeakCount = 4;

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

/// What an engine must evaluate for a quantity: positions and velocities only, or the
/// head's accelerations too (the chain engine skips those where no peak can be set).
enum class PeakNeeds { kKinematics, kHeadAccelerations };

/// One row of the table.
struct PeakQuantity {
  PeakId id;
  const char* name;       ///< "peak_angular_velocity_rad_per_s": JSON key, CSV header, SQLite column
  const char* time_name;  ///< "peak_angular_velocity_time_s": when it occurred (s)
  const char* unit;       ///< "rad/s" (ASCII)
  const char* label;      ///< report label, Unicode: "peak |ω|"
  const char* text_label; ///< terminal label, ASCII: "peak |omega| head"
  int decimals;           ///< printed decimals (terminal and report tables)
  const char* doc;        ///< one line: what it is
  /// How the recorder obtains the instantaneous value whose maximum over the analysis
  /// window is the peak (magnitudes are ≥ 0).
  double (*observe)(const Observation& observation);
  PeakNeeds needs;
  /// The recorder keeps the model's state at the peak (PeakContext) to explain it.
  bool explained;
};

/// The table, in PeakId order.
const std::array<PeakQuantity, kPeakCount>& peak_quantities();
inline const PeakQuantity& peak_quantity(PeakId id) { return peak_quantities()[static_cast<std::size_t>(id)]; }

}  // namespace ahtsim
