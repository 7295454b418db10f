#include "ahtsim/io/imu_data_section.h"

#include <cmath>

#include "ahtsim/io/relative_path.h"

namespace ahtsim::io {

ImuDataSection read_imu_data_section(TomlTable& t, const std::string& origin,
                                     const std::function<void(TomlTable&, size_t)>& channel_keys) {
  ImuDataSection d;
  d.file = resolve_against_file(t.required_string("file"), origin);
  d.mapping.time_column = t.string("time_column").value_or(d.mapping.time_column);
  d.mapping.time_unit = t.string("time_unit").value_or(d.mapping.time_unit);
  if (d.mapping.time_unit != "s" && d.mapping.time_unit != "ms")
    t.fail("time_unit", "\"" + d.mapping.time_unit + "\" is not s or ms");
  if (t.has("resample_hz")) {
    const double hz = t.required_number("resample_hz");
    if (!(hz > 0) || !std::isfinite(hz)) t.fail("resample_hz", "must be a positive number, not " + toml_number(hz));
    d.resample_hz = hz;
  }
  std::vector<TomlTable> channels = t.tables("channels");
  for (size_t i = 0; i < channels.size(); ++i) {
    TomlTable& c = channels[i];
    ImuColumn col;
    col.channel = c.required_string("name");
    col.file_column = c.string("column").value_or(col.channel);
    col.unit = c.string("unit").value_or("");
    if (!col.unit.empty() && !imu_si_conversion(col.unit))
      c.fail("unit", "\"" + col.unit + "\" is not m/s^2, g, rad/s or deg/s");
    col.negate = c.boolean("negate").value_or(false);
    for (const auto& other : d.mapping.columns)
      if (other.channel == col.channel) c.fail("name", "channel '" + col.channel + "' is declared twice");
    if (channel_keys) channel_keys(c, i);
    c.reject_unknown_keys();
    d.mapping.columns.push_back(col);
  }
  if (d.mapping.columns.empty()) t.fail("channels", "at least one [[data.channels]] is required");
  return d;
}

}  // namespace ahtsim::io
