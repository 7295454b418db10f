#include "ahtsim/anatomy/axial_scaling.h"

#include <cmath>

#include <Eigen/QR>

#include "ahtsim/error.h"

namespace ahtsim::anatomy {
namespace {

struct Row {
  std::string bone, landmark;
  Eigen::Vector3d model_m, measured_m;
  size_t bone_index;
};

/// Neutral-pose pose of every bone in the base frame (bones[0]), from the joints' transforms.
std::vector<RigidTransform> poses_in_base(const AnatomyBuild& build) {
  std::vector<RigidTransform> pose(build.bones.size(), RigidTransform::Identity());
  for (size_t i = 0; i < build.joints.size(); ++i)
    pose[i + 1] = pose[i] * build.joints[i].used.child_in_parent;
  return pose;
}

}  // namespace

ScalingResult fit_axial_stretch(AnatomyBuild& build, FrameRule base_rule, const ScalingInput& in) {
  const std::string& base = build.bones.at(0).name;
  const auto base_measured = in.measured.find(base);
  if (base_measured == in.measured.end())
    throw Error("scaling: no measured landmarks of the base bone '" + base +
                "' (they define the subject's base frame)");
  const RigidTransform subject_base =
      anatomical_frame(base_rule, base_measured->second, base + " (measured)");
  const std::vector<RigidTransform> pose = poses_in_base(build);
  std::vector<Row> rows;
  for (size_t b = 1; b < build.bones.size(); ++b) {
    const auto m = in.measured.find(build.bones[b].name);
    if (m == in.measured.end()) continue;
    for (const auto& [name, x] : m->second) {
      const auto l = build.bones[b].landmarks_in_bone.find(name);
      if (l == build.bones[b].landmarks_in_bone.end())
        throw Error("scaling: measured landmark '" + name + "' of bone '" + build.bones[b].name +
                    "' is not a landmark of the model's bone");
      rows.push_back({build.bones[b].name, name, pose[b] * l->second,
                      subject_base.inverse() * x, b});
    }
  }
  if (rows.empty()) throw Error("scaling: no measured landmarks on any bone above the base '" + base + "'");
  const size_t nj = build.joints.size();
  if (!in.equal_stretch)  // each joint's stretch is pinned by its own child's landmarks
    for (size_t b = 1; b < build.bones.size(); ++b)
      if (!in.measured.count(build.bones[b].name))
        throw Error("scaling: per-joint stretches need measured landmarks on every moving bone; '" +
                    build.bones[b].name + "' has none (or use equal_stretch = true)");
  const int unknowns = in.equal_stretch ? 1 : static_cast<int>(nj);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(3 * rows.size(), unknowns);
  Eigen::VectorXd r(3 * rows.size());
  for (size_t k = 0; k < rows.size(); ++k) {
    for (size_t j = 0; j < rows[k].bone_index; ++j) {  // joints below the landmark's bone
      const Eigen::Vector3d u = pose[j].linear().col(1);  // joint j's axis: its parent's y
      A.block<3, 1>(3 * k, in.equal_stretch ? 0 : static_cast<int>(j)) += u;
    }
    r.segment<3>(3 * k) = rows[k].measured_m - rows[k].model_m;
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  if (qr.rank() < unknowns)
    throw Error("scaling: per-joint stretches are not determined by the measured landmarks (rank " +
                std::to_string(qr.rank()) + " of " + std::to_string(unknowns) +
                "); measure every moving bone or use equal_stretch = true");
  const Eigen::VectorXd s = qr.solve(r);
  ScalingResult out;
  out.stretch_m.assign(nj, 0.0);
  for (size_t j = 0; j < nj; ++j) out.stretch_m[j] = in.equal_stretch ? s[0] : s[static_cast<int>(j)];
  const Eigen::VectorXd after = r - A * s;
  for (size_t k = 0; k < rows.size(); ++k)
    out.residuals.push_back({rows[k].bone, rows[k].landmark, r.segment<3>(3 * k).norm(),
                             after.segment<3>(3 * k).norm()});
  out.rms_before_m = std::sqrt(r.squaredNorm() / rows.size());
  out.rms_after_m = std::sqrt(after.squaredNorm() / rows.size());
  for (size_t j = 0; j < nj; ++j) {  // lock the stretch into the joints
    stretch_axially(build.joints[j].joint, out.stretch_m[j]);
    BuiltJoint& bj = build.joints[j];
    bj.used.child_in_parent.translation() += out.stretch_m[j] * Eigen::Vector3d::UnitY();
    bj.used.translation_m = bj.used.child_in_parent.translation();
    bj.used.joint_centre_in_parent_m = 0.5 * bj.used.translation_m;
  }
  return out;
}

}  // namespace ahtsim::anatomy
