#include "ahtsim/engine/engine.h"

#include <cmath>

#include "ahtsim/engine/chain/chain_engine.h"
#include "ahtsim/engine/chain/chain_model.h"
#include "ahtsim/engine/simbody/simbody_engine.h"
#include "ahtsim/error.h"

namespace ahtsim {

std::string to_string(IntegratorKind kind) {
  return kind == IntegratorKind::kCpodes ? "cpodes" : "rkm";
}

void SolverOptions::validate() const {
  if (!(accuracy > 0 && accuracy < 1))
    throw Error("accuracy = " + std::to_string(accuracy) + ": must lie in (0, 1)");
  if (internal_step_limit <= 0)
    throw Error("internal_step_limit = " + std::to_string(internal_step_limit) + ": must be positive");
}

void Protocol::validate() const {
  auto bad = [](const std::string& what, double v, const std::string& why) {
    throw Error(what + " = " + std::to_string(v) + ": " + why);
  };
  if (!(settle_duration_s >= 0) || !std::isfinite(settle_duration_s)) bad("settle_duration_s", settle_duration_s, "must be zero or positive");
  if (!(duration_s > 0) || !std::isfinite(duration_s)) bad("duration_s", duration_s, "must be positive");
  if (!(output_step_s > 0) || output_step_s > duration_s) bad("output_step_s", output_step_s, "must be positive and at most the duration");
  if (!(window_start_s >= 0) || window_start_s >= window_end_s) bad("window_start_s", window_start_s, "must be ≥ 0 and before window_end_s");
  if (window_end_s > duration_s + 1e-12) bad("window_end_s", window_end_s, "must not exceed the duration");
  if (head_load) head_load->validate();
}

Protocol Protocol::for_model(const Model& model, double duration_s) {
  Protocol p;
  p.settle_duration_s = model.initial_state.settle_duration_s;
  p.duration_s = duration_s;
  p.window_end_s = duration_s;
  return p;
}

std::unique_ptr<Engine> make_engine(const std::string& name) {
  if (name == "simbody") return std::make_unique<SimbodyEngine>();
  if (name == "chain") return std::make_unique<ChainEngine>();
  throw Error("engine \"" + name + "\" is unknown (engines: auto, chain, simbody)");
}

EngineChoice choose_engine(const std::string& name, const Model& model, IntegratorKind integrator) {
  if (name != "auto") {
    auto engine = make_engine(name);
    if (name == "chain")
      if (auto why = chain::chain_disqualification(model))
        throw Error("--engine chain: model '" + model.name + "' does not qualify: " + *why + " (use --engine simbody or auto)");
    return {std::move(engine), name + " (requested)"};
  }
  if (auto why = chain::chain_disqualification(model))
    return {make_engine("simbody"), "auto: simbody, because the chain engine cannot take this model: " + *why};
  if (integrator != IntegratorKind::kCpodes)
    return {make_engine("simbody"), "auto: simbody, because " + to_string(integrator) + " is one of Simbody's integrators"};
  return {make_engine("chain"), "auto: chain (the model is a planar chain on a prescribed base)"};
}

}  // namespace ahtsim
