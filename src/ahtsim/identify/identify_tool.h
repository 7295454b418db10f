#pragma once
// The identify tool (`ahtsim identify FILE`): prepare the objective (everything checked
// before anything runs), fit from every start, assess the optimum, collect the curves.
// Outputs are written by identify/result_writer.h.
#include <functional>
#include <string>

#include "ahtsim/identify/identification_result.h"
#include "ahtsim/identify/simulation_objective.h"

namespace ahtsim::identify {

/// Fits and assesses; throws ahtsim::Error on bad input (before fitting).
IdentificationResult run_identification(const Identification& id, const FitProgress& progress = nullptr,
                                        int threads_override = 0);

/// The same from a prepared objective (tests and benchmarks reuse one).
IdentificationResult identify_with(const SimulationObjective& objective, const FitSettings& settings,
                                   const FitProgress& progress = nullptr);

/// Spread of each parameter over the starts (those that converged, or all when none did).
std::vector<ParameterSpread> spread_over_starts(const FitResult& fit);

}  // namespace ahtsim::identify
