// `ahtsim id` with an OpenSim external_loads_file, against closed forms worked by hand for
// the shared double_pendulum.osim (two 1 kg point masses on z-pins: pin 1 at (0, 1.1, 0) in
// ground, mass 1 (rod1's origin) 0.5 m below it, pin 2 at mass 1, mass 2 (rod2's origin)
// 0.5 m below pin 2). With loads, τ = τ_free − Jᵀ·F: a force F (in ground) at the ground
// point p of a link contributes [(p − o_i) × F]_z to joint i for every pin o_i between
// ground and that link, a torque T_z contributes T_z. Everything — the setup, the loads
// XML and both .mot files — is written here into a temporary folder.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "ahtsim/error.h"
#include "ahtsim/io/sto_file.h"
#include "ahtsim/inverse/external_loads.h"
#include "ahtsim/tools/inverse_dynamics_tool.h"
#include "support/double_pendulum_by_hand.h"
#include "support/run_command.h"

namespace ahtsim {
namespace {

namespace fs = std::filesystem;
constexpr double kG = 9.80665, kL = 0.5, kPin1Y = 1.1;

std::string model_path() { return std::string(AHTSIM_SHARED_DATA_DIR) + "/opensim-models/double_pendulum.osim"; }
#define SKIP_WITHOUT_MODEL() \
  if (!fs::exists(model_path())) GTEST_SKIP() << model_path() << " is absent (../shared/data not checked out)"

// A temporary folder for one test, removed at its end.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() / (std::string("ahtsim_") + info->name() + "_" + std::to_string(::getpid()));
    fs::create_directories(path_ / "loads");
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  void write(const std::string& name, const std::string& text) const { std::ofstream(file(name)) << text; }

 private:
  fs::path path_;
};

using Motion = ahtsim::test::DoublePendulumMotion;
Motion motion(double t) { return ahtsim::test::double_pendulum_motion(t); }

// Lagrange's equations of two point masses m = 1 on massless links l = 0.5, angles from the
// downward vertical (q2 relative to link 1).
std::array<double, 2> free_torques(const Motion& m) { return ahtsim::test::double_pendulum_torques(m, 1.0, kL, 0.0, kG); }

struct Planar {
  double x, y;
};
Planar rotate(double a, Planar p) { return {p.x * std::cos(a) - p.y * std::sin(a), p.x * std::sin(a) + p.y * std::cos(a)}; }
Planar mass1(double q1) { return {kL * std::sin(q1), kPin1Y - kL * std::cos(q1)}; }
Planar mass2(double q1, double q2) {
  const Planar p1 = mass1(q1);
  return {p1.x + kL * std::sin(q1 + q2), p1.y - kL * std::cos(q1 + q2)};
}
double moment_z(Planar r, Planar f) { return r.x * f.y - r.y * f.x; }

// The loads: on rod2 a force in ground at a point moving in rod2's frame, and a
// torque in ground; on rod1 a constant force expressed in rod1's own frame at its origin.
Planar force_a(double t) { return {3 * std::sin(2 * M_PI * t) + 1, -2 + std::cos(3 * t)}; }
Planar point_a_in_rod2(double t) { return {0.05 + 0.02 * t, -0.3}; }
double torque_a(double t) { return 0.4 * std::sin(5 * t); }
const Planar kForceBInRod1 = {0.7, 0.4};

std::array<double, 2> loaded_torques(double t) {
  const Motion m = motion(t);
  std::array<double, 2> tau = free_torques(m);
  const Planar o1 = {0, kPin1Y}, o2 = mass1(m.q1), p2 = mass2(m.q1, m.q2);
  const Planar r = rotate(m.q1 + m.q2, point_a_in_rod2(t));
  const Planar pa = {p2.x + r.x, p2.y + r.y};
  const Planar fa = force_a(t);
  tau[0] -= moment_z({pa.x - o1.x, pa.y - o1.y}, fa) + torque_a(t);
  tau[1] -= moment_z({pa.x - o2.x, pa.y - o2.y}, fa) + torque_a(t);
  const Planar fb = rotate(m.q1, kForceBInRod1);
  tau[0] -= moment_z({o2.x - o1.x, o2.y - o1.y}, fb);
  return tau;
}

void write_series(const TempDir& d, const std::string& name, const TimeSeries& s) {
  io::write_sto(s, d.file(name), name, false);
}

TimeSeries sampled_coordinates(double rate_hz) {
  TimeSeries q;
  q.columns = {{"q1", "", {}}, {"q2", "", {}}};
  for (int i = 0; i <= static_cast<int>(rate_hz); ++i) {
    const double t = i / rate_hz;
    q.time_s.push_back(t);
    q.columns[0].values.push_back(motion(t).q1);
    q.columns[1].values.push_back(motion(t).q2);
  }
  return q;
}

TimeSeries sampled_loads(double rate_hz) {
  TimeSeries f;
  for (const char* c : {"a_vx", "a_vy", "a_vz", "a_px", "a_py", "a_pz", "a_torque_x", "a_torque_y", "a_torque_z", "b_vx",
                        "b_vy", "b_vz"})
    f.columns.push_back({c, "", {}});
  for (int i = 0; i <= static_cast<int>(rate_hz); ++i) {
    const double t = i / rate_hz;
    const double row[12] = {force_a(t).x, force_a(t).y, 0.25, point_a_in_rod2(t).x, point_a_in_rod2(t).y, 0.01, 0, 0,
                            torque_a(t), kForceBInRod1.x, kForceBInRod1.y, 0};
    f.time_s.push_back(t);
    for (int c = 0; c < 12; ++c) f.columns[c].values.push_back(row[c]);
  }
  return f;
}

std::string external_force(const std::string& name, const std::string& body, const std::string& force_in,
                           const std::string& point_in, const std::string& force_id, const std::string& point_id,
                           const std::string& torque_id) {
  return "      <ExternalForce name=\"" + name + "\">\n        <applied_to_body>" + body +
         "</applied_to_body>\n        <force_expressed_in_body>" + force_in +
         "</force_expressed_in_body>\n        <point_expressed_in_body>" + point_in +
         "</point_expressed_in_body>\n        <force_identifier>" + force_id +
         "</force_identifier>\n        <point_identifier>" + point_id + "</point_identifier>\n        <torque_identifier>" +
         torque_id + "</torque_identifier>\n      </ExternalForce>\n";
}

std::string loads_xml(const std::string& forces, const std::string& datafile) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n<OpenSimDocument Version=\"40000\">\n  <ExternalLoads name=\"loads\">\n"
         "    <objects>\n" +
         forces + "    </objects>\n    <groups />\n    <datafile>" + datafile + "</datafile>\n" +
         "    <external_loads_model_kinematics_file />\n  </ExternalLoads>\n</OpenSimDocument>\n";
}

