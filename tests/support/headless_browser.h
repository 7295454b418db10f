#pragma once
// Loads an HTML page in headless Chromium (Debian `chromium`), offline, runs its scripts and
// returns the resulting DOM; and reads one attribute from it (the pages record which charts
// drew in data-charts-expected / data-charts-drawn / data-chart-error on <body>).
#include <filesystem>
#include <fstream>
#include <string>

#include "support/run_command.h"

namespace ahtsim::testing {

inline const char* kChromium = "/usr/bin/chromium";

/// The DOM after the page's scripts ran; `dir` holds the page and the browser profile.
inline std::string dump_dom_in_headless_chromium(const std::string& html, const std::filesystem::path& dir) {
  const std::filesystem::path page = dir / "page.html";
  std::ofstream(page) << html;
  return run_command(std::string(kChromium) +
                         " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
                         "--disable-background-networking --disable-component-update --disable-sync "
                         "--user-data-dir=" + (dir / "profile").string() +
                         " --virtual-time-budget=10000 --dump-dom file://" + page.string(),
                     false)
      .output;
}

inline std::string dom_attribute(const std::string& dom, const std::string& name) {
  const std::string key = name + "=\"";
  const auto at = dom.find(key);
  if (at == std::string::npos) return "<missing>";
  return dom.substr(at + key.size(), dom.find('"', at + key.size()) - at - key.size());
}

}  // namespace ahtsim::testing
