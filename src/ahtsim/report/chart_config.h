#pragma once
// Chart.js configurations for ahtsim's pages (report/html_page.h draws them): datasets of
// {x, y} points, linear axes with titles, and the configuration object as JSON text. Shared by
// the study report and the fit report.
#include <string>

#include <nlohmann/json.hpp>

namespace ahtsim::report {

nlohmann::json xy(double x, double y);
nlohmann::json scatter_dataset(const std::string& label, const std::string& colour, nlohmann::json points, double radius = 2);
nlohmann::json line_dataset(const std::string& label, const std::string& colour, nlohmann::json points, bool dashed = false,
                            bool step = false);
/// x axis of `type` ("linear" or "logarithmic") and a linear y axis, with titles.
nlohmann::json axes(const std::string& x, const std::string& y, const std::string& type = "linear");
/// The Chart.js configuration: {type, data: {datasets}, options: {scales, legend at the bottom}}.
std::string chart_config(const std::string& type, nlohmann::json datasets, nlohmann::json scales);

}  // namespace ahtsim::report