std::string setup_xml(const std::string& loads_file, double t0, double t1) {
  std::ostringstream s;
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n<OpenSimDocument Version=\"40000\">\n"
    << "  <InverseDynamicsTool name=\"dp\">\n    <results_directory>.</results_directory>\n"
    << "    <model_file>" << model_path() << "</model_file>\n    <time_range>" << t0 << " " << t1 << "</time_range>\n"
    << "    <forces_to_exclude>Muscles</forces_to_exclude>\n"
    << "    <external_loads_file>" << loads_file << "</external_loads_file>\n"
    << "    <coordinates_file>q.mot</coordinates_file>\n"
    << "    <lowpass_cutoff_frequency_for_coordinates>-1</lowpass_cutoff_frequency_for_coordinates>\n"
    << "    <output_gen_force_file>tau.sto</output_gen_force_file>\n  </InverseDynamicsTool>\n</OpenSimDocument>\n";
  return s.str();
}

const std::string kTwoForces = external_force("a", "rod2", "ground", "rod2", "a_v", "a_p", "a_torque_") +
                               external_force("b", "/bodyset/rod1", "rod1", "ground", "b_v", "", "");

TEST(IdExternalLoads, ForceAtAPointAndTorqueOnTheDistalLinkGiveTheClosedFormTorques) {
  SKIP_WITHOUT_MODEL();
  const TempDir d;
  write_series(d, "q.mot", sampled_coordinates(500));
  // The loads file sits in its own folder with its data: "grf.mot" is found next to it.
  write_series(d, "loads/grf.mot", sampled_loads(500));
  d.write("loads/loads.xml", loads_xml(kTwoForces, "grf.mot"));
  d.write("setup.xml", setup_xml("loads/loads.xml", 0.1, 0.9));
  tools::IdToolOptions st;
  st.setup = d.file("setup.xml");
  const tools::IdToolRun run = tools::run_id_tool(st);
  ASSERT_TRUE(run.problem.external_loads);
  ASSERT_EQ(run.problem.external_loads->loads.size(), 2u);
  EXPECT_EQ(run.problem.external_loads->loads[0].torque_columns[2], "a_torque_z");
  tools::write_id_outputs(run);
  const TimeSeries tau = io::read_sto(d.file("tau.sto"));
  ASSERT_EQ(tau.columns.size(), 2u);
  EXPECT_EQ(tau.columns[0].name, "q1_moment");
  ASSERT_GT(tau.rows(), 390u);
  double worst = 0, scale = 0, load_effect = 0;
  for (size_t r = 0; r < tau.rows(); ++r) {
    const double t = tau.time_s[r];
    const auto expected = loaded_torques(t), free = free_torques(motion(t));
    for (int c = 0; c < 2; ++c) {
      worst = std::max(worst, std::abs(tau.columns[c].values[r] - expected[c]));
      scale = std::max(scale, std::abs(expected[c]));
      load_effect = std::max(load_effect, std::abs(expected[c] - free[c]));
    }
  }
  EXPECT_GT(load_effect, 0.5);  // the loads matter
  EXPECT_LT(worst, 1e-6 * scale) << "largest torque " << scale << " N·m";
  std::ostringstream measured;
  measured << worst << " of " << scale << " (load effect " << load_effect << ")";
  RecordProperty("largest_difference_Nm", measured.str());

  // The command line runs the same setup and lists the forces it applies.
  const auto cli = ahtsim::testing::run_cli("id " + d.file("setup.xml") + " --out " + d.file("cli.sto"));
  EXPECT_EQ(cli.exit_code, 0) << cli.output;
  EXPECT_NE(cli.output.find("external force 'a' on rod2: force (a_vx a_vy a_vz) in ground at (a_px a_py a_pz) in rod2 "
                            "torque (a_torque_x a_torque_y a_torque_z) in ground"),
            std::string::npos)
      << cli.output;
  EXPECT_NE(cli.output.find("external force 'b' on rod1: force (b_vx b_vy b_vz) in rod1 at the body origin"),
            std::string::npos)
      << cli.output;
  EXPECT_EQ(io::read_sto(d.file("cli.sto")).columns[1].values, tau.columns[1].values);
}

