#pragma once
// The sagittal-chain engine: the planar chain dynamics of chain_dynamics.h integrated by
// SUNDIALS CVODE (BDF, Newton, dense), for models that qualify (chain_model.h). Same force
// laws, outputs and protocol as the Simbody engine, which is its reference in the tests.
#include "ahtsim/engine/engine.h"

namespace ahtsim {

class ChainEngine final : public Engine {
 public:
  /// `screen_step_ends`: evaluate the full forward dynamics at an integrator step end only
  /// when that instant could set a peak (see chain_engine.cpp); false evaluates every step
  /// end. Both give the same peaks, contact events and time series (tested).
  explicit ChainEngine(bool screen_step_ends = true) : screen_step_ends_(screen_step_ends) {}
  std::string name() const override { return "chain"; }
  /// Throws ahtsim::Error when the model does not qualify (see chain_disqualification()).
  RunResult run(const Model& model, const BaseMotion& base, const Protocol& protocol,
                const SolverOptions& solver) const override;

 private:
  bool screen_step_ends_;
};

}  // namespace ahtsim
