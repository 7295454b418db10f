#pragma once
// The `ahtsim imu analyze` tool: read an IMU recording (io/imu_csv.h), analyse it
// (analysis/imu_analysis.h), and write the JSON and the HTML page (report/imu_report.h), each
// atomically; everything is checked before anything is written.
#include <string>
#include <vector>

#include "ahtsim/analysis/imu_analysis.h"
#include "ahtsim/io/imu_analysis_setup.h"

namespace ahtsim::tools {

struct ImuAnalysisToolRun {
  analysis::ImuAnalysis analysis;
  std::vector<std::string> written;
};

ImuAnalysisToolRun run_imu_analysis_tool(const io::ImuAnalysisToolOptions& options);

/// The summary table (one row per channel, then the acceleration magnitude), shared by the
/// text output and the page.
struct ImuSummaryTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};
ImuSummaryTable imu_summary_table(const analysis::ImuAnalysis& analysis);

/// Human-readable summary: the fundamental, the settings, and the table.
std::string format_imu_analysis_text(const analysis::ImuAnalysis& analysis);

/// The HTML page of an analysis (report/imu_report.h).
std::string format_imu_analysis_html(const analysis::ImuAnalysis& analysis);

}  // namespace ahtsim::tools
