// `ahtsim ik` / `ahtsim id` from the command line: help with an example, and clear errors
// (file, line, element) with a non-zero exit for bad setups.
#include <gtest/gtest.h>

#include <filesystem>

#include <string>

#include "io/temp_file.h"
#include "support/run_command.h"

using ahtsim::testing::run_cli;
using ahtsim_test::TempFile;

TEST(IkIdCli, HelpShowsAnExample) {
  for (const char* cmd : {"ik", "id"}) {
    const auto r = run_cli(std::string(cmd) + " --help");
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_NE(r.output.find("Example"), std::string::npos) << r.output;
  }
}

TEST(IkIdCli, BadSetupsFailWithFileAndLine) {
  const TempFile broken("broken.xml", "<OpenSimDocument>\n<InverseKinematicsTool>\n<model_file>x</model_fil>\n");
  const auto r = run_cli("ik " + broken.path());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find(broken.path() + ":3: malformed XML"), std::string::npos) << r.output;
  // A missing external loads file is an error naming it (and nothing is solved without it).
  const std::string model = std::string(AHTSIM_SHARED_DATA_DIR) + "/opensim-models/double_pendulum.osim";
  const TempFile loads("loads.xml", "<OpenSimDocument><InverseDynamicsTool><model_file>" + model +
                                        "</model_file>\n<external_loads_file>/nonexistent/grf.xml</external_loads_file>"
                                        "</InverseDynamicsTool></OpenSimDocument>");
  const auto e = run_cli("id " + loads.path() + " --out /tmp/never.sto");
  EXPECT_NE(e.exit_code, 0);
  EXPECT_NE(e.output.find(std::filesystem::exists(model) ? "/nonexistent/grf.xml" : model), std::string::npos) << e.output;
  const TempFile missing_model("ik.xml",
                               "<OpenSimDocument><InverseKinematicsTool><model_file>/nonexistent/m.osim</model_file>\n"
                               "<marker_file>m.trc</marker_file></InverseKinematicsTool></OpenSimDocument>");
  const auto m = run_cli("ik " + missing_model.path() + " --out /tmp/never.mot");
  EXPECT_NE(m.exit_code, 0);
  EXPECT_NE(m.output.find("/nonexistent/m.osim"), std::string::npos) << m.output;
}
