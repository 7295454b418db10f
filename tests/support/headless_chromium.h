#pragma once
// Loads a self-contained HTML page in Debian's headless Chromium (offline) and returns the DOM
// after its scripts ran, for tests that check that every chart drew (report/html_page.h).
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "support/run_command.h"

namespace ahtsim::testing {

inline constexpr const char* kChromium = "/usr/bin/chromium";

/// Where the browser is required: scripts/test.sh (and so CI) installs chromium and sets
/// AHTSIM_REQUIRE_CHROMIUM=1 for the suite, so there a missing browser fails the test.
inline bool chromium_required() {
  const char* v = std::getenv("AHTSIM_REQUIRE_CHROMIUM");
  return v && std::string(v) == "1";
}

}  // namespace ahtsim::testing

/// Ends a test's browser part when Debian's chromium is absent: a failure where it is required
/// (chromium_required()), else a skip. Checks before this line run either way.
#define AHTSIM_REQUIRE_CHROMIUM_OR_SKIP()                                                                         \
  do {                                                                                                            \
    if (!std::filesystem::exists(ahtsim::testing::kChromium)) {                                                  \
      if (ahtsim::testing::chromium_required())                                                                   \
        FAIL() << ahtsim::testing::kChromium << " is absent but AHTSIM_REQUIRE_CHROMIUM=1 (scripts/test.sh installs it)"; \
      GTEST_SKIP() << "the page was not rendered: Debian's chromium is not installed (scripts/test.sh installs it)"; \
    }                                                                                                             \
  } while (false)

namespace ahtsim::testing {

/// The DOM of `page` after its scripts ran; `profile_dir` is a scratch browser profile.
inline std::string render_dom(const std::filesystem::path& page, const std::filesystem::path& profile_dir) {
  return run_command(std::string(kChromium) +
                         " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
                         "--disable-background-networking --disable-component-update --disable-sync "
                         "--user-data-dir=" + profile_dir.string() +
                         " --virtual-time-budget=10000 --dump-dom file://" + page.string(),
                     false)
      .output;
}

/// Writes `html` to DIR/page.html and returns its DOM after the scripts ran (profile in DIR).
inline std::string dump_dom_in_headless_chromium(const std::string& html, const std::filesystem::path& dir) {
  const std::filesystem::path page = dir / "page.html";
  std::ofstream(page) << html;
  return render_dom(page, dir / "profile");
}

/// The value of the first attribute `name="…"` in `dom`, or "<missing>".
inline std::string dom_attribute(const std::string& dom, const std::string& name) {
  const std::string key = name + "=\"";
  const auto at = dom.find(key);
  if (at == std::string::npos) return "<missing>";
  return dom.substr(at + key.size(), dom.find('"', at + key.size()) - at - key.size());
}

}  // namespace ahtsim::testing
