// Anatomy build files (io/anatomy_build_file, SPEC §10): a synthetic two-box build checked
// against closed forms, bad files with clear errors, and the shipped C3–C7 example on the
// shared OpenSim meshes built, shown and simulated through the CLI.
#include "ahtsim/io/anatomy_build_file.h"

#include <gtest/gtest.h>

#include <filesystem>

#include <Eigen/Geometry>

#include "../anatomy/test_meshes.h"
#include "ahtsim/io/mesh_file.h"
#include "ahtsim/io/model_file.h"
#include "support/run_command.h"
#include "temp_file.h"

namespace {

using ahtsim_test::error_of;
using ahtsim_test::TempFile;

// Landmarks of a 16 × 14 × 20 mm box centred on its mesh origin: vertex i has
// x = ±8 mm by bit 0, y = ±7 mm by bit 1, z = ±10 mm by bit 2 (test_meshes.h). The
// superior endplate is the mean of the four top vertices (2, 3, 6, 7), the inferior of the
// bottom ones; articular processes are given as points (mesh units = mm, mesh_scale 0.001).
std::string two_box_build(const std::string& mesh, const std::string& extra = "") {
  const std::string bone = R"(
mesh = ")" + mesh + R"("
mesh_scale = 0.001
frame = "vertebra"
inertia = "mesh_volume"
density_kg_per_m3 = { value = 1400.0, source = "[assumption] test" }
[bones.landmarks]
superior_endplate = { vertices = [2, 3, 6, 7] }
inferior_endplate = { vertices = [0, 1, 4, 5] }
left_superior_articular_process = [-8.0, 7.0, -10.0]
right_superior_articular_process = [-8.0, 7.0, 10.0]
)";
  return R"(format = "ahtsim-anatomy-build/1"
name = "two-boxes"
base_body = "A"
head_body = "B"
)" + extra + R"(
[[bones]]
name = "A"
)" + bone + R"(
[[bones]]
name = "B"
placement = { position_m = [0.001, 0.020, 0.0], orientation_rad = [0.0, 0.0, 0.1] }
)" + bone + R"(
[[laws]]
name = "AB_passive"
coordinate = "AB_angle"
type = "linear"
stiffness_Nm_per_rad = 1.0
damping_Nms_per_rad = 0.01
)";
}

struct BoxFiles {
  TempFile mesh{"box.obj"};
  BoxFiles() { ahtsim::io::write_mesh(mesh.path(), ahtsim_test::box_mesh({16, 14, 20})); }
};

TEST(AnatomyBuildFile, TwoBoxesGiveClosedFormMassAndThePlacedJoint) {
  BoxFiles f;
  TempFile build("build.toml", two_box_build(f.mesh.path()));
  const auto r = ahtsim::io::build_model_from_file(build.path());
  const ahtsim::Model& m = r.model;
  ASSERT_EQ(m.bodies.size(), 2u);
  const double mass = 1400 * 0.016 * 0.014 * 0.020;
  EXPECT_NEAR(m.bodies[1].mass_kg, mass, 1e-12);
  EXPECT_NEAR(m.bodies[1].inertia_kgm2[2], mass * (0.016 * 0.016 + 0.014 * 0.014) / 12, 1e-14);
  // B's frame sits 20 mm up and 1 mm forward of A's, turned 0.1 rad about z: the joint centre
  // is halfway and the child frame carries the turn.
  const ahtsim::Joint& j = m.joints.at(0);
  EXPECT_EQ(j.name, "AB");
  EXPECT_NEAR(j.frame_in_parent.position_m[0], 0.0005, 1e-12);
  EXPECT_NEAR(j.frame_in_parent.position_m[1], 0.010, 1e-12);
  EXPECT_NEAR(j.frame_in_child.orientation_rad[2], -0.1, 1e-12);
  // every derived number names its method and mesh
  EXPECT_NE(m.sources.at("bodies.B.mass_kg").find("mesh volume integrals"), std::string::npos);
  EXPECT_NE(m.sources.at("bodies.B.mass_kg").find("box.obj"), std::string::npos);
  EXPECT_NE(m.sources.at("joints.AB").find("FSU A-B"), std::string::npos);
  // the written model file reads back as the same model
  TempFile out("model.toml");
  ahtsim::io::write_model_file(m, out.path());
  EXPECT_EQ(ahtsim::io::format_model(ahtsim::io::read_model_file(out.path())), ahtsim::io::format_model(m));
}

