#pragma once
// The simulate tool: one forward simulation of a model under a shake (or a measured base
// motion), with everything checked before anything runs and outputs written atomically:
//   DIR/timeseries.csv   every output on the grid (SI units in the header)
//   DIR/timeseries.sto   the same as an OpenSim Storage file
//   DIR/summary.json     peaks, contact events, solver statistics and provenance
// The CLI (`ahtsim simulate`) is a thin shell over run_simulate().
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ahtsim/engine/engine.h"
#include "ahtsim/model/fields.h"
#include "ahtsim/model/model.h"
#include "ahtsim/shaker/arm.h"
#include "ahtsim/shaker/arm_kinetics.h"

namespace ahtsim::tools {

enum class ShakeKind { kArc, kLinear };

struct SimulateOptions {
  std::string model = "infant-4.5mo";     ///< reference model name or model file
  std::string shaker = "adult-male-50th"; ///< shipped shaker name or shaker file
  ShakeKind shake = ShakeKind::kArc;      ///< which of the shaker's reference shakes
  std::optional<double> frequency_hz;     ///< overrides of the reference shake
  std::optional<std::array<double, 3>> amplitudes_rad;
  std::optional<double> phase_rad;
  std::string base_csv;                   ///< measured base pose CSV instead of the arm
  /// Measured base motion (.csv, or .mot/.sto e.g. from `ahtsim ik`; io/base_motion_storage.h)
  std::string base_motion;
  std::optional<std::array<std::string, 3>> base_columns;  ///< x, y, pitch columns of a .mot
  /// base_motion is a 6-DOF torso trajectory (.mot/.sto): x, y, z and the body-fixed X-Y-Z
  /// angles, prescribed in full on the Simbody engine (io/base_motion_storage.h).
  bool spatial_base_motion = false;
  std::optional<std::array<std::string, 6>> spatial_base_columns;  ///< tx, ty, tz, rx, ry, rz columns
  bool still_base = false;                ///< hold the base at rest (no shake): free motion under gravity
  std::string head_body;                  ///< overrides the model's head body (outputs)
  std::string base_body;                  ///< .osim models: the prescribed body (default ground)
  /// Smoothing-spline cutoff for base_csv / base_motion: `simulate --base-cutoff`, whose
  /// documented default this is ([assumption], cli/simulate_command.cpp, README).
  double base_cutoff_hz = 10.0;
  /// A measured base motion must cover the run's shaking time [0, duration]; with
  /// hold_base_after_end the base instead holds its last pose after the data end (said in
  /// summary.json's base_motion).
  bool hold_base_after_end = false;
  std::vector<std::pair<std::string, double>> sets;  ///< --set name=value, in order
  std::optional<double> duration_s;       ///< default 5 s
  double output_step_s = 1e-3;
  SolverOptions solver;
  std::string engine = "auto";  ///< auto | chain | spatial | simbody (choose_engine)
  /// Shaker strength (thesis Appendix E): scales the limits of the kinetic verdict and, for a
  /// torque-driven shaker, the limits its torques are clamped to.
  double strength_factor = 1.0;
  /// Shaker kinetics with the infant as one rigid load (the thesis's method), or with the
  /// torso rigid plus the actual load of the neck and head on it (impacts included),
  /// sampled on the output grid.
  bool kinetics_with_neck_load = false;
};

/// Everything a run used, resolved (for provenance and printing).
struct SimulateRun {
  Model model;
  std::string model_origin;
  std::optional<shaker::ShakerArm> arm;
  std::optional<shaker::ShakeSinusoids> shake;
  /// The torque-driven shaker (SPEC §14.1) when the shaker file has a [torque_drive]; then
  /// `shake` is empty and RunResult::arm_drive says what the arm did.
  std::optional<ArmDrive> arm_drive;
  double strength_factor = 1.0;
  Protocol protocol;
  SolverOptions solver;
  std::string engine_note;  ///< which engine ran and why
  RunResult result;
  /// Shaker kinetics of the shake (SPEC §5.3: the infant as one rigid load, half per arm,
  /// impacts excluded), when the base is the shaker's arm.
  std::optional<shaker::KineticsSummary> kinetics;
  std::string kinetics_method;
  /// What the kinetics do not check, for an off-axis shake (shaker::kOffAxisKineticsScope);
  /// empty for a sagittal shake, whose every load the check takes.
  std::string kinetics_scope;
  /// Values given in place of the model's or shaker's (`--set`, `--frequency`,
  /// `--amplitudes`, `--phase`), in order: summary.json's `provenance.overrides`.
  std::vector<Override> overrides;
};

/// Loads and checks every input, then runs. Throws ahtsim::Error on bad input.
SimulateRun run_simulate(const SimulateOptions& settings);

/// The JSON summary (summary.json) of a run.
std::string format_summary_json(const SimulateRun& run);

/// Writes DIR/timeseries.csv, DIR/timeseries.sto and DIR/summary.json (each atomically,
/// the directory created if needed); returns the paths written.
std::vector<std::string> write_simulate_outputs(const SimulateRun& run, const std::string& dir);

/// The error `ahtsim simulate` (and the Python package) raises for a failed run: the
/// integrator's failure and, when the equations were not finite at the start, a hint naming
/// the values the user changed (`set_texts`: the `--set`s as "NAME=VALUE").
std::string simulate_failure_message(const SimulateRun& run, const std::vector<std::string>& set_texts);

}  // namespace ahtsim::tools
