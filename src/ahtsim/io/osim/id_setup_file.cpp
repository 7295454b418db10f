#include "ahtsim/io/osim/id_setup_file.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "ahtsim/error.h"
#include "ahtsim/io/osim/tool_setup_xml.h"

namespace ahtsim::io::osim {

IdSetup read_id_setup(const std::string& path) {
  SetupDocument d;
  load_setup(path, "InverseDynamicsTool", d);
  IdSetup out;
  out.setup_path = path;
  out.tool_name = d.tool.attribute("name").value();
  out.model_file = d.required_file("model_file");
  if (const auto c = d.text_of(d.tool, "coordinates_file")) out.coordinates_file = d.resolve(*c);
  if (d.text_of(d.tool, "coordinates_in_degrees"))
    out.coordinates_in_degrees = d.flag(d.tool, "coordinates_in_degrees", true);
  out.lowpass_cutoff_hz = d.number(d.tool, "lowpass_cutoff_frequency_for_coordinates", -1.0);
  if (!std::isfinite(out.lowpass_cutoff_hz))
    throw Error(fmt::format("{}: the cutoff must be a finite number of Hz (negative = no filter)",
                            d.where(d.tool.child("lowpass_cutoff_frequency_for_coordinates"))));
  out.time_range_s = d.range(d.tool, "time_range");
  out.forces_to_exclude = d.words(d.tool, "forces_to_exclude");
  if (const auto e = d.text_of(d.tool, "external_loads_file")) out.external_loads_file = d.resolve(*e);
  out.output_gen_force_file = d.output_file("output_gen_force_file");
  return out;
}

}  // namespace ahtsim::io::osim
