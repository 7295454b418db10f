#pragma once
// One identification run on a prepared objective (SPEC §9): fit from every start, assess the
// optimum (spread over the starts, identifiability), collect the measured and simulated curves.
// The identify tool (tools/identify_tool.h) prepares the objective from the files; the
// outputs are written by io/identification_result_file.h.
#include <functional>
#include <string>

#include "ahtsim/identify/identification_result.h"
#include "ahtsim/identify/simulation_objective.h"

namespace ahtsim::identify {

/// Fits `objective` from every start of its identification and assesses the optimum.
IdentificationResult identify_with(const SimulationObjective& objective, const FitOptions& settings,
                                   const FitProgress& progress = nullptr);

/// A start reached the optimum when its F is within this fraction of the best start's F
/// (starts that stop in another, worse minimum are listed but left out of the spread).
inline constexpr double kOptimumTolerance = 0.01;
bool reached_optimum(const FitResult& fit, const StartResult& start);

/// Spread of each parameter over the starts that reached the optimum.
std::vector<ParameterSpread> spread_over_starts(const FitResult& fit);

}  // namespace ahtsim::identify
