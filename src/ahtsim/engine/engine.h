#pragma once
// The engine interface: build a simulation from a Model, run it under a prescribed base
// motion and a protocol, and return plain results. Simbody (engine/simbody/) is the
// general engine and the reference; a specialised engine plugs in behind the same call
// without touching models, the CLI or outputs.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ahtsim/engine/run_result.h"
#include "ahtsim/model/model.h"
#include "ahtsim/motion/base_motion.h"
#include "ahtsim/motion/head_load.h"

namespace ahtsim {

enum class IntegratorKind {
  kCpodes,            ///< implicit BDF with Newton iteration (SUNDIALS CPODES in Simbody); the default
  kRungeKuttaMerson,  ///< explicit, 4th/5th order with error control
};
std::string to_string(IntegratorKind kind);

/// Numerical settings of a run (SPEC §2: every result reports the accuracy it ran at).
struct SolverOptions {
  IntegratorKind integrator = IntegratorKind::kCpodes;
  double accuracy = 1e-6;            ///< relative error tolerance of the integrator
  int internal_step_limit = 1000000; ///< internal steps allowed between two output times
  /// Integrator steps allowed in a whole run, settling included (`--max-steps`). The default
  /// is about 70 times the most any shipped model takes on a shipped 5 s shake at the default
  /// accuracy (14 154, lamb5 arc), so only a run that has gone stiff beyond use (e.g. a
  /// contact stiffness of 1e20) reaches it.
  long max_steps = 1000000;
  /// Wall time allowed for one run (s, `--max-wall-time`); a guard against a run that would
  /// never end, not a measurement (outputs never depend on it).
  double max_wall_time_s = 3600.0;
  /// Called from the integrator's steps, at most about once a second of wall time, with the
  /// time reached (s; negative while settling) and the steps so far: a long run's progress
  /// line (`simulate`), on either engine. Outputs never depend on it.
  std::function<void(double time_s, long steps)> progress;
  double progress_interval_s = 1.0;  ///< least wall time between two progress calls (s)
  /// Throws ahtsim::Error naming the bad setting.
  void validate() const;
};

/// Counts a run's integrator steps and its wall time against SolverOptions::max_steps and
/// max_wall_time_s; step() throws ahtsim::Error naming the limit and the time reached.
class RunLimits {
 public:
  explicit RunLimits(const SolverOptions& solver);
  /// One integrator step ended at `time_s` (s; negative while settling).
  void step(double time_s);

 private:
  long max_steps_;
  double max_wall_time_s_;
  long steps_ = 0;
  double start_s_;
  std::function<void(double, long)> progress_;
  double progress_interval_s_;
  double last_progress_s_;
};

/// The largest settling or shaking duration a run accepts (s). An assumption, not a physical
/// limit: about three hours, far beyond any shake or settling of SPEC §11.1, and small enough
/// that a mistyped duration (1e9 s) is refused before any work instead of exhausting memory.
inline constexpr double kMaxRunDuration_s = 1e4;
/// The most output samples a run records (duration / output step): 1e7 rows of every output.
inline constexpr double kMaxOutputSamples = 1e7;

/// What a run does (SPEC §11.1): settle with the base held at its starting pose, then
/// shake from t = 0 to `duration_s`; sample outputs every `output_step_s`; take peaks
/// over [window_start_s, window_end_s] at every integrator step and output time.
struct Protocol {
  double settle_duration_s = 2.0;
  double duration_s = 5.0;
  double output_step_s = 1e-3;
  double window_start_s = 0.0;
  double window_end_s = 5.0;
  /// An external load on the head (the quasi-static experiments, SPEC §9 Eq. 4.8), or none.
  /// Both engines apply it; while settling it is held at its value at t = 0.
  std::shared_ptr<const HeadLoad> head_load;
  void validate() const;
  /// The protocol of SPEC §11.1 for this model: its settling time, 5 s, window [0, 5] s.
  static Protocol for_model(const Model& model, double duration_s = 5.0);
};

class Engine {
 public:
  virtual ~Engine() = default;
  virtual std::string name() const = 0;
  /// Runs one simulation. Numerical failure is reported in RunResult::status, not thrown;
  /// invalid input throws ahtsim::Error.
  virtual RunResult run(const Model& model, const BaseMotion& base, const Protocol& protocol,
                        const SolverOptions& solver) const = 0;
};

/// The engine registered under `name` ("chain", "spatial" or "simbody"); throws
/// ahtsim::Error for unknown names.
std::unique_ptr<Engine> make_engine(const std::string& name);

/// The names an engine option takes (`--engine`, `[solver] engine`): "auto", "chain",
/// "spatial" or "simbody" (choose_engine says what each selects).
const std::vector<std::string>& engine_names();
bool is_engine_name(const std::string& name);
/// The same list as text, for error messages and help: "auto, chain, spatial or simbody".
extern const char* const kEngineNames;

/// An engine chosen for a model and integrator: "auto" takes the chain engine where the
/// model qualifies and the integrator is the implicit one (the chain engine's is CVODE
/// BDF), the spatial chain engine where only that one qualifies (3-D joints of constant
/// axes, engine/chain/spatial_model.h), and Simbody otherwise, saying why in `note`;
/// "chain" names the two chain engines together: the planar one where it takes the model,
/// else the spatial one, and it throws for a model neither does; "spatial" takes the
/// spatial chain engine for any model it qualifies (planar models included: a planar
/// chain is its special case) and throws for one it does not; "simbody" takes any model.
struct EngineChoice {
  std::unique_ptr<Engine> engine;
  std::string note;
};
/// `option` names where the name came from in its errors ("--engine", or a file's
/// "<file>: [solver] engine ="), followed by the name.
EngineChoice choose_engine(const std::string& name, const Model& model, IntegratorKind integrator,
                           const std::string& option = "--engine");
/// The same for a base motion that may leave the sagittal plane (`spatial_base`,
/// BaseMotion::is_spatial): the planar chain engine moves its base in the plane only, so
/// "auto" and "chain" then take the spatial chain engine where the model qualifies for it
/// ("auto": and the integrator is CVODE's), "auto" Simbody otherwise, and "chain" and
/// "spatial" throw for a model the spatial engine does not take.
EngineChoice choose_engine(const std::string& name, const Model& model, IntegratorKind integrator, bool spatial_base,
                           const std::string& option = "--engine");

}  // namespace ahtsim
