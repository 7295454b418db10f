#pragma once
// The animation page of one simulation (`ahtsim simulate --html`): DIR/animation.html beside
// the run's timeseries.csv and summary.json, drawn by report/animation_page.h from the run's
// recorded series, with the run's provenance (model, parameters and overrides, shake,
// engine, accuracy, ahtsim version) above it.
#include <string>

#include "ahtsim/report/animation_page.h"
#include "ahtsim/tools/simulate_tool.h"

namespace ahtsim::tools {

/// What the animation of a run shows: its model, series, the shaker's arm when the arm moved
/// the base, and its events (first contact, peak |α|, peak |ω|). Refers into `run`.
report::AnimationInput simulate_animation_input(const SimulateRun& run);

/// The page's HTML.
std::string format_simulate_animation(const SimulateRun& run);

/// Writes DIR/animation.html atomically; returns its path.
std::string write_simulate_animation(const SimulateRun& run, const std::string& dir);

}  // namespace ahtsim::tools