TEST(IdExternalLoads, LoadsCancellingGravityGiveZeroStaticTorques) {
  SKIP_WITHOUT_MODEL();
  const TempDir d;
  const double q1 = 0.3, q2 = -0.2;
  TimeSeries q;
  q.columns = {{"q1", "", {}}, {"q2", "", {}}};
  TimeSeries f;
  for (const char* c : {"up1_x", "up1_y", "up1_z", "up2_x", "up2_y", "up2_z", "at2_x", "at2_y", "at2_z"})
    f.columns.push_back({c, "", {}});
  const Planar p2 = mass2(q1, q2);  // rod2's mass, given as a ground point
  for (int i = 0; i <= 40; ++i) {
    q.time_s.push_back(i / 40.0);
    q.columns[0].values.push_back(q1);
    q.columns[1].values.push_back(q2);
    f.time_s.push_back(i / 40.0);
    const double row[9] = {0, kG, 0, 0, kG, 0, p2.x, p2.y, 0};
    for (int c = 0; c < 9; ++c) f.columns[c].values.push_back(row[c]);
  }
  write_series(d, "q.mot", q);
  write_series(d, "lift.mot", f);
  d.write("lift.xml", loads_xml(external_force("lift1", "rod1", "ground", "ground", "up1_", "", "") +
                                    external_force("lift2", "rod2", "ground", "ground", "up2_", "at2_", ""),
                                "lift.mot"));
  d.write("setup.xml", setup_xml("lift.xml", 0, 1));
  tools::IdToolOptions st;
  st.setup = d.file("setup.xml");
  st.cutoff_hz = 6.0;  // OpenSim's usual filter: a constant stays constant
  const tools::IdToolRun run = tools::run_id_tool(st);
  const TimeSeries& tau = run.solution.generalized_forces;
  ASSERT_EQ(tau.rows(), 41u);
  const auto unloaded = free_torques({q1, q2, 0, 0, 0, 0});
  EXPECT_GT(std::abs(unloaded[0]), 1.0);
  double largest = 0;
  for (size_t r = 0; r < tau.rows(); ++r)
    for (int c = 0; c < 2; ++c) {
      EXPECT_NEAR(tau.columns[c].values[r], 0.0, 1e-9) << "t " << tau.time_s[r] << " col " << c;
      largest = std::max(largest, std::abs(tau.columns[c].values[r]));
    }
  RecordProperty("largest_torque_Nm", ::testing::PrintToString(largest) + " (unloaded " +
                                          ::testing::PrintToString(unloaded[0]) + ", " + ::testing::PrintToString(unloaded[1]) + ")");
}

