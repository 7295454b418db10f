#pragma once
// The identify tool (`ahtsim identify FILE`): read the files the identification names
// (io/identification_inputs.h), prepare the objective (everything checked before anything
// runs), fit from every start and assess the optimum (identify/identification_run.h).
// Outputs are written by io/identification_result_file.h.
#include "ahtsim/identify/identification_result.h"
#include "ahtsim/identify/identification_run.h"
#include "ahtsim/identify/simulation_objective.h"

namespace ahtsim::tools {

/// The objective of `id` with its files read; throws ahtsim::Error naming the file and field.
identify::SimulationObjective prepare_objective(const identify::Identification& id);

/// Fits and assesses; throws ahtsim::Error on bad input (before fitting).
identify::IdentificationResult run_identification(const identify::Identification& id,
                                                  const identify::FitProgress& progress = nullptr,
                                                  int threads_override = 0);

}  // namespace ahtsim::tools
