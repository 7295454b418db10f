#pragma once
// TRC marker-trajectory files (Motion Analysis Corp. format, as OpenSim reads and writes
// them: TRCFileAdapter, MarkerData).
//
//     PathFileType<TAB>4<TAB>(X/Y/Z)<TAB><file name>
//     DataRate<TAB>CameraRate<TAB>NumFrames<TAB>NumMarkers<TAB>Units<TAB>OrigDataRate<TAB>
//         OrigDataStartFrame<TAB>OrigNumFrames
//     <the eight values>
//     Frame#<TAB>Time<TAB><marker 1><TAB><TAB><TAB><marker 2>...
//     <TAB><TAB>X1<TAB>Y1<TAB>Z1<TAB>X2...
//     <blank line (optional)>
//     <frame><TAB><time><TAB><x1><TAB><y1><TAB><z1>...        (one line per frame)
//
// A missing marker is three empty fields (or a short line): it reads as NaN. Coordinates are
// converted to metres on read from the file's Units (mm, cm or m) and written in the units
// asked for. Errors are ahtsim::Error "file:line: what 'text'".
#include <string>

#include "ahtsim/motion/marker_trajectories.h"

namespace ahtsim::io {

/// Metres per unit of a TRC Units field ("mm", "cm", "m"); throws for anything else.
double metres_per_unit(const std::string& units, const std::string& origin);

MarkerTrajectories parse_trc(const std::string& text, const std::string& origin);
MarkerTrajectories read_trc(const std::string& path);

/// TRC text of `data` with coordinates in `units` (mm, cm or m); NaN positions are written as
/// empty fields. Throws ahtsim::Error for inconsistent sizes, non-increasing times or a
/// marker name that is empty or holds a tab.
std::string format_trc(const MarkerTrajectories& data, const std::string& file_name,
                       const std::string& units);
/// Writes format_trc(...) to `path` atomically.
void write_trc(const MarkerTrajectories& data, const std::string& path, const std::string& units);

}  // namespace ahtsim::io