// Each bad loads setup fails with the file, the element and the value, and writes nothing.
TEST(IdExternalLoads, BadLoadsFilesAreClearErrorsAndWriteNothing) {
  SKIP_WITHOUT_MODEL();
  const TempDir d;
  write_series(d, "q.mot", sampled_coordinates(100));
  write_series(d, "grf.mot", sampled_loads(100));
  auto error_for = [&](const std::string& loads) {
    d.write("bad.xml", loads);
    d.write("setup.xml", setup_xml("bad.xml", 0.1, 0.9));
    tools::IdToolOptions st;
    st.setup = d.file("setup.xml");
    std::string message = "(no error)";
    try {
      tools::write_id_outputs(tools::run_id_tool(st));
    } catch (const Error& e) {
      message = e.what();
    }
    EXPECT_FALSE(fs::exists(d.file("tau.sto"))) << message;
    EXPECT_FALSE(fs::exists(d.file("tau.json"))) << message;
    return message;
  };
  const std::string bad = d.file("bad.xml");
  // A force identifier that begins only two columns (the file has b_vx, b_vy, b_vz).
  std::string e = error_for(loads_xml(external_force("b", "rod1", "ground", "ground", "b_vx", "", ""), "grf.mot"));
  EXPECT_NE(e.find(bad + ":5: <ExternalForce> 'b': <force_identifier> 'b_vx' must begin the labels of exactly 3 columns of " +
                   d.file("grf.mot") + ", it begins 1 (b_vx)"),
            std::string::npos)
      << e;
  e = error_for(loads_xml(external_force("b", "rod1", "ground", "ground", "c_v", "", ""), "grf.mot"));
  EXPECT_NE(e.find("<force_identifier> 'c_v' must begin the labels of exactly 3 columns"), std::string::npos) << e;
  EXPECT_NE(e.find("it begins 0 (missing column)"), std::string::npos) << e;
  e = error_for(loads_xml(external_force("b", "femur", "ground", "ground", "b_v", "", ""), "grf.mot"));
  EXPECT_NE(e.find(bad + ":5: <ExternalForce> 'b': <applied_to_body> 'femur' is no body of model"), std::string::npos) << e;
  e = error_for(loads_xml(external_force("a", "rod2", "ground", "tibia", "a_v", "a_p", ""), "grf.mot"));
  EXPECT_NE(e.find("<point_expressed_in_body> 'tibia' is no body of model"), std::string::npos) << e;
  e = error_for(loads_xml(external_force("b", "rod1", "ground", "ground", "b_v", "", ""), "nowhere.mot"));
  EXPECT_NE(e.find(bad + ":15: <datafile>: datafile 'nowhere.mot' not found"), std::string::npos) << e;
  e = error_for(loads_xml(external_force("b", "rod1", "ground", "ground", "", "", ""), "grf.mot"));
  EXPECT_NE(e.find("'b': neither <force_identifier> nor <torque_identifier> is given"), std::string::npos) << e;
  // Loads over 0.2 … 0.5 s only, solve times 0.1 … 0.9 s.
  TimeSeries part = sampled_loads(100);
  TimeSeries short_loads;
  short_loads.columns = part.columns;
  for (auto& c : short_loads.columns) c.values.clear();
  for (size_t r = 20; r <= 50; ++r) {
    short_loads.time_s.push_back(part.time_s[r]);
    for (size_t c = 0; c < part.columns.size(); ++c) short_loads.columns[c].values.push_back(part.columns[c].values[r]);
  }
  write_series(d, "short.mot", short_loads);
  e = error_for(loads_xml(external_force("b", "rod1", "ground", "ground", "b_v", "", ""), "short.mot"));
  EXPECT_NE(e.find(d.file("short.mot") + ": the external load data span [0.2, 0.5] s but the solve times [0.1, 0.9] s"),
            std::string::npos)
      << e;
  e = error_for("<OpenSimDocument><ExternalLoads><objects>\n<ExternalForce name=\"x\"></objects></ExternalLoads>");
  EXPECT_NE(e.find(bad + ":2: malformed XML"), std::string::npos) << e;
}

}  // namespace
}  // namespace ahtsim
