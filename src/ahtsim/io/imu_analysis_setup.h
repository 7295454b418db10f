#pragma once
// Setup files of `ahtsim imu analyze SETUP.toml` (format "ahtsim-imu-analysis/1"): the
// recording, its column mapping and everything the command line can say, kept with the data
// so that an analysis is reproducible. Paths are relative to the setup file's folder; unknown
// keys are errors; bad values name the file, the line, the field and the value. Command-line
// options given beside a setup file override it (cli/imu_command.cpp). By example
// (examples/imu/lamb1-shake.toml):
//
//   format = "ahtsim-imu-analysis/1"
//   name = "synthetic lamb1 shake"          # optional; description = "…" optional too
//   [data]                                  # the identification file's [data] (io/imu_data_section.h)
//   file = "../identify/lamb1-imu.csv"
//   time_column = "time"  time_unit = "s"  resample_hz = 100.0
//   [[data.channels]]
//   name = "a_x"  column = "ax"  unit = "m/s^2"          # negate = true for a reversed axis
//   [window]  start_s = 0.6  end_s = 3.9    # each optional (default: the whole record)
//   [spectrum]
//   band_hz = [0.5, 8.0]                    # plausible band of the fundamental (analysis/imu_analysis.h)
//   reference = "a_x"                       # optional: the channel that defines f0
//   window = "rectangular"                  # or "hann"
//   [contact]                               # contact peaks of |a| (the defaults are [assumption]s)
//   min_height_mps2 = 180.0  min_prominence_mps2 = 50.0  min_separation_s = 0.1
//   [output]
//   folder = "out"                          # imu-analysis.json and imu-analysis.html go here
#include <optional>
#include <string>

#include "ahtsim/analysis/imu_analysis.h"
#include "ahtsim/io/imu_csv.h"

namespace ahtsim::io {

/// What one `ahtsim imu analyze` run reads, computes and writes (tools/imu_analyze_tool.h).
struct ImuAnalysisToolOptions {
  std::string recording;  ///< CSV file
  ImuCsvMapping mapping;
  analysis::ImuAnalysisOptions analysis;
  std::string json_path;  ///< empty: no JSON file
  std::string html_path;  ///< empty: no page
};

struct ImuAnalysisSetup {
  std::string name;
  ImuAnalysisToolOptions options;  ///< json_path / html_path left empty
  std::optional<std::string> output_folder;   ///< [output] folder, resolved against the file
};

ImuAnalysisSetup parse_imu_analysis_setup(const std::string& toml_text, const std::string& origin);
ImuAnalysisSetup read_imu_analysis_setup(const std::string& path);

/// Points the options' JSON and page at FOLDER/imu-analysis.json and FOLDER/imu-analysis.html.
void write_into_folder(ImuAnalysisToolOptions& options, const std::string& folder);

}  // namespace ahtsim::io
