#pragma once
// The sagittal-chain engine: the planar chain dynamics of chain_dynamics.h integrated by
// SUNDIALS CVODE (BDF, Newton, dense), for models that qualify (chain_model.h). Same force
// laws, outputs and protocol as the Simbody engine, which is its reference in the tests.
#include "ahtsim/engine/engine.h"
#include "ahtsim/motion/arm_drive.h"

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
  /// The torque-driven shaker coupled to the infant (SPEC §14.1; motion/arm_drive.h), as
  /// SimbodyEngine::run_arm_driven does it: the arm held at its neutral pose while the infant
  /// settles, the static solve's τ^static, the pins released with the profile's initial
  /// rates, the torques (clamped to the limits) and range-of-motion limits driving the
  /// fixed-base chain of arm + infant (chain_model.h), with the same outputs (the arm's
  /// angle, rate and torque columns, RunResult::arm_drive). Throws ahtsim::Error when the
  /// model does not qualify or the drive cannot run (check_arm_drive).
  RunResult run_arm_driven(const Model& model, const ArmDrive& arm, const Protocol& protocol,
                           const SolverOptions& solver) const;

 private:
  bool screen_step_ends_;
};

}  // namespace ahtsim
