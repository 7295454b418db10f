// `ahtsim anatomy register MOVING FIXED`: rigid registration of one bone mesh onto another
// (ICP point-to-point or point-to-plane, or Kabsch for meshes with the same vertex order).
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "ahtsim/anatomy/mesh_geometry.h"
#include "ahtsim/anatomy/registration.h"
#include "ahtsim/cli/anatomy_commands.h"
#include "ahtsim/error.h"
#include "ahtsim/io/anatomy_json.h"
#include "ahtsim/io/atomic_file.h"
#include "ahtsim/io/mesh_file.h"

namespace ahtsim::cli {
namespace {

constexpr double kDeg = 180.0 / M_PI;

struct RegisterOptions {
  std::string moving, fixed;
  std::string method = "point";
  std::vector<double> init;  // tx ty tz (m) rx ry rz (deg)
  bool init_centroids = false;
  double scale = 1.0;
  anatomy::IcpOptions icp;
  std::string out_json, out_mesh;
};

void print_summary(const anatomy::RegistrationResult& r) {
  const Eigen::Vector3d t = r.translation_m(), e = r.xyz_euler_rad() * kDeg;
  std::cout << fmt::format("{}: {}{}\n", r.method, r.converged ? "converged" : "NOT CONVERGED", r.reason.empty() ? "" : " — " + r.reason);
  if (r.iterations > 0) std::cout << fmt::format("  iterations           {}\n", r.iterations);
  std::cout << fmt::format("  RMS pair distance    {:.6g} mm  (max {:.6g} mm; {} of {} pairs kept)\n", 1e3 * r.rms_distance_m,
                           1e3 * r.max_distance_m, r.pairs_kept, r.pairs_total);
  if (!std::isnan(r.rms_plane_distance_m)) std::cout << fmt::format("  RMS plane distance   {:.6g} mm\n", 1e3 * r.rms_plane_distance_m);
  if (!std::isnan(r.acceptable_rms_m)) std::cout << fmt::format("  acceptable RMS       {:.6g} mm\n", 1e3 * r.acceptable_rms_m);
  if (!std::isnan(r.normal_agreement)) std::cout << fmt::format("  normal agreement     {:.4f} (mean cosine)\n", r.normal_agreement);
  std::cout << fmt::format("  translation (m)      {:+.9f} {:+.9f} {:+.9f}\n", t[0], t[1], t[2]);
  std::cout << fmt::format("  XYZ Euler (deg)      {:+.6f} {:+.6f} {:+.6f}   (body-fixed 1-2-3, SPEC 1)\n", e[0], e[1], e[2]);
  std::cout << "  transform (moving -> fixed):\n";
  const Eigen::Matrix4d M = r.matrix();
  for (int i = 0; i < 4; ++i) std::cout << fmt::format("    {:+.9f} {:+.9f} {:+.9f} {:+.9f}\n", M(i, 0), M(i, 1), M(i, 2), M(i, 3));
}

void run(const RegisterOptions& o) {
  const anatomy::TriangleMesh moving = io::read_mesh(o.moving, o.scale);
  const anatomy::TriangleMesh fixed = io::read_mesh(o.fixed, o.scale);
  anatomy::RegistrationResult r;
  if (o.method == "kabsch") {
    r = anatomy::register_known_correspondences(moving.vertices_m, fixed.vertices_m);
  } else {
    anatomy::IcpOptions icp = o.icp;
    icp.metric = o.method == "plane" ? anatomy::IcpMetric::kPointToPlane : anatomy::IcpMetric::kPointToPoint;
    if (!o.init.empty())
      icp.initial_guess = anatomy::placement_from_translation_euler({o.init[0], o.init[1], o.init[2]},
                                                                    Eigen::Vector3d(o.init[3], o.init[4], o.init[5]) / kDeg);
    if (o.init_centroids)
      icp.initial_guess = Eigen::Translation3d(fixed.vertices_m.rowwise().mean() - moving.vertices_m.rowwise().mean()) * icp.initial_guess;
    r = anatomy::register_icp(moving, fixed, icp);
  }
  print_summary(r);
  if (!o.out_json.empty()) {
    io::write_file_atomically(o.out_json, io::registration_json(r, moving.source, fixed.source).dump(2) + "\n");
    std::cout << "wrote " << o.out_json << "\n";
  }
  if (!o.out_mesh.empty()) {
    anatomy::TriangleMesh moved = anatomy::transformed(moving, r.transform);
    moved.source = moving.source + " registered onto " + fixed.source;
    io::write_mesh(o.out_mesh, moved);
    std::cout << "wrote " << o.out_mesh << "\n";
  }
  if (!r.converged) throw CLI::RuntimeError(1);
}

}  // namespace

void add_anatomy_register(CLI::App& anatomy) {
  auto o = std::make_shared<RegisterOptions>();
  CLI::App* c = anatomy.add_subcommand("register", "Rigidly register a MOVING bone mesh onto a FIXED one (ICP or Kabsch)");
  c->footer(
      "Example:\n"
      "  ahtsim anatomy register cerv3.vtp cerv3sm.vtp --method plane --out-json c3.json\n"
      "Meshes: .vtp (VTK PolyData, ASCII/binary/appended, zlib) or .obj, coordinates x --scale = metres.\n"
      "Result: the placement T of MOVING in FIXED's coordinates (x -> R x + t), as a 4x4 matrix and as\n"
      "3 translations + body-fixed X-Y-Z Euler angles (SPEC 1). Exit code 1 when ICP did not converge\n"
      "(out of iterations, or stuck in a local minimum: RMS above --acceptable-rms or flipped normals).");
  c->add_option("moving", o->moving, "Mesh to move (.vtp or .obj)")->required()->check(CLI::ExistingFile);
  c->add_option("fixed", o->fixed, "Mesh to register onto (.vtp or .obj)")->required()->check(CLI::ExistingFile);
  c->add_option("--method", o->method, "point (ICP point-to-point), plane (ICP point-to-plane) or kabsch (same vertex order)")
      ->check(CLI::IsMember({"point", "plane", "kabsch"}))
      ->capture_default_str();
  c->add_option("--init", o->init, "Initial guess TX TY TZ RX RY RZ: translations (m) and body-fixed XYZ Euler angles (deg)")
      ->expected(6);
  c->add_flag("--init-centroids", o->init_centroids, "Start with the centroids aligned (after --init, if given)");
  c->add_option("--scale", o->scale, "Unit scale of both files to metres (0.001 for mm)")->check(CLI::PositiveNumber)->capture_default_str();
  c->add_option("--keep-fraction", o->icp.keep_fraction, "Trimmed ICP: fraction of closest pairs kept, (0, 1]")
      ->check(CLI::Range(1e-9, 1.0))
      ->capture_default_str();
  c->add_option("--max-distance", o->icp.max_pair_distance_m, "Reject pairs farther apart than this (m)")->check(CLI::PositiveNumber);
  c->add_option("--max-iterations", o->icp.max_iterations, "ICP iteration limit")->check(CLI::PositiveNumber)->capture_default_str();
  c->add_option("--tolerance", o->icp.step_tolerance_m, "Stop when an increment moves no vertex more than this (m)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  c->add_option("--acceptable-rms", o->icp.acceptable_rms_m,
                "Converged only if the final RMS pair distance is at most this (m); default 1 % of FIXED's bounding-box diagonal")
      ->check(CLI::PositiveNumber);
  c->add_option("--out-json", o->out_json, "Write the result as JSON");
  c->add_option("--out-mesh", o->out_mesh, "Write MOVING in its registered placement (.vtp or .obj)");
  c->callback([o] { run(*o); });
}

}  // namespace ahtsim::cli