TEST(AnatomyBuildFile, BadFilesNameTheFileTheFieldAndTheValue) {
  BoxFiles f;
  const auto message = [](const std::string& text) {
    TempFile build("bad.toml", text);
    return error_of([&] { ahtsim::io::build_model_from_file(build.path()); });
  };
  std::string e = message(two_box_build("no-such-folder/cerv3.vtp"));
  EXPECT_NE(e.find("no-such-folder/cerv3.vtp' not found"), std::string::npos) << e;
  EXPECT_NE(e.find("bad.toml"), std::string::npos) << e;
  e = message(two_box_build(f.mesh.path(), "colour = \"red\"\n"));
  EXPECT_NE(e.find("colour"), std::string::npos) << e;
  std::string text = two_box_build(f.mesh.path());
  text.replace(text.find("[2, 3, 6, 7]"), 12, "[2, 3, 6, 70]");
  e = message(text);
  EXPECT_NE(e.find("vertex 70 is out of range (the mesh has 8 vertices"), std::string::npos) << e;
  EXPECT_NE(e.find("superior_endplate"), std::string::npos) << e;
  text = two_box_build(f.mesh.path());
  text.replace(text.find("\"vertebra\""), 10, "\"pelvis\"");
  e = message(text);
  EXPECT_NE(e.find("'pelvis' is unknown"), std::string::npos) << e;
  text = two_box_build(f.mesh.path());
  text.replace(text.find("left_superior"), 4, "lft_");
  e = message(text);
  EXPECT_NE(e.find("needs landmark 'left_superior_articular_process'"), std::string::npos) << e;
}

TEST(AnatomyBuildFile, SharedMeshC3C7ExampleBuildsAndSimulates) {
  const std::string geometry = std::string(AHTSIM_SHARED_DATA_DIR) + "/opensim-models/Geometry";
  if (!std::filesystem::exists(geometry + "/cerv3.vtp"))
    GTEST_SKIP() << "shared meshes absent: " << geometry;
  const std::string example = std::string(AHTSIM_SOURCE_DIR) + "/examples/anatomy/adult-C3-C7.toml";
  TempFile model("c3c7.toml"), json("c3c7.json"), run("run");
  auto r = ahtsim::testing::run_cli("anatomy build " + example + " --out " + model.path() + " --json " + json.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Independent check of a derived number: C5's mass is ρ × the mesh's volume, the volume by
  // the plain signed-tetrahedron sum Σ p0·(p1 × p2)/6 over the triangles.
  const auto mesh = ahtsim::io::read_mesh(geometry + "/cerv5.vtp");
  double volume = 0;
  for (Eigen::Index t = 0; t < mesh.triangle_count(); ++t)
    volume += mesh.vertices_m.col(mesh.triangles(0, t))
                  .dot(mesh.vertices_m.col(mesh.triangles(1, t)).cross(mesh.vertices_m.col(mesh.triangles(2, t)))) / 6;
  const ahtsim::Model m = ahtsim::io::read_model_file(model.path());
  EXPECT_NEAR(m.bodies.at(m.find_body("C5")).mass_kg, 1400 * volume, 1e-12);
  EXPECT_EQ(m.joints.size(), 4u);
  r = ahtsim::testing::run_cli("model show " + model.path());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::filesystem::create_directories(run.path());
  r = ahtsim::testing::run_cli("simulate --model " + model.path() + " --duration 0.5 --out " + run.path());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("peak |omega| head"), std::string::npos) << r.output;
  std::filesystem::remove_all(run.path());
}

}  // namespace
