#pragma once
// The [data] section shared by ahtsim's TOML files that read an IMU recording — identification
// files (io/identification_file.h) and `ahtsim imu analyze` setup files
// (io/imu_analysis_setup.h) — read into io/imu_csv.h's mapping:
//
//   [data]
//   file = "lamb1-imu.csv"          # the CSV recording, relative to the TOML file
//   time_column = "time"            # default "time"
//   time_unit = "s"                 # s or ms (default s)
//   resample_hz = 100.0             # optional: anti-aliased resampling (e.g. 250 → 100 Hz)
//   [[data.channels]]               # one or more
//   name = "a_x"                    # the channel's name in results
//   column = "ax"                   # the file column (default: name)
//   unit = "m/s^2"                  # m/s^2, g, rad/s, deg/s (default: the header's "[unit]")
//   negate = false                  # true: the channel is minus the column (an axis mounted reversed)
//
// A file may allow further per-channel keys (the identification's simulated, sigma): the
// caller reads them from each channel's table before its unknown keys are rejected. Errors
// name the file, the line and the field (io/toml_table.h).
#include <functional>
#include <optional>
#include <string>

#include "ahtsim/io/imu_csv.h"
#include "ahtsim/io/toml_table.h"

namespace ahtsim::io {

struct ImuDataSection {
  std::string file;                   ///< resolved against the TOML file
  ImuCsvMapping mapping;              ///< time column and unit, channels (no window)
  std::optional<double> resample_hz;
};

/// Reads `t` (the [data] table of the file `origin`). `channel_keys(table, index)` reads a
/// channel's further keys (may be empty). Unknown keys of `t` and of each channel are errors;
/// so are a unit that is not an IMU unit, a duplicate channel name and an empty channel list.
ImuDataSection read_imu_data_section(TomlTable& t, const std::string& origin,
                                     const std::function<void(TomlTable&, size_t)>& channel_keys = nullptr);

}  // namespace ahtsim::io
