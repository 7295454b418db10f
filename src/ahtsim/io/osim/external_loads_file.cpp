#include "ahtsim/io/osim/external_loads_file.h"

#include <fmt/format.h>

#include <filesystem>

#include "ahtsim/error.h"
#include "ahtsim/io/osim/tool_setup_xml.h"
#include "ahtsim/io/text_fields.h"

namespace ahtsim::io::osim {
namespace {

// Whether `p` names an existing file; a path the system cannot look up (too long, say) does not
// (std::filesystem::exists would throw for it).
bool file_exists(const std::filesystem::path& p) {
  std::error_code ec;
  return std::filesystem::exists(p, ec) && !ec;
}

ExternalForceSpec read_force(const SetupDocument& d, const pugi::xml_node& e) {
  ExternalForceSpec f;
  f.name = e.attribute("name").value();
  f.where = d.where(e);
  if (!f.name.empty()) f.where += fmt::format(" '{}'", f.name);
  auto text = [&](const char* property, std::string& into) {
    if (const auto t = d.text_of(e, property)) into = *t;
  };
  text("applied_to_body", f.applied_to_body);
  text("force_expressed_in_body", f.force_expressed_in_body);
  text("point_expressed_in_body", f.point_expressed_in_body);
  text("force_identifier", f.force_identifier);
  text("point_identifier", f.point_identifier);
  text("torque_identifier", f.torque_identifier);
  text("data_source_name", f.data_source_name);
  if (f.applied_to_body.empty()) throw Error(f.where + ": <applied_to_body> is missing");
  // ExternalForce::extendFinalizeFromProperties / extendConnectToModel.
  if (f.force_identifier.empty() && f.torque_identifier.empty())
    throw Error(f.where + ": neither <force_identifier> nor <torque_identifier> is given (no force or torque identified)");
  if (f.force_identifier.empty() && !f.point_identifier.empty())
    throw Error(f.where + ": <point_identifier> '" + f.point_identifier + "' is given for no applied force");
  return f;
}

}  // namespace

ExternalLoadsSetup read_external_loads(const std::string& path, const std::string& run_folder) {
  SetupDocument d;
  load_setup(path, "ExternalLoads", d);
  ExternalLoadsSetup out;
  out.path = path;
  out.name = d.tool.attribute("name").value();
  const pugi::xml_node objects = d.tool.child("objects");
  for (pugi::xml_node c = objects.first_child(); c; c = c.next_sibling()) {
    if (c.type() != pugi::node_element) continue;
    if (std::string(c.name()) != "ExternalForce")
      throw Error(d.where(c) + ": an ExternalLoads set holds ExternalForce elements only");
    out.forces.push_back(read_force(d, c));
  }
  if (out.forces.empty()) throw Error(d.where(d.tool) + ": no <ExternalForce> in <objects>");

  out.datafile_where = d.where(d.tool.child("datafile") ? d.tool.child("datafile") : d.tool);
  const auto datafile = d.text_of(d.tool, "datafile");
  if (!datafile) throw Error(out.datafile_where + ": <datafile> is missing or Unassigned");
  namespace fs = std::filesystem;
  const fs::path file(*datafile);
  if (file.is_absolute()) {
    out.datafile = *datafile;
  } else {
    const fs::path in_run = (fs::path(run_folder.empty() ? "." : run_folder) / file).lexically_normal();
    out.datafile = file_exists(in_run) ? in_run.string() : d.resolve(*datafile);
  }
  if (!file_exists(out.datafile))
    throw Error(fmt::format("{}: datafile '{}' not found (looked for {}{})", out.datafile_where, excerpt(*datafile, 200),
                            file.is_absolute() ? "" : (fs::path(run_folder.empty() ? "." : run_folder) / file).lexically_normal().string() + " and ",
                            out.datafile));
  out.model_kinematics_file = d.text_of(d.tool, "external_loads_model_kinematics_file");
  if (d.text_of(d.tool, "lowpass_cutoff_frequency_for_load_kinematics"))
    out.kinematics_cutoff_hz = d.number(d.tool, "lowpass_cutoff_frequency_for_load_kinematics", -1.0);
  return out;
}

}  // namespace ahtsim::io::osim
