#include "ahtsim/report/chart_config.h"

namespace ahtsim::report {

using nlohmann::json;

json xy(double x, double y) { return json{{"x", x}, {"y", y}}; }

json scatter_dataset(const std::string& label, const std::string& colour, json points, double radius) {
  return {{"label", label}, {"data", std::move(points)}, {"backgroundColor", colour}, {"borderColor", colour},
          {"pointRadius", radius}, {"showLine", false}};
}

json line_dataset(const std::string& label, const std::string& colour, json points, bool dashed, bool step) {
  json d = {{"label", label}, {"data", std::move(points)}, {"borderColor", colour}, {"backgroundColor", colour},
            {"pointRadius", 0}, {"showLine", true}, {"fill", false}, {"borderWidth", 2}};
  if (dashed) d["borderDash"] = {6, 4};
  if (step) d["stepped"] = true;
  return d;
}

json axes(const std::string& x, const std::string& y, const std::string& type) {
  return {{"x", {{"type", type}, {"title", {{"display", true}, {"text", x}}}}},
          {"y", {{"type", "linear"}, {"title", {{"display", true}, {"text", y}}}}}};
}

std::string chart_config(const std::string& type, json datasets, json scales) {
  return json{{"type", type},
              {"data", {{"datasets", std::move(datasets)}}},
              {"options", {{"responsive", true}, {"maintainAspectRatio", false}, {"scales", std::move(scales)},
                           {"plugins", {{"legend", {{"position", "bottom"}}}}}}}}
      .dump();
}

}  // namespace ahtsim::report
