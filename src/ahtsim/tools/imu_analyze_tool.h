#pragma once
// The `ahtsim imu analyze` tool: read an IMU recording (io/imu_csv.h), analyse it
// (tools/imu_analysis.h), and write the JSON and the HTML page (report/imu_report.h), each
// atomically; everything is checked before anything is written.
#include <string>
#include <vector>

#include "ahtsim/io/imu_csv.h"
#include "ahtsim/tools/imu_analysis.h"

namespace ahtsim::tools {

struct ImuAnalysisToolOptions {
  std::string recording;  ///< CSV file
  io::ImuCsvMapping mapping;
  ImuAnalysisOptions analysis;
  std::string json_path;  ///< empty: no JSON file
  std::string html_path;  ///< empty: no page
};

struct ImuAnalysisToolRun {
  ImuAnalysis analysis;
  std::vector<std::string> written;
};

ImuAnalysisToolRun run_imu_analysis_tool(const ImuAnalysisToolOptions& options);

/// The summary table (one row per channel, then the acceleration magnitude), shared by the
/// text output and the page.
struct ImuSummaryTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};
ImuSummaryTable imu_summary_table(const ImuAnalysis& analysis);

/// Human-readable summary: the fundamental, the settings, and the table.
std::string format_imu_analysis_text(const ImuAnalysis& analysis);

/// The HTML page of an analysis (report/imu_report.h).
std::string format_imu_analysis_html(const ImuAnalysis& analysis);

}  // namespace ahtsim::tools
