#pragma once
// One trial of a study run again with its time series kept (the study itself keeps peaks
// only), for the report's animations of the worst trials (report/study_animations.h): the
// same sample (seed, trial index) applied to the model and the shake as run_trial applies it
// (study/trial.h), on the study's engine, protocol and accuracy, recorded on a 1-ms grid.
#include <optional>
#include <string>

#include "ahtsim/engine/run_result.h"
#include "ahtsim/study/trial.h"

namespace ahtsim::study {

struct ReplayedTrial {
  long index = 0;
  std::vector<double> inputs;  ///< sampled value per random variable
  Model model;                 ///< with the sample applied
  shaker::ShakeSinusoids shake;
  std::optional<ArmDrive> drive;  ///< with the sample applied, for a torque-driven shaker
  RunResult run;
};

/// Trial `index` again, with its series on an `output_step_s` grid. Throws ahtsim::Error
/// naming the trial for a sample the model rejects or a solver failure.
ReplayedTrial replay_trial(const PreparedStudy& study, long index, double output_step_s = 1e-3);

}  // namespace ahtsim::study
