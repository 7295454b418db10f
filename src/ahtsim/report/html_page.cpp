#include "ahtsim/report/html_page.h"

#include "ahtsim/report/chart_js.h"

namespace ahtsim::report {

std::string escape_html(const std::string& t) {
  std::string out;
  for (char c : t) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

void HtmlPage::heading(const std::string& text) { body_ += "<h2>" + escape_html(text) + "</h2>\n"; }
void HtmlPage::paragraph(const std::string& html) { body_ += "<p>" + html + "</p>\n"; }
void HtmlPage::caveat(const std::string& text) { body_ += "<div class=\"caveat\">" + escape_html(text) + "</div>\n"; }

void HtmlPage::table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  body_ += "<table><tr>";
  for (const auto& h : header) body_ += "<th>" + escape_html(h) + "</th>";
  body_ += "</tr>\n";
  for (const auto& r : rows) {
    body_ += "<tr>";
    for (const auto& c : r) body_ += "<td>" + escape_html(c) + "</td>";
    body_ += "</tr>\n";
  }
  body_ += "</table>\n";
}

void HtmlPage::chart(const Chart& c) {
  body_ += "<figure><figcaption><b>" + escape_html(c.title) + "</b> " + escape_html(c.caption) +
           "</figcaption><div class=\"chart\"><canvas id=\"" + escape_html(c.id) + "\"></canvas></div></figure>\n";
  charts_.push_back(c);
}

void HtmlPage::details(const std::string& summary, const std::string& text) {
  body_ += "<details><summary>" + escape_html(summary) + "</summary><pre>" + escape_html(text) + "</pre></details>\n";
}

void HtmlPage::embed(const std::string& html) { body_ += html; }

std::string HtmlPage::render() const {
  std::string script = "const charts = [\n";
  for (const auto& c : charts_) script += "  [\"" + c.id + "\", " + c.config_json + "],\n";
  script += R"js(];
Chart.defaults.animation = false;
Chart.defaults.font.size = 12;
let drawn = [];
for (const [id, config] of charts) {
  const canvas = document.getElementById(id);
  try {
    new Chart(canvas, config);
    // A chart "drew" when its canvas holds non-transparent pixels.
    const ctx = canvas.getContext('2d');
    const data = ctx.getImageData(0, 0, canvas.width, canvas.height).data;
    let ink = 0;
    for (let i = 3; i < data.length; i += 4) if (data[i] > 0) ink++;
    if (ink > 100) drawn.push(id);
  } catch (e) {
    document.body.dataset.chartError = (document.body.dataset.chartError || '') + id + ': ' + e + '; ';
  }
}
document.body.dataset.chartsDrawn = drawn.join(',');
document.body.dataset.chartsExpected = charts.map(c => c[0]).join(',');
)js";
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" + escape_html(title_) +
         "</title>\n<style>\nbody{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}"
         "h1{font-size:1.6em}h2{font-size:1.25em;margin-top:1.6em;border-bottom:1px solid #ccc}"
         "table{border-collapse:collapse;margin:.5em 0}td,th{border:1px solid #ccc;padding:.25em .6em;text-align:right}"
         "th{background:#f3f3f3}.caveat{background:#fff4e5;border-left:4px solid #e69500;padding:.6em 1em;margin:1em 0}"
         "figure{margin:1.2em 0}.chart{position:relative;height:380px}pre{background:#f7f7f7;padding:1em;overflow:auto;"
         "font-size:.85em}\n</style>\n<script>\n" +
         std::string(chart_js()) + "\n</script>\n</head><body>\n<h1>" + escape_html(title_) + "</h1>\n" + body_ +
         "<script>\n" + script + "</script>\n</body></html>\n";
}

}  // namespace ahtsim::report
