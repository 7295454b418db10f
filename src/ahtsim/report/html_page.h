#pragma once
// The one builder of ahtsim's HTML pages (study report now; fit and anatomy reports later):
// a self-contained page — styles, Chart.js (Debian libjs-chart.js, inlined), the data as
// JSON, and a script that draws each chart and then records, in the page itself, which
// charts drew pixels (data-charts-drawn on <body>), so a headless browser can check them.
#include <string>
#include <vector>

namespace ahtsim::report {

/// A chart: a canvas with a title and caption, and a Chart.js configuration as JSON text
/// (the page passes it to `new Chart(canvas, config)`).
struct Chart {
  std::string id;
  std::string title;
  std::string caption;
  std::string config_json;
};

class HtmlPage {
 public:
  explicit HtmlPage(std::string title) : title_(std::move(title)) {}
  void heading(const std::string& text);
  void paragraph(const std::string& html);
  /// A table; cells are text (escaped).
  void table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);
  /// A warning box (e.g. the thresholds' caveat).
  void caveat(const std::string& text);
  void chart(const Chart& chart);
  /// Preformatted text in a collapsible block (provenance: files as run).
  void details(const std::string& summary, const std::string& text);
  /// HTML placed as given (a component with its own script, e.g. report/animation_page.h).
  void embed(const std::string& html);
  std::string render() const;

 private:
  std::string title_;
  std::string body_;
  std::vector<Chart> charts_;
};

std::string escape_html(const std::string& text);

}  // namespace ahtsim::report
