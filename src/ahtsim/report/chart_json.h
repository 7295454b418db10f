#pragma once
// Chart.js configuration pieces shared by ahtsim's report pages (report/html_page.h draws
// them): points, line and scatter datasets, axes and the chart configuration.
#include <string>

#include <nlohmann/json.hpp>

namespace ahtsim::report {

/// A point {x, y}.
nlohmann::json xy(double x, double y);

/// Points drawn as dots (no line).
nlohmann::json scatter_dataset(const std::string& label, const std::string& colour, nlohmann::json points,
                               double radius = 2);

/// Points joined by a line (no dots); dashed or stepped on request.
nlohmann::json line_dataset(const std::string& label, const std::string& colour, nlohmann::json points,
                            bool dashed = false, bool step = false);

/// x and y axes with titles; `type` is the x axis type ("linear" or "logarithmic").
nlohmann::json axes(const std::string& x, const std::string& y, const std::string& type = "linear");

/// A Chart.js configuration (responsive, legend at the bottom) as JSON text.
std::string chart_config(const std::string& type, nlohmann::json datasets, nlohmann::json scales);

}  // namespace ahtsim::report
