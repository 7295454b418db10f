#pragma once
// Calibration files (TOML, format "ahtsim-calibrate/1"), read into identify::Calibration
// (identify/calibration.h; docs/calibration.md). Paths are relative to the file; unknown
// keys are errors; every check that needs no simulation is made here.
//
//   format = "ahtsim-calibrate/1"
//   name = "…"   description = "…"
//   model = "infant-4.5mo"            # shipped name or model file
//   shaker = "adult-male-50th"        # shipped name or shaker file
//   set = { damping = 0.2 }           # optional fixed changes
//   [solver]  engine = "auto"  accuracy = 1e-6  duration_s = 5
//   [[targets]]  protocol = "arc" | "linear"
//                quantity = "peak_angular_velocity_rad_per_s" (any peak quantity's name)
//                value = 42  sigma = 2  source = "thesis Fig. 6.5 …; σ: …"
//   [[parameters]]  name = "surfaces.chest.radius_m"  lower  upper  starts  (as identification files)
//   [fit]  as identification files
#include <string>

#include "ahtsim/identify/calibration.h"

namespace ahtsim::io {

identify::Calibration parse_calibration(const std::string& toml_text, const std::string& origin);
identify::Calibration read_calibration_file(const std::string& path);

}  // namespace ahtsim::io
