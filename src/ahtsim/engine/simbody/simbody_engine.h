#pragma once
// The general engine: builds a Simbody multibody system from a Model (the engine under
// OpenSim) and integrates it with CPodes (default) or Runge–Kutta–Merson.
//   - the base body moves on a Planar mobilizer (rotation about ground z, then x and y
//     translation) prescribed at position level from the BaseMotion (SPEC §2, §5);
//   - a joint with one rotation_z coordinate is a Pin; any other joint is a FunctionBased
//     mobilizer (translations then X-Y-Z body-fixed rotations, as OpenSim's CustomJoint);
//   - passive joint laws are one Force::Custom adding mobility torques (SPEC §3);
//   - each contact pair is its own ContactSet with Simbody's HuntCrossleyForce, so surfaces
//     touch only within declared pairs (SPEC §4);
//   - gravity is Force::Gravity.
#include "ahtsim/engine/engine.h"
#include "ahtsim/motion/arm_drive.h"

namespace ahtsim {

class SimbodyEngine final : public Engine {
 public:
  std::string name() const override { return "simbody"; }
  RunResult run(const Model& model, const BaseMotion& base, const Protocol& protocol,
                const SolverOptions& solver) const override;
  /// The torque-driven shaker coupled to the infant (SPEC §14.1; motion/arm_drive.h). The
  /// arm is held at its neutral pose while the infant settles (as a prescribed run holds the
  /// base at its starting pose); the static solve then takes τ^static as the torques that
  /// hold the settled system still (the locked pins' reaction), the pins are released with
  /// the profile's initial rates, and the torques drive the shake. The series gains per
  /// joint the arm's angle, rate and applied torque (per arm); RunResult::arm_drive says
  /// what the arm did.
  RunResult run_arm_driven(const Model& model, const ArmDrive& arm, const Protocol& protocol,
                           const SolverOptions& solver) const;
};

}  // namespace ahtsim
