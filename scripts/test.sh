#!/usr/bin/env bash
# All tests: install what is missing, build, run the GoogleTest suite under CTest.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
AHTSIM_EXTRA_PACKAGES="chromium" bash scripts/setup.sh   # chromium renders the HTML report in a test
# The browser tests fail rather than skip when chromium is missing here (tests/support/headless_chromium.h).
AHTSIM_REQUIRE_CHROMIUM=1 ctest --test-dir build --output-on-failure -j"$(nproc)" "$@"
