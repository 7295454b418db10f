#pragma once
// Comma-separated time series (ahtsim's plain-text table format, for measured inputs and
// simulation outputs).
//
// Format: lines whose first non-blank character is '#' and blank lines are skipped anywhere.
// The first other line is the header: column names separated by commas, each optionally
// followed by its unit in brackets ("time [s]", "pitch [rad]"; the unit goes to
// TimeSeries::Column::unit). Every later line is one row with exactly one number per header
// cell. One column is the time (named "time" unless told otherwise; its unit, if given, must
// be the expected time unit: s unless told ms, in which case the times are converted to s);
// times must increase strictly. Numbers are decimal or scientific (locale
// independent); NaN and infinities are rejected. Cells are trimmed; there is no quoting, so
// names and units may not contain commas or brackets.
//
// Errors are ahtsim::Error "file:line: column 'name': what 'text'" (line numbers 1-based,
// counting every line of the file).
#include <string>

#include "ahtsim/numerics/time_series.h"

namespace ahtsim::io {

/// Parses CSV text; `origin` names it in messages.
/// `time_unit` is "s" or "ms" (anything else throws ahtsim::Error).
TimeSeries parse_csv_time_series(const std::string& text, const std::string& origin,
                                 const std::string& time_column = "time",
                                 const std::string& time_unit = "s");

/// Reads a CSV file (see above).
TimeSeries read_csv_time_series(const std::string& path, const std::string& time_column = "time",
                                const std::string& time_unit = "s");

/// CSV text "time [s],name [unit],..." (a column without unit: "name"), one row per time,
/// numbers in the shortest form that reads back to the same double. Throws ahtsim::Error for
/// a column whose length differs from the time's, a non-finite value, or a name or unit that
/// the reader could not read back (empty, "time", duplicate, containing , [ ] # or a newline).
std::string format_csv(const TimeSeries& series);

/// Writes format_csv(series) to `path` atomically (io/atomic_file.h).
void write_csv(const TimeSeries& series, const std::string& path);

/// Reads a measured planar base pose: columns time, x, y and pitch (others are ignored).
/// Units: x and y in m (the default when no unit is given) or mm; pitch in rad (default) or
/// deg. Returns the columns x_m [m], y_m [m], pitch_rad [rad], converted to SI.
TimeSeries read_planar_pose_csv(const std::string& path);

}  // namespace ahtsim::io
