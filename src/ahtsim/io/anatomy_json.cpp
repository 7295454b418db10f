#include "ahtsim/io/anatomy_json.h"

#include <cmath>
#include <vector>

namespace ahtsim::io {
namespace {

nlohmann::json number(double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v); }

nlohmann::json vec(const Eigen::Vector3d& v) { return {v[0], v[1], v[2]}; }

}  // namespace

nlohmann::json registration_json(const anatomy::RegistrationResult& r, const std::string& moving, const std::string& fixed) {
  nlohmann::json rows = nlohmann::json::array();
  const Eigen::Matrix4d M = r.matrix();
  for (int i = 0; i < 4; ++i) rows.push_back({M(i, 0), M(i, 1), M(i, 2), M(i, 3)});
  const Eigen::Vector3d e = r.xyz_euler_rad();
  return {{"moving", moving},
          {"fixed", fixed},
          {"method", r.method},
          {"converged", r.converged},
          {"reason", r.reason},
          {"iterations", r.iterations},
          {"rms_distance_m", r.rms_distance_m},
          {"rms_plane_distance_m", number(r.rms_plane_distance_m)},
          {"max_distance_m", r.max_distance_m},
          {"acceptable_rms_m", number(r.acceptable_rms_m)},
          {"normal_agreement", number(r.normal_agreement)},
          {"pairs_kept", r.pairs_kept},
          {"pairs_total", r.pairs_total},
          {"convention", "moving vertex x maps to T x = R x + t in fixed coordinates; t = translation_m (applied first), "
                         "R = Rx(e1) Ry(e2) Rz(e3) with e = xyz_euler (body-fixed X-Y-Z, SPEC 1)"},
          {"transform_matrix", rows},
          {"translation_m", vec(r.translation_m())},
          {"xyz_euler_rad", vec(e)},
          {"xyz_euler_deg", vec(e * 180 / M_PI)},
          {"rms_history_m", r.rms_history_m}};
}

nlohmann::json average_shape_json(const anatomy::AverageShape& a) {
  nlohmann::json inputs = nlohmann::json::array();
  for (std::size_t k = 0; k < a.alignments.size(); ++k) {
    const auto& r = a.alignments[k];
    inputs.push_back({{"mesh", a.sources[k]},
                      {"method", r.method},
                      {"converged", r.converged},
                      {"reason", r.reason},
                      {"rms_distance_m", r.rms_distance_m},
                      {"translation_m", vec(r.translation_m())},
                      {"xyz_euler_rad", vec(r.xyz_euler_rad())}});
  }
  return {{"mean_mesh", a.mean.source},
          {"vertices", a.mean.vertex_count()},
          {"triangles", a.mean.triangle_count()},
          {"inputs", inputs},
          {"all_aligned", a.all_aligned()},
          {"spread_definition", "per vertex: RMS distance of its correspondents in the aligned meshes from the mean vertex"},
          {"spread_mean_m", a.mean_spread_m()},
          {"spread_median_m", a.median_spread_m()},
          {"spread_max_m", a.max_spread_m()},
          {"spread_m", std::vector<double>(a.spread_m.data(), a.spread_m.data() + a.spread_m.size())}};
}

}  // namespace ahtsim::io
