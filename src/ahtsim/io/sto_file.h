#pragma once
// OpenSim Storage files (.sto, and .mot motion files, which share the format).
//
// Written (OpenSim's "version=1" header, as OpenSim 3 and 4 read it):
//     <name>
//     version=1
//     nRows=<rows>
//     nColumns=<columns including time>
//     inDegrees=yes|no
//     <description lines, if any (OpenSim writes e.g. "Units are S.I. units ...")>
//     endheader
//     time<TAB>label<TAB>...
//     <t><TAB><value><TAB>...           (one line per row)
// Numbers are written in the shortest form that reads back to the same double. Storage files
// carry no units: Column::unit is not written (but see write_sto's degree check) and read
// columns have empty units.
//
// Read: everything before the "endheader" line is header. The first line is the name (or,
// in old SIMM-style files, "name <name>"), unless it holds '='. Header lines "key=value" set
// nRows, nColumns and inDegrees; older "datarows N" / "datacolumns N" lines are read as
// nRows / nColumns; any other line ("version=1", "range 0 1", "DataType=double",
// "OpenSimVersion=…", free text such as "Units are S.I. units", blank lines) is ignored.
// After endheader (and any blank lines) comes the label line, tab-separated (whitespace-
// separated if it has no tab), whose first label must be "time" (or "Time"); then rows of
// whitespace-separated numbers, one per label. Times must increase strictly, NaN is
// rejected, and nRows / nColumns, when given, must match the data. Errors are ahtsim::Error
// "file:line: column 'label': what 'text'".
#include <optional>
#include <string>
#include <vector>

#include "ahtsim/numerics/time_series.h"

namespace ahtsim::io {

struct StorageFile {
  std::string name;                ///< first header line; empty when the file has none
  std::optional<bool> in_degrees;  ///< inDegrees=yes → true, =no → false; nullopt if absent
  TimeSeries series;               ///< the "time" label becomes time_s; columns have no unit
};

/// Parses Storage text; `origin` names it in messages.
StorageFile parse_storage(const std::string& text, const std::string& origin);
/// Reads a .sto or .mot file, with its header information.
StorageFile read_storage(const std::string& path);
/// Reads a .sto or .mot file's data only.
TimeSeries read_sto(const std::string& path);

/// The Storage text of `series` (format above). `in_degrees` only declares how angles are
/// stored — values are written unconverted — so a column whose unit starts with "rad" is
/// refused when in_degrees is true, and one starting with "deg" when it is false. Also
/// throws ahtsim::Error for an empty name or one holding '=' or a newline, a label that is
/// empty, "time", a duplicate or holds whitespace, a column length that differs from the
/// time's, a non-finite value, or times that do not increase strictly.
/// `description` lines go between the header keys and endheader (each must be free of '=',
/// newlines and the word endheader, so that they read back as free text).
std::string format_sto(const TimeSeries& series, const std::string& name, bool in_degrees,
                       const std::vector<std::string>& description = {});
/// Writes format_sto(...) to `path` atomically (io/atomic_file.h).
void write_sto(const TimeSeries& series, const std::string& path, const std::string& name,
               bool in_degrees, const std::vector<std::string>& description = {});

}  // namespace ahtsim::io
