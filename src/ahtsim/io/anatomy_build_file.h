#pragma once
// ahtsim anatomy build files (format `ahtsim-anatomy-build/1`, docs/anatomy-build-format.md):
// a model file whose bones come from meshes and landmarks instead of numbers (SPEC §10).
//
//   format = "ahtsim-anatomy-build/1"
//   name = "adult-C3-C7"
//   base_body = "C7"                    # the first bone, prescribed
//   head_body = "C3"
//   sagittal_projection = true          # planar joints (default)
//   [[bones]]                           # from the base up; a joint joins each consecutive pair
//   name = "C7"
//   mesh = "../meshes/cerv7.obj"        # relative to this file; .obj or .vtp
//   mesh_scale = 1.0                    # mesh units → m
//   placement = { position_m = [0, 0, 0], orientation_rad = [0, 0, 0] }  # mesh → common frame
//   frame = "vertebra"                  # vertebra | atlas | atlas_infant | skull | skull_infant
//   inertia = "mesh_volume"             # mesh_volume | point_cloud | elliptic_cylinder | cylinder | box
//   density_kg_per_m3 = { value = 1400, source = "[assumption] …" }   # or mass_kg
//   [bones.landmarks]                   # named points: mesh vertices (0-based) or coordinates
//   superior_endplate = { vertices = [12, 40, 41] }     # mean of these vertices
//   inferior_endplate = [0.001, 0.002, 0.0]             # mesh units, before placement
//   [scaling]                           # optional subject scaling (axial_scaling.h)
//   equal_stretch = true
//   [scaling.measured.C7]               # metres, any one coordinate system
//   superior_endplate = [ … ]
//   # parameters, laws, surfaces, pairs, imus, markers, initial_state, extra bodies and joints:
//   # exactly as in model files (docs/model-format.md); joint J's coordinate is "J_angle".
#include <optional>
#include <string>
#include <vector>

#include "ahtsim/anatomy/axial_scaling.h"
#include "ahtsim/anatomy/model_builder.h"
#include "ahtsim/model/model.h"

namespace ahtsim::io {

struct BoneInput {
  anatomy::BoneSpec spec;
  std::string mesh_path;  ///< as resolved (empty: no mesh)
  std::string landmark_source;  ///< how the landmarks were given (vertex indices or points)
  std::string mass_source;      ///< the density's or mass's own source annotation
};

/// A build file's bones and options, meshes loaded (for `anatomy frames` and `anatomy build`).
struct AnatomyBuildInput {
  std::string origin;
  std::vector<BoneInput> bones;
  anatomy::BuildOptions options;
  std::optional<anatomy::ScalingInput> scaling;
};

AnatomyBuildInput read_anatomy_build_input(const std::string& path);

struct AnatomyBuildResult {
  Model model;
  anatomy::AnatomyBuild build;
  std::optional<anatomy::ScalingResult> scaling;
};

/// Reads, builds, scales and assembles the model (validated like any model file).
AnatomyBuildResult build_model_from_file(const std::string& path);

}  // namespace ahtsim::io
