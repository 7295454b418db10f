#pragma once
// The IMU analysis page (docs/imu-analysis.md): a summary table, each channel's time series with
// its per-cycle maxima and minima marked, the acceleration magnitude with its contact peaks,
// and each channel's single-sided amplitude spectrum with the fundamental marked. Built by
// the one page builder (report/html_page.h). The page takes plain data (numerics types), so
// that the report layer knows nothing of the tool that computed it (analysis/imu_analysis.h).
#include <string>
#include <vector>

#include "ahtsim/numerics/peaks.h"
#include "ahtsim/numerics/spectrum.h"

namespace ahtsim::report {

struct ImuReportChannel {
  std::string name;
  std::string unit;
  std::vector<double> values;   ///< on ImuReport::time_s
  AmplitudeSpectrum spectrum;   ///< empty: no spectrum chart (the |a| channel)
  std::vector<Peak> maxima;     ///< marked as upward triangles (per-cycle maxima or contact peaks)
  std::vector<Peak> minima;     ///< marked as downward triangles
  std::string maxima_label = "per-cycle maxima";
};

struct ImuReport {
  std::string title;
  std::vector<std::string> paragraphs;  ///< text (escaped)
  std::vector<std::string> table_header;
  std::vector<std::vector<std::string>> table_rows;
  double fundamental_hz = 0;
  double spectrum_max_hz = 0;  ///< spectra drawn from 0 to this
  std::vector<double> time_s;
  std::vector<ImuReportChannel> channels;
  std::string details;  ///< shown in a collapsible block (e.g. the JSON)
};

std::string format_imu_report(const ImuReport& report);

}  // namespace ahtsim::report
