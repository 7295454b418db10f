#pragma once
// The calibrate tool (`ahtsim calibrate FILE`): read a calibration file (io/calibration_file.h),
// its model and shaker, prepare the objective of published targets (everything checked and one
// run at the first start before fitting), fit from every start and assess the optimum
// (identify/calibration.h). result.json records the model, shaker, targets with their
// sources, every start, the fitted values with intervals, identifiability and ahtsim's version.
#include <memory>
#include <string>

#include "ahtsim/identify/calibration.h"

namespace ahtsim::tools {

struct CalibrationRun {
  std::shared_ptr<const identify::CalibrationObjective> objective;
  identify::CalibrationResult result;
};

/// Loads, checks, fits; throws ahtsim::Error on bad input (before fitting). threads_override
/// > 0 replaces the file's fit.threads.
CalibrationRun run_calibration(const identify::Calibration& c, const identify::FitProgress& progress = nullptr,
                               int threads_override = 0);

/// The prepared objective only (its files read and checked, one run at the first start).
identify::CalibrationObjective prepare_calibration(const identify::Calibration& c);

std::string format_calibration_json(const CalibrationRun& run);
/// Targets (published, first start, fitted) and parameters (fitted, 95 % interval, spread) as text.
std::string format_calibration_table(const CalibrationRun& run);

}  // namespace ahtsim::tools
