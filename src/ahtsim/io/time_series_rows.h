#pragma once
// The data rows of a TimeSeries as delimited text, shared by the CSV and OpenSim .sto writers:
// one line per time, the time first, then each column, in the shortest decimal form that reads
// back to the same double.
#include <string>

#include "ahtsim/numerics/time_series.h"

namespace ahtsim::io {

/// Appends one line per row ("t<sep>v1<sep>v2...\n") to `out`. Throws ahtsim::Error
/// "<format> column '<name>': row <r> is <value>, which cannot be read back" for a NaN or
/// infinite value (`format` names the file kind, e.g. "CSV", "Storage").
void append_time_series_rows(std::string& out, const TimeSeries& series, char separator,
                             const std::string& format);

}  // namespace ahtsim::io
