#pragma once
// The engine interface: build a simulation from a Model, run it under a prescribed base
// motion and a protocol, and return plain results. Simbody (engine/simbody/) is the
// general engine and the reference; a specialised engine plugs in behind the same call
// without touching models, the CLI or outputs.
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
  /// Throws ahtsim::Error naming the bad setting.
  void validate() const;
};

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

/// The engine registered under `name` ("chain" or "simbody"); throws ahtsim::Error for
/// unknown names.
std::unique_ptr<Engine> make_engine(const std::string& name);

/// An engine chosen for a model and integrator: "auto" takes the chain engine where the
/// model qualifies and the integrator is the implicit one (the chain engine's is CVODE
/// BDF), and Simbody otherwise, saying why in `note`; "chain" throws for a model that does
/// not qualify; "simbody" takes any model.
struct EngineChoice {
  std::unique_ptr<Engine> engine;
  std::string note;
};
EngineChoice choose_engine(const std::string& name, const Model& model, IntegratorKind integrator);

}  // namespace ahtsim
