#pragma once
// The study report of a rare-event or Sobol' study (study/rare_event_study.h): the store's
// result (meta "rare_event_result" or "sobol_result") as one self-contained page, with the
// study's provenance (study file, model fingerprint, seed, accuracy, ahtsim version).
#include <string>

#include "ahtsim/study/store.h"

namespace ahtsim::report {

/// True when the store holds a rare-event or Sobol' result (study report then uses this page).
bool has_rare_event_result(const study::Store& store);
/// Throws ahtsim::Error when the store has neither result.
std::string format_rare_event_report(const study::Store& store);

}  // namespace ahtsim::report
