// `ahtsim anatomy inertia`: mass properties of bone meshes by both mesh methods (exact volume
// integrals and the thesis's point cloud, Eqs. 4.1–4.2) and of solid primitives (Eq. 4.4's
// elliptic cylinder, cylinders, boxes), in the mesh's own coordinates (SPEC §10).
#include <filesystem>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "ahtsim/anatomy/solid_shapes.h"
#include "ahtsim/cli/anatomy_commands.h"
#include "ahtsim/cli/anatomy_print.h"
#include "ahtsim/error.h"
#include "ahtsim/io/mesh_file.h"

namespace ahtsim::cli {
namespace {

struct InertiaOptions {
  std::vector<std::string> meshes;
  double density_kg_per_m3 = 0;
  double mass_kg = 0;
  double scale_to_m = 1.0;
  bool allow_open = false;
  std::vector<double> elliptic_cylinder, cylinder, box;
  std::string json;
};

void print_primitive(const std::string& what, const anatomy::MassProperties& p) {
  const Eigen::Matrix3d& I = p.inertia_kgm2;
  std::cout << fmt::format("{}: m = {:.6g} kg, Ixx = {:.6g}, Iyy = {:.6g}, Izz = {:.6g} kg m^2 about the COM\n  ({})\n",
                           what, p.mass_kg, I(0, 0), I(1, 1), I(2, 2), p.source);
}

void run(const InertiaOptions& o) {
  if (o.meshes.empty() && o.elliptic_cylinder.empty() && o.cylinder.empty() && o.box.empty())
    throw Error("give mesh files or a primitive (--elliptic-cylinder, --cylinder, --box); see --help");
  if ((o.density_kg_per_m3 > 0) == (o.mass_kg > 0)) throw Error("give exactly one of --density and --mass");
  const anatomy::MassSpec spec{o.density_kg_per_m3, o.mass_kg};
  nlohmann::json j{{"density_kg_per_m3", o.density_kg_per_m3}, {"mass_kg", o.mass_kg}};
  if (!o.meshes.empty()) {
    std::cout << "Mesh mass properties in each mesh's own coordinates, both methods at the same mass:\n";
    print_comparison_header(std::cout);
  }
  for (const auto& path : o.meshes) {
    const anatomy::TriangleMesh mesh = io::read_mesh(path, o.scale_to_m);
    const auto c = anatomy::compare_inertia_methods(mesh, o.density_kg_per_m3, o.mass_kg, o.allow_open);
    print_comparison_row(std::cout, std::filesystem::path(path).stem().string(), c);
    nlohmann::json m = to_json(c);
    m["mesh"] = path;
    m["vertices"] = mesh.vertex_count();
    m["triangles"] = mesh.triangle_count();
    j["meshes"].push_back(m);
  }
  if (!o.meshes.empty())
    std::cout << "(cloud/volume: ratio of the point-cloud moment to the exact one; dCOM: distance between the "
                 "vertex centroid and the volume centroid)\n";
  if (o.elliptic_cylinder.size() == 3) {
    const auto p = anatomy::elliptic_cylinder(o.elliptic_cylinder[0], o.elliptic_cylinder[1], o.elliptic_cylinder[2], spec);
    print_primitive("elliptic cylinder (thesis Eq. 4.4)", p);
    j["elliptic_cylinder"] = to_json(p);
  }
  if (o.cylinder.size() == 2) {
    const auto p = anatomy::solid_cylinder(o.cylinder[0], o.cylinder[1], spec);
    print_primitive("solid cylinder", p);
    j["cylinder"] = to_json(p);
  }
  if (o.box.size() == 3) {
    const auto p = anatomy::box({o.box[0], o.box[1], o.box[2]}, spec);
    print_primitive("box", p);
    j["box"] = to_json(p);
  }
  if (!o.json.empty()) {
    write_json_file(o.json, j);
    std::cout << "wrote " << o.json << "\n";
  }
}

}  // namespace

void add_anatomy_inertia(CLI::App& anatomy) {
  auto o = std::make_shared<InertiaOptions>();
  CLI::App* c = anatomy.add_subcommand("inertia", "Mass properties of meshes (volume integrals and point cloud) or solid primitives");
  c->footer(
      "Examples:\n"
      "  ahtsim anatomy inertia ../shared/data/opensim-models/Geometry/cerv*.vtp --density 1400 --json c.json\n"
      "  ahtsim anatomy inertia --elliptic-cylinder 0.0425 0.030 0.020 --density 1000   # lamb vertebra, Eq. 4.4\n"
      "  ahtsim anatomy inertia --cylinder 0.015 0.018 --mass 0.1                       # phantom steel mass\n"
      "Meshes must be closed for the volume method (--allow-open accepts defects, approximately).\n"
      "Primitives are centred on their origin: elliptic cylinder semi-axes a (x), b (z) and depth h (y);\n"
      "cylinder radius and length along y; box sides x y z.");
  c->add_option("meshes", o->meshes, "Mesh files (.obj, .vtp)")->check(CLI::ExistingFile);
  c->add_option("--density", o->density_kg_per_m3, "Uniform density (kg/m^3)")->check(CLI::PositiveNumber);
  c->add_option("--mass", o->mass_kg, "Mass (kg) instead of a density")->check(CLI::PositiveNumber);
  c->add_option("--scale", o->scale_to_m, "Mesh units to metres (e.g. 0.001 for mm)")->check(CLI::PositiveNumber)->capture_default_str();
  c->add_flag("--allow-open", o->allow_open, "Accept meshes with defective edges for the volume method");
  c->add_option("--elliptic-cylinder", o->elliptic_cylinder, "a b h (m)")->expected(3);
  c->add_option("--cylinder", o->cylinder, "radius length (m)")->expected(2);
  c->add_option("--box", o->box, "sides x y z (m)")->expected(3);
  c->add_option("--json", o->json, "Write the results as JSON to this file");
  c->callback([o] { run(*o); });
}

}  // namespace ahtsim::cli
