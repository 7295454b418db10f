#include "ahtsim/io/imu_csv.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "ahtsim/error.h"
#include "ahtsim/io/atomic_file.h"
#include "ahtsim/io/csv_file.h"
#include "ahtsim/io/text_fields.h"

namespace ahtsim::io {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kStandardGravity_mps2 = 9.80665;  // SPEC §1

std::string list_units() { return "m/s^2, g, rad/s or deg/s"; }

std::string header_names(const TimeSeries& s, const std::string& time_column) {
  std::string out = time_column;
  for (const auto& c : s.columns) out += ", " + c.name;
  return out;
}

// The unit of one mapped column after reconciling the mapping with the header.
SiConversion column_conversion(const ImuColumn& m, const TimeSeries::Column& c,
                               const std::string& origin) {
  const std::string& unit = m.unit.empty() ? c.unit : m.unit;
  if (unit.empty())
    throw Error(fmt::format("{}: column '{}': no unit stated (give it in the mapping, e.g. "
                            "'{}[m/s^2]', or in the header, e.g. '{} [m/s^2]'; one of {})",
                            origin, m.file_column, m.file_column, m.file_column, list_units()));
  const auto conv = imu_si_conversion(unit);
  if (!conv)
    throw Error(fmt::format("{}: column '{}': unit '{}' is not {}", origin, m.file_column, unit,
                            list_units()));
  if (!m.unit.empty() && !c.unit.empty()) {
    const auto header = imu_si_conversion(c.unit);
    if (!header || header->si_unit != conv->si_unit || header->factor != conv->factor)
      throw Error(fmt::format("{}: column '{}': the mapping says unit '{}' but the header says '{}'",
                              origin, m.file_column, m.unit, c.unit));
  }
  return *conv;
}


}  // namespace

std::optional<SiConversion> imu_si_conversion(const std::string& unit) {
  static const std::map<std::string, SiConversion> kUnits = {
      {"m/s^2", {"m/s^2", 1.0}},
      {"m/s2", {"m/s^2", 1.0}},
      {"m/s²", {"m/s^2", 1.0}},
      {"g", {"m/s^2", kStandardGravity_mps2}},
      {"rad/s", {"rad/s", 1.0}},
      {"deg/s", {"rad/s", kPi / 180.0}},
      {"°/s", {"rad/s", kPi / 180.0}},
  };
  const auto it = kUnits.find(std::string(trim(unit)));
  if (it == kUnits.end()) return std::nullopt;
  return it->second;
}

ImuColumn parse_imu_column(const std::string& text, const std::string& what) {
  ImuColumn c;
  std::string rest = text;
  const size_t eq = rest.find('=');
  if (eq != std::string::npos) {
    c.channel = std::string(trim(std::string_view(rest).substr(0, eq)));
    rest = rest.substr(eq + 1);
  }
  const std::string_view lead = trim(rest);
  if (!lead.empty() && lead.front() == '-' && eq != std::string::npos) {
    c.negate = true;
    rest = std::string(lead.substr(1));
  }
  const size_t open = rest.find('[');
  c.file_column = std::string(trim(std::string_view(rest).substr(0, open)));
  if (open != std::string::npos) {
    const size_t close = rest.find(']', open);
    if (close == std::string::npos || !trim(std::string_view(rest).substr(close + 1)).empty())
      throw Error(fmt::format("{} '{}': malformed unit (expected CHANNEL=COLUMN[UNIT])", what, text));
    c.unit = std::string(trim(std::string_view(rest).substr(open + 1, close - open - 1)));
    if (!imu_si_conversion(c.unit))
      throw Error(fmt::format("{} '{}': unit '{}' is not {}", what, text, c.unit, list_units()));
  }
  if (c.file_column.empty() || (eq != std::string::npos && c.channel.empty()))
    throw Error(fmt::format("{} '{}': expected CHANNEL=COLUMN[UNIT], COLUMN[UNIT] or COLUMN", what,
                            text));
  if (c.channel.empty()) c.channel = c.file_column;
  return c;
}

std::vector<ImuColumn> simulated_imu_columns(const std::string& imu) {
  std::vector<ImuColumn> out;
  for (const char* kind : {"accel", "gyro"})
    for (const char* ax : {"x", "y", "z"}) {
      const std::string name = fmt::format("{}_{}_{}", imu, kind, ax);
      out.push_back({name, name, ""});
    }
  return out;
}

TimeSeries parse_imu_csv(const std::string& text, const std::string& origin,
                         const ImuCsvMapping& mapping) {
  if (mapping.columns.empty()) throw Error(origin + ": no IMU columns mapped");
  const TimeSeries all = parse_csv_time_series(text, origin, mapping.time_column, mapping.time_unit);
  TimeSeries picked;
  picked.time_s = all.time_s;
  for (const ImuColumn& m : mapping.columns) {
    const int i = all.find(m.file_column);
    if (i < 0)
      throw Error(fmt::format("{}: column '{}': not in the header (columns: {})", origin,
                              m.file_column, header_names(all, mapping.time_column)));
    if (picked.find(m.channel) >= 0)
      throw Error(fmt::format("{}: column '{}': channel '{}' is mapped twice", origin, m.file_column,
                              m.channel));
    const auto& c = all.columns[static_cast<size_t>(i)];
    const SiConversion conv = column_conversion(m, c, origin);
    TimeSeries::Column out{m.channel, conv.si_unit, c.values};
    const double factor = m.negate ? -conv.factor : conv.factor;
    for (double& v : out.values) v *= factor;
    picked.columns.push_back(std::move(out));
  }
  return select_time_window(picked, mapping.window_start_s, mapping.window_end_s, origin);
}

TimeSeries read_imu_csv(const std::string& path, const ImuCsvMapping& mapping) {
  return parse_imu_csv(read_text_file(path), path, mapping);
}

}  // namespace ahtsim::io
