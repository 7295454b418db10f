#pragma once
// Chart.js (Debian's libjs-chart.js), compiled into the report layer by
// cmake/embed_files.cmake so that every HTML report is one self-contained page.
namespace ahtsim::report {

/// The text of chart.min.js.
const char* chart_js();

}  // namespace ahtsim::report
