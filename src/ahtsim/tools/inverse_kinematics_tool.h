#pragma once
// `ahtsim ik SETUP.xml`: OpenSim's InverseKinematicsTool from its setup file
// (io/osim/ik_setup_file.h): the model, the TRC markers, the IKTaskSet weights, the
// coordinate tasks (default value, manual value, or from coordinate_file through a quintic
// GCV spline, as OpenSim does), the time range and accuracy; solved by
// solve_inverse_kinematics (inverse/inverse_kinematics.h). Outputs: the .mot (OpenSim's IK
// format, degrees) and a JSON report of the per-frame marker errors.
//
// Markers: a marker is tracked when it is in the model, in the TRC and has an IKMarkerTask
// with apply = true and weight > 0 (OpenSim 4 ignores markers without a task).
#include <functional>
#include <optional>
#include <string>

#include "ahtsim/io/osim/ik_setup_file.h"
#include "ahtsim/io/trc_file.h"
#include "ahtsim/model/model.h"
#include "ahtsim/inverse/inverse_kinematics.h"

namespace ahtsim::tools {

struct IkToolOptions {
  std::string setup;
  std::optional<std::string> out;     ///< overrides the setup's output_motion_file
  std::optional<std::string> report;  ///< JSON report; default: the .mot with .json
};

struct IkToolRun {
  io::osim::IkSetup setup;
  Model model;
  MarkerTrajectories markers;
  inverse::IkProblem problem;
  inverse::IkSolution solution;
  std::string motion_path;
  std::string report_path;
};

IkToolRun run_ik_tool(const IkToolOptions& settings,
                      const std::function<void(size_t, size_t)>& progress = {});

/// Summary over the trial: mean and largest frame RMS, the largest single marker error.
struct IkErrorSummary {
  size_t frames = 0;
  double mean_rms_m = 0, max_rms_m = 0, max_rms_time_s = 0;
  double max_m = 0, max_time_s = 0;
  std::string max_marker;
};
IkErrorSummary summarise_errors(const inverse::IkSolution& solution);

std::string format_ik_report_json(const IkToolRun& run);
/// Writes the .mot and the JSON report (atomically); returns their paths.
std::vector<std::string> write_ik_outputs(const IkToolRun& run);

}  // namespace ahtsim::tools
