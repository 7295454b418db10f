#pragma once
// Anatomical (ISB, Wu et al. 2002) frames of bones from landmarks (SPEC §10; thesis §4.1.1,
// §6.1.1). x anterior, y superior, z right; each frame is right-handed and orthonormal.
//
//   vertebra (C2–T2):  y = unit(superior_endplate − inferior_endplate) (exact);
//                      z' = right_superior_articular_process − left_…;  x = unit(y × z');
//                      z = x × y;  origin = midpoint of the endplate centres.
//   atlas (C1, lamb):  y = unit(superior − inferior) (exact); z', x, z as for a vertebra;
//                      origin = the mesh's vertex centroid.
//   atlas_infant (C1): z = unit(right_ − left_superior_articular_process) (exact);
//                      x' = origin − mean(left_, right_posterior_arch_tip);
//                      y = unit(z × x');  x = y × z;  origin = the mesh's vertex centroid.
//   skull (lamb):      z = unit(right_ − left_occipital_condyle) (exact);
//                      x' = nose_tip − condyle midpoint;  y = unit(z × x');  x = y × z;
//                      origin = condyle midpoint.
//   skull_infant:      as skull, with x' = mean(left_, right_orbitale) − mean(left_, right_porion)
//                      (anterior, in the Frankfort plane; x is its part normal to z).
// The axis marked exact is the one the definition fixes; the others are made orthogonal to it
// (the landmarks of a real bone are never exactly perpendicular).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ahtsim/anatomy/rigid_transform.h"

namespace ahtsim::anatomy {

enum class FrameRule { kVertebra, kAtlas, kAtlasInfant, kSkull, kSkullInfant };

std::string to_string(FrameRule rule);
std::optional<FrameRule> frame_rule_from_string(const std::string& text);
/// The landmark names a rule needs.
std::vector<std::string> required_landmarks(FrameRule rule);
/// Whether the rule's origin is the mesh's vertex centroid (C1).
bool needs_mesh_centroid(FrameRule rule);

/// Named landmark positions (m) in one coordinate system.
using Landmarks = std::map<std::string, Eigen::Vector3d>;

/// The bone's frame in the landmarks' coordinate system. `bone` names the bone in errors;
/// `mesh_centroid_m` is needed by the C1 rules. Throws ahtsim::Error for a missing landmark or
/// degenerate (coincident or parallel) landmarks.
RigidTransform anatomical_frame(FrameRule rule, const Landmarks& landmarks, const std::string& bone,
                                const std::optional<Eigen::Vector3d>& mesh_centroid_m = std::nullopt);

}  // namespace ahtsim::anatomy
