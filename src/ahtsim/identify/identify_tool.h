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
IdentificationResult identify_with(const SimulationObjective& objective, const FitOptions& settings,
                                   const FitProgress& progress = nullptr);

/// A start reached the optimum when its F is within this fraction of the best start's F
/// (starts that stop in another, worse minimum are listed but left out of the spread).
inline constexpr double kOptimumTolerance = 0.01;
bool reached_optimum(const FitResult& fit, const StartResult& start);

/// Spread of each parameter over the starts that reached the optimum.
std::vector<ParameterSpread> spread_over_starts(const FitResult& fit);

}  // namespace ahtsim::identify
