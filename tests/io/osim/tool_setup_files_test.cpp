// OpenSim tool setup files: the arm26 tutorial's IK and ID setups read as written (values
// checked against the XML text), relative paths resolved against the setup's folder, and
// errors that name the file, line and element.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "ahtsim/error.h"
#include "ahtsim/io/osim/id_setup_file.h"
#include "ahtsim/io/osim/ik_setup_file.h"
#include "io/temp_file.h"

using ahtsim::io::osim::read_id_setup;
using ahtsim::io::osim::read_ik_setup;
using ahtsim_test::error_of;
using ahtsim_test::TempFile;

namespace {
const std::string kDir =
    (std::filesystem::path(AHTSIM_SHARED_DATA_DIR) / "opensim-models").lexically_normal().string();
}

TEST(ToolSetupFiles, ReadsArm26InverseKinematicsSetup) {
  const std::string path = kDir + "/arm26_Setup_InverseKinematics.xml";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent (../shared/data not checked out)";
  const auto s = read_ik_setup(path);
  EXPECT_EQ(s.tool_name, "arm26");
  EXPECT_EQ(s.model_file, kDir + "/arm26.osim");
  EXPECT_EQ(s.marker_file, kDir + "/arm26_elbow_flex.trc");
  EXPECT_FALSE(s.coordinate_file.has_value());  // "Unassigned"
  ASSERT_EQ(s.marker_tasks.size(), 3u);
  EXPECT_EQ(s.marker_tasks[1].name, "r_humerus_epicondyle");
  EXPECT_TRUE(s.marker_tasks[1].apply);
  EXPECT_EQ(s.marker_tasks[1].weight, 1.0);
  EXPECT_TRUE(s.coordinate_tasks.empty());
  ASSERT_TRUE(s.time_range_s.has_value());
  EXPECT_EQ((*s.time_range_s)[0], 0.0);
  EXPECT_EQ((*s.time_range_s)[1], 1.0);
  EXPECT_EQ(s.accuracy, 1e-5);
  EXPECT_TRUE(std::isinf(s.constraint_weight));
  EXPECT_EQ(s.output_motion_file, kDir + "/arm26_InverseKinematics.mot");  // results_directory "./"
}

TEST(ToolSetupFiles, ReadsArm26InverseDynamicsSetup) {
  const std::string path = kDir + "/arm26_Setup_InverseDynamics.xml";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent (../shared/data not checked out)";
  const auto s = read_id_setup(path);
  EXPECT_EQ(s.model_file, kDir + "/arm26.osim");
  EXPECT_EQ(s.coordinates_file.value_or(""), kDir + "/arm26_InverseKinematics.mot");
  EXPECT_EQ(s.coordinates_in_degrees, std::optional<bool>(true));
  EXPECT_EQ(s.lowpass_cutoff_hz, 6.0);
  EXPECT_EQ(s.forces_to_exclude, std::vector<std::string>{"Muscles"});
  EXPECT_FALSE(s.external_loads_file.has_value());
  EXPECT_EQ(s.output_gen_force_file, kDir + "/FilteredResults/arm26_InverseDynamics.sto");
}

TEST(ToolSetupFiles, CoordinateTasksAndErrors) {
  const TempFile ok("ik.xml",
                    "<OpenSimDocument Version=\"40000\"><InverseKinematicsTool name=\"t\">\n"
                    "<model_file>m.osim</model_file><marker_file>/abs/m.trc</marker_file>\n"
                    "<IKTaskSet><objects>\n"
                    "<IKCoordinateTask name=\"q1\"><apply>true</apply><weight>2</weight>"
                    "<value_type>manual_value</value_type><value>0.5</value></IKCoordinateTask>\n"
                    "<IKMarkerTask name=\"a\"><apply>false</apply><weight>3</weight></IKMarkerTask>\n"
                    "</objects></IKTaskSet></InverseKinematicsTool></OpenSimDocument>\n");
  const auto s = read_ik_setup(ok.path());
  ASSERT_EQ(s.coordinate_tasks.size(), 1u);
  EXPECT_EQ(s.coordinate_tasks[0].weight, 2.0);
  EXPECT_EQ(s.coordinate_tasks[0].value, 0.5);
  EXPECT_FALSE(s.marker_tasks[0].apply);
  EXPECT_EQ(s.marker_file, "/abs/m.trc");
  EXPECT_EQ(s.model_file, (std::filesystem::path(ok.path()).parent_path() / "m.osim").string());

  const TempFile broken("broken.xml", "<OpenSimDocument>\n<InverseKinematicsTool>\n<model_file>x</model_fil>\n");
  const std::string e1 = error_of([&] { read_ik_setup(broken.path()); });
  EXPECT_NE(e1.find(broken.path() + ":3: malformed XML"), std::string::npos) << e1;
  const TempFile bad_weight("w.xml",
                            "<OpenSimDocument><InverseKinematicsTool><model_file>m</model_file>"
                            "<marker_file>t</marker_file>\n<IKTaskSet><objects>\n<IKMarkerTask name=\"a\">"
                            "<weight>heavy</weight></IKMarkerTask></objects></IKTaskSet></InverseKinematicsTool>"
                            "</OpenSimDocument>");
  const std::string e2 = error_of([&] { read_ik_setup(bad_weight.path()); });
  EXPECT_NE(e2.find(":3: <weight>: 'heavy' is not a number"), std::string::npos) << e2;
  const TempFile wrong("id.xml", "<OpenSimDocument><InverseDynamicsTool/></OpenSimDocument>");
  EXPECT_NE(error_of([&] { read_ik_setup(wrong.path()); }).find("no <InverseKinematicsTool> element"), std::string::npos);
  EXPECT_NE(error_of([&] { read_id_setup(wrong.path()); }).find("<model_file> is missing"), std::string::npos);
}
