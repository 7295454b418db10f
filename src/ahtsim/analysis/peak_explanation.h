#pragma once
// What explains a peak: the contact pairs carrying force at that instant and the joint
// rotated furthest relative to its low-load range of motion (|T| = 0.1 N·m, SPEC §3.2),
// i.e. the joint whose stiffening limits the motion.
#include <optional>
#include <string>
#include <vector>

#include "ahtsim/engine/run_result.h"
#include "ahtsim/model/model.h"

namespace ahtsim::analysis {

struct PeakExplanation {
  double head_angle_rel_torso_rad = 0.0;
  std::vector<std::pair<std::string, double>> contacts_N;  ///< pairs in contact, with force
  std::string limiting_joint;            ///< the coordinate furthest into its stiff range
  double limiting_joint_angle_rad = 0.0;
  double limiting_joint_low_load_rom_rad = 0.0;  ///< in the direction it is rotated
};

PeakExplanation explain_peak(const Model& model, const PeakContext& context);

/// One line: "chest contact 'flexion' 1024 N; head -54.2° from neutral; T2T1_angle -16.7° (2.0× its 0.1 N·m range)".
std::string describe(const PeakExplanation& e);

}  // namespace ahtsim::analysis
