#include "ahtsim/anatomy/model_builder.h"

#include <Eigen/Geometry>

#include "ahtsim/anatomy/mesh_volume_properties.h"
#include "ahtsim/anatomy/name_table.h"
#include "ahtsim/anatomy/point_cloud_inertia.h"
#include "ahtsim/anatomy/solid_shapes.h"
#include "ahtsim/error.h"

namespace ahtsim::anatomy {
namespace {

const NameTable<InertiaMethod>& method_names() {
  static const NameTable<InertiaMethod> names{
      {InertiaMethod::kMeshVolume, "mesh_volume"},
      {InertiaMethod::kPointCloud, "point_cloud"},
      {InertiaMethod::kEllipticCylinder, "elliptic_cylinder"},
      {InertiaMethod::kCylinder, "cylinder"},
      {InertiaMethod::kBox, "box"}};
  return names;
}

bool uses_mesh(InertiaMethod m) {
  return m == InertiaMethod::kMeshVolume || m == InertiaMethod::kPointCloud;
}

const TriangleMesh& mesh_of(const BoneSpec& b) {
  if (!b.mesh)
    throw Error("bone '" + b.name + "': inertia method " + to_string(b.inertia) + " needs a mesh");
  return *b.mesh;
}

/// Exact volume properties at the bone's density, or rescaled to its given mass.
MassProperties volume_properties(const BoneSpec& b) {
  if (!(b.density_kg_per_m3 > 0) && !(b.mass_kg > 0))
    throw Error("bone '" + b.name + "': give mass_kg or density_kg_per_m3");
  return compare_inertia_methods(mesh_of(b), b.density_kg_per_m3, b.mass_kg, b.allow_open_mesh).volume;
}

MassProperties primitive(const BoneSpec& b, const RigidTransform& frame) {
  const MassSpec spec{b.mass_kg > 0 ? 0.0 : b.density_kg_per_m3, b.mass_kg};
  MassProperties local;
  try {
    switch (b.inertia) {
      case InertiaMethod::kEllipticCylinder:
        local = elliptic_cylinder(b.shape_m.x(), b.shape_m.z(), b.shape_m.y(), spec);
        break;
      case InertiaMethod::kCylinder: local = solid_cylinder(b.shape_m.x(), b.shape_m.y(), spec); break;
      default: local = box(b.shape_m, spec); break;
    }
  } catch (const Error& e) {
    throw Error("bone '" + b.name + "': " + e.what());
  }
  // Centred on the bone origin with the bone's axes; expressed in the common system.
  MassProperties common = local;
  common.com_m = frame.translation();
  common.inertia_kgm2 = frame.linear() * local.inertia_kgm2 * frame.linear().transpose();
  common.source = local.source + ", centred on the bone origin along the bone axes";
  return common;
}

std::optional<Eigen::Vector3d> centroid_of(const BoneSpec& b) {
  if (!b.mesh || b.mesh->vertex_count() == 0) return std::nullopt;
  return Eigen::Vector3d(b.mesh->vertices_m.rowwise().mean());
}

MassProperties in_bone(const MassProperties& p, const RigidTransform& frame) {
  return expressed_in_frame(p, frame.linear(), frame.translation());
}

}  // namespace

std::string to_string(InertiaMethod method) {
  return name_in(method_names(), method);
}

std::optional<InertiaMethod> inertia_method_from_string(const std::string& text) {
  return value_named(method_names(), text);
}

MassProperties bone_mass_properties(const BoneSpec& b, const RigidTransform& frame) {
  switch (b.inertia) {
    case InertiaMethod::kMeshVolume: return volume_properties(b);
    case InertiaMethod::kPointCloud: {
      const double mass = b.mass_kg > 0 ? b.mass_kg : volume_properties(b).mass_kg;
      MassProperties p = point_cloud_mass_properties(mesh_of(b).vertices_m, mass, mesh_of(b).source);
      if (!(b.mass_kg > 0)) p.source += "; mass from the mesh volume at " + std::to_string(b.density_kg_per_m3) + " kg/m³";
      return p;
    }
    default: return primitive(b, frame);
  }
}

AnatomyBuild build_anatomy(const std::vector<BoneSpec>& bones, const BuildOptions& options) {
  if (bones.size() < 2) throw Error("an anatomy build needs at least two bones (one joint)");
  AnatomyBuild out;
  for (const BoneSpec& b : bones) {
    BuiltBone bb;
    bb.name = b.name;
    bb.frame = anatomical_frame(b.frame_rule, b.landmarks, b.name, centroid_of(b));
    bb.mass = in_bone(bone_mass_properties(b, bb.frame), bb.frame);
    for (const auto& [name, x] : b.landmarks) bb.landmarks_in_bone[name] = bb.frame.inverse() * x;
    if (b.mesh && (b.allow_open_mesh || check_closure(*b.mesh).defective_edges == 0) &&
        (b.mass_kg > 0 || b.density_kg_per_m3 > 0))
      bb.comparison = expressed_in_frame(
          compare_inertia_methods(*b.mesh, b.density_kg_per_m3, b.mass_kg, b.allow_open_mesh),
          bb.frame.linear(), bb.frame.translation());
    if (!uses_mesh(b.inertia) && b.mesh) bb.mass.source += " (mesh used for the frame only)";
    out.bones.push_back(std::move(bb));
  }
  for (size_t i = 0; i + 1 < out.bones.size(); ++i) {
    const BuiltBone& p = out.bones[i];
    const BuiltBone& c = out.bones[i + 1];
    BuiltJoint j;
    j.name = p.name + c.name;
    j.parent = p.name;
    j.child = c.name;
    j.fsu = functional_spinal_unit(p.frame, c.frame);
    j.used = options.sagittal_projection ? sagittal_projection(j.fsu) : j.fsu;
    j.joint = sagittal_joint(j.name, j.parent, j.child, j.used);
    out.joints.push_back(std::move(j));
  }
  return out;
}

}  // namespace ahtsim::anatomy
