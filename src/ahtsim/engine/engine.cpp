#include "ahtsim/engine/engine.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "ahtsim/engine/chain/chain_engine.h"
#include "ahtsim/engine/chain/chain_model.h"
#include "ahtsim/engine/chain/spatial_engine.h"
#include "ahtsim/engine/chain/spatial_model.h"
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
  if (max_steps <= 0) throw Error(fmt::format("max_steps (--max-steps) = {}: must be positive", max_steps));
  if (!(max_wall_time_s > 0) || !std::isfinite(max_wall_time_s))
    throw Error(fmt::format("max_wall_time_s (--max-wall-time) = {}: must be a positive number of seconds", max_wall_time_s));
}

namespace {
double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

RunLimits::RunLimits(const SolverOptions& solver)
    : max_steps_(solver.max_steps), max_wall_time_s_(solver.max_wall_time_s), start_s_(now_s()),
      progress_(solver.progress), progress_interval_s_(solver.progress_interval_s), last_progress_s_(start_s_) {}

void RunLimits::step(double time_s) {
  ++steps_;
  if (steps_ > max_steps_)
    throw Error(fmt::format("the run took {} integrator steps (the limit, --max-steps) and reached only t = {:.6g} s; "
                            "the model has become too stiff to integrate (check stiffnesses, masses and durations) "
                            "or the run needs a larger --max-steps",
                            max_steps_, time_s));
  if ((steps_ & 63) != 0) return;
  const double wall_s = now_s();
  if (wall_s - start_s_ > max_wall_time_s_)
    throw Error(fmt::format("the run exceeded its wall-time limit of {} s (--max-wall-time) after {} integrator steps "
                            "and reached only t = {:.6g} s",
                            max_wall_time_s_, steps_, time_s));
  if (progress_ && wall_s - last_progress_s_ >= progress_interval_s_) {
    last_progress_s_ = wall_s;
    progress_(time_s, steps_);
  }
}

void Protocol::validate() const {
  auto bad = [](const std::string& what, double v, const std::string& why) {
    throw Error(fmt::format("{} = {:g}: {}", what, v, why));
  };
  const std::string bound = fmt::format("at most {:g} s", kMaxRunDuration_s);
  if (!(settle_duration_s >= 0) || !(settle_duration_s <= kMaxRunDuration_s))
    bad("settle_duration_s (the model's initial_state.settle_duration_s)", settle_duration_s, "must be zero or positive and " + bound);
  if (!(duration_s > 0) || !(duration_s <= kMaxRunDuration_s)) bad("duration_s (shaking time)", duration_s, "must be positive and " + bound);
  if (!(output_step_s > 0) || output_step_s > duration_s) bad("output_step_s", output_step_s, "must be positive and at most the duration");
  if (duration_s / output_step_s > kMaxOutputSamples)
    throw Error(fmt::format("duration_s / output_step_s = {:g} / {:g} = {:g} output samples: at most {:g} (lengthen --output-step "
                            "or shorten --duration)",
                            duration_s, output_step_s, duration_s / output_step_s, kMaxOutputSamples));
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

const std::vector<std::string>& engine_names() {
  static const std::vector<std::string> names = {"auto", "chain", "spatial", "simbody"};
  return names;
}

const char* const kEngineNames = "auto, chain, spatial or simbody";  // engine_names() as text

bool is_engine_name(const std::string& name) {
  const std::vector<std::string>& names = engine_names();
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::unique_ptr<Engine> make_engine(const std::string& name) {
  if (name == "simbody") return std::make_unique<SimbodyEngine>();
  if (name == "chain") return std::make_unique<ChainEngine>();
  if (name == "spatial") return std::make_unique<SpatialChainEngine>();
  throw Error("engine \"" + name + "\" is unknown (engines: " + kEngineNames + ")");
}

EngineChoice choose_engine(const std::string& name, const Model& model, IntegratorKind integrator, const std::string& option) {
  if (name != "auto") {
    auto engine = make_engine(name);
    if (name == "chain")
      if (auto why = chain::chain_disqualification(model)) {
        // The chain engine in 3-D: the spatial one takes what the planar one refuses.
        if (!chain::spatial_disqualification(model))
          return {make_engine("spatial"), "chain (requested): the spatial chain engine, because the planar one cannot take "
                                          "this model: " + *why};
        throw Error(option + " chain: model '" + model.name + "' does not qualify: " + *why + " (simbody or auto take it)");
      }
    if (name == "spatial")
      if (auto why = chain::spatial_disqualification(model))
        throw Error(option + " spatial: model '" + model.name + "' does not qualify: " + *why + " (simbody or auto take it)");
    return {std::move(engine), name + " (requested)"};
  }
  const auto planar_why = chain::chain_disqualification(model);
  const auto spatial_why = planar_why ? chain::spatial_disqualification(model) : std::nullopt;
  if (planar_why && spatial_why)
    return {make_engine("simbody"), "auto: simbody, because the chain engine cannot take this model: " + *planar_why +
                                        "; nor the spatial chain engine: " + *spatial_why};
  if (integrator != IntegratorKind::kCpodes)
    return {make_engine("simbody"), "auto: simbody, because " + to_string(integrator) + " is one of Simbody's integrators"};
  if (planar_why)
    return {make_engine("spatial"), "auto: spatial (a chain on a prescribed base with joints the planar chain engine does not "
                                    "take: " + *planar_why + ")"};
  return {make_engine("chain"), "auto: chain (the model is a planar chain on a prescribed base)"};
}

EngineChoice choose_engine(const std::string& name, const Model& model, IntegratorKind integrator, bool spatial_base,
                           const std::string& option) {
  if (!spatial_base || name == "simbody") return choose_engine(name, model, integrator, option);
  // The planar chain engine moves its base in the sagittal plane only; the spatial chain
  // engine prescribes the full spatial pose (chain/spatial_dynamics.h spatial_base_state).
  const std::string leaves = "the base motion leaves the sagittal plane (an off-axis shake or a spatial torso pose)";
  const auto why = chain::spatial_disqualification(model);
  if (name == "auto") {
    if (why)
      return {make_engine("simbody"), "auto: simbody, because " + leaves + ", which the planar chain engine does not take, "
                                      "and the spatial chain engine cannot take this model: " + *why};
    if (integrator != IntegratorKind::kCpodes)
      return {make_engine("simbody"), "auto: simbody, because " + to_string(integrator) + " is one of Simbody's integrators"};
    return {make_engine("spatial"), "auto: spatial, because " + leaves + ", which the planar chain engine does not take"};
  }
  if (name != "chain" && name != "spatial") return choose_engine(name, model, integrator, option);  // unknown: its error
  if (why)
    throw Error(option + " " + name + ": " + leaves + ", which of the chain engines only the spatial one takes, and model '" +
                model.name + "' does not qualify for it: " + *why + " (simbody or auto take it)");
  if (name == "chain")
    return {make_engine("spatial"), "chain (requested): the spatial chain engine, because " + leaves +
                                        ", which the planar one does not take"};
  return {make_engine("spatial"), "spatial (requested)"};
}

}  // namespace ahtsim
