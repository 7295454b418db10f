#pragma once
// A measured IMU recording from a CSV file (SPEC §6, §9): the columns named in
// a mapping, converted to SI, optionally cut to a time window.
//
// The file is ahtsim's CSV time series (io/csv_file.h: a header of column names, optional
// "[unit]" per name, '#' comment lines, one number per cell, strictly increasing time; NaN,
// infinities and non-numbers are errors naming file, line and column). The mapping says which
// file column becomes which channel and in what unit the file's numbers are:
//   acceleration      m/s^2 (also written m/s2, m/s²) or g (= 9.80665 m/s², SPEC §1)
//   angular velocity  rad/s, deg/s (also °/s)
// and returns them as "m/s^2" or "rad/s". A column's unit may be left empty in the mapping
// when the file's header states it ("ax [g]"); when both are given they must agree. The time
// column's unit is s or ms (times are returned in s).
//
// Window: only the rows with start_s ≤ t ≤ end_s are kept (times are not shifted). A window
// that is empty, reversed, or reaches outside the recorded times [t_first, t_last] is an error.
//
// Errors are ahtsim::Error "file:line: column 'name': …" for bad cells and "file: column
// 'name': …" for a mapping problem (missing column, unknown or disagreeing unit) or the window.
#include <optional>
#include <string>
#include <vector>

#include "ahtsim/numerics/time_series.h"
#include "ahtsim/numerics/time_window.h"

namespace ahtsim::io {

/// One file column → one channel.
struct ImuColumn {
  std::string file_column;  ///< name in the CSV header, e.g. "ax"
  std::string channel;      ///< name of the returned column, e.g. "head_imu_accel_x"
  std::string unit;         ///< unit of the file's numbers; empty: the header's unit
  bool negate = false;      ///< the channel is minus the column (a sensor axis mounted reversed)
};

/// Which columns of an IMU recording to read, their units, and the window.
struct ImuCsvMapping {
  std::string time_column = "time";
  std::string time_unit = "s";  ///< "s" or "ms"
  std::vector<ImuColumn> columns;
  std::optional<double> window_start_s;  ///< unset: from the first sample
  std::optional<double> window_end_s;    ///< unset: to the last sample
};

/// The SI unit ("m/s^2" or "rad/s") and the factor that converts `unit` to it, or nullopt
/// for a unit that is neither an acceleration nor an angular velocity listed above.
struct SiConversion {
  std::string si_unit;
  double factor;
};
std::optional<SiConversion> imu_si_conversion(const std::string& unit);

/// Parses "CHANNEL=FILECOLUMN[UNIT]" (also "FILECOLUMN[UNIT]" or "FILECOLUMN", the channel
/// then named like the file column; the unit may be omitted when the header states it).
/// "CHANNEL=-FILECOLUMN[UNIT]" negates the column (negate = true).
/// Throws ahtsim::Error naming `what` (e.g. "--column") and the text when malformed.
ImuColumn parse_imu_column(const std::string& text, const std::string& what);

/// The six columns of a simulated IMU named `imu` as ahtsim's recorder writes them
/// (IMU_accel_x/y/z [m/s^2], IMU_gyro_x/y/z [rad/s]; engine/recorder.cpp), units from the header.
std::vector<ImuColumn> simulated_imu_columns(const std::string& imu);

/// Parses CSV text (`origin` names it in messages).
TimeSeries parse_imu_csv(const std::string& text, const std::string& origin,
                         const ImuCsvMapping& mapping);

/// Reads an IMU recording from a CSV file (see above).
TimeSeries read_imu_csv(const std::string& path, const ImuCsvMapping& mapping);


}  // namespace ahtsim::io
