#include "ahtsim/io/osim/ik_setup_file.h"

#include <fmt/format.h>

#include <cmath>

#include <filesystem>

#include "ahtsim/error.h"
#include "ahtsim/io/osim/tool_setup_xml.h"

namespace ahtsim::io::osim {
namespace {

IkCoordinateTask::ValueType value_type(const SetupDocument& d, const pugi::xml_node& task) {
  const auto t = d.text_of(task, "value_type");
  if (!t || *t == "default_value") return IkCoordinateTask::ValueType::kDefaultValue;
  if (*t == "manual_value") return IkCoordinateTask::ValueType::kManualValue;
  if (*t == "from_file") return IkCoordinateTask::ValueType::kFromFile;
  throw Error(fmt::format("{}: value_type '{}' is not default_value, manual_value or from_file",
                          d.where(task.child("value_type")), *t));
}

void read_tasks(const SetupDocument& d, IkSetup& out) {
  const pugi::xml_node set = d.tool.child("IKTaskSet");
  for (pugi::xml_node task : set.child("objects").children()) {
    if (task.type() != pugi::node_element) continue;
    const std::string tag = task.name(), name = task.attribute("name").value();
    if (name.empty()) throw Error(fmt::format("{}: a task needs a name attribute", d.where(task)));
    const bool apply = d.flag(task, "apply", true);
    const double weight = d.number(task, "weight", 1.0);
    if (!(weight >= 0) || !std::isfinite(weight))
      throw Error(fmt::format("{}: weight {} of task '{}' must be finite and ≥ 0", d.where(task), weight, name));
    if (tag == "IKMarkerTask") {
      out.marker_tasks.push_back({name, apply, weight});
    } else if (tag == "IKCoordinateTask") {
      out.coordinate_tasks.push_back({name, apply, weight, value_type(d, task), d.number(task, "value", 0.0)});
    } else {
      throw Error(fmt::format("{}: unknown task type (IKMarkerTask or IKCoordinateTask expected)", d.where(task)));
    }
  }
}

}  // namespace

IkSetup read_ik_setup(const std::string& path) {
  SetupDocument d;
  load_setup(path, "InverseKinematicsTool", d);
  IkSetup out;
  out.setup_path = path;
  out.tool_name = d.tool.attribute("name").value();
  out.model_file = d.required_file("model_file");
  out.marker_file = d.required_file("marker_file");
  if (const auto c = d.text_of(d.tool, "coordinate_file")) out.coordinate_file = d.resolve(*c);
  read_tasks(d, out);
  out.time_range_s = d.range(d.tool, "time_range");
  out.accuracy = d.number(d.tool, "accuracy", 1e-5);
  if (!(out.accuracy > 0) || !std::isfinite(out.accuracy))
    throw Error(fmt::format("{}: accuracy {} must be positive", d.where(d.tool.child("accuracy")), out.accuracy));
  out.constraint_weight = d.number(d.tool, "constraint_weight", INFINITY);
  out.report_errors = d.flag(d.tool, "report_errors", true);
  out.output_motion_file = d.output_file("output_motion_file");
  return out;
}

}  // namespace ahtsim::io::osim
