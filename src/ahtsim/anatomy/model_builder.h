#pragma once
// From bones to the parts of a model (SPEC §10; thesis §4.1–4.2, §6.1): each bone's ISB frame
// from its landmarks, its mass properties in that frame by the chosen method, and a sagittal
// joint for each consecutive pair (the functional spinal unit). Plain data in, plain data out;
// reading build files and writing model files is io/anatomy_build_file's job.
#include <optional>
#include <string>
#include <vector>

#include "ahtsim/anatomy/anatomical_frame.h"
#include "ahtsim/anatomy/inertia_comparison.h"
#include "ahtsim/anatomy/mass_properties.h"
#include "ahtsim/anatomy/mesh.h"
#include "ahtsim/anatomy/spinal_joint.h"

namespace ahtsim::anatomy {

enum class InertiaMethod {
  kMeshVolume,        ///< exact volume integrals of the closed mesh (mesh_volume_properties.h)
  kPointCloud,        ///< thesis Eqs. 4.1–4.2 on the mesh vertices, scaled by the mass
  kEllipticCylinder,  ///< thesis Eq. 4.4, centred on the bone origin, bone axes
  kCylinder,          ///< solid cylinder along the bone's y, centred on the origin
  kBox,               ///< box centred on the origin, bone axes
};
std::string to_string(InertiaMethod method);
std::optional<InertiaMethod> inertia_method_from_string(const std::string& text);

struct BoneSpec {
  std::string name;
  /// The surface, already placed in the common (in-situ) coordinate system, metres.
  std::optional<TriangleMesh> mesh;
  FrameRule frame_rule = FrameRule::kVertebra;
  Landmarks landmarks;  ///< in the common coordinate system (m)
  InertiaMethod inertia = InertiaMethod::kMeshVolume;
  double density_kg_per_m3 = 0.0;  ///< one of density and mass (mass wins for a mesh volume)
  double mass_kg = 0.0;
  /// Primitive sizes (m): elliptic cylinder (a along x, h along y, b along z), cylinder
  /// (r, length, r), box (x, y, z sides).
  Eigen::Vector3d shape_m = Eigen::Vector3d::Zero();
  bool allow_open_mesh = false;  ///< volume of a mesh with defective edges (approximate)
};

struct BuildOptions {
  /// Project each FSU onto the sagittal plane (t_z = 0, rotation about z only) so that the
  /// model is planar (chain engine); the dropped out-of-plane parts are reported.
  bool sagittal_projection = true;
};

struct BuiltBone {
  std::string name;
  RigidTransform frame = RigidTransform::Identity();  ///< bone frame in the common coordinate system
  MassProperties mass;               ///< in the bone frame, by the chosen method
  std::optional<MethodComparison> comparison;  ///< when the bone has a closed mesh
  Landmarks landmarks_in_bone;       ///< the landmarks in the bone frame
};

struct BuiltJoint {
  std::string name, parent, child;
  FsuTransform fsu;       ///< full 3-D transform of the child frame in the parent frame
  FsuTransform used;      ///< what the joint reproduces (fsu, or its sagittal projection)
  Joint joint;            ///< model joint (one rotation_z coordinate NAME_angle)
};

struct AnatomyBuild {
  std::vector<BuiltBone> bones;
  std::vector<BuiltJoint> joints;  ///< joints[i] joins bones[i] (parent) and bones[i+1]
};

/// Bones listed from the base up; a joint joins each consecutive pair, named parent+child
/// (e.g. "C7C6"). Throws ahtsim::Error naming the bone for bad input.
AnatomyBuild build_anatomy(const std::vector<BoneSpec>& bones, const BuildOptions& options);

/// Mass properties of one bone in the common coordinate system, by its method.
MassProperties bone_mass_properties(const BoneSpec& bone, const RigidTransform& frame);

}  // namespace ahtsim::anatomy
