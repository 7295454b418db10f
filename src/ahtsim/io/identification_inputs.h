#pragma once
// The files an identification names (io/identification_file.h), read into the inputs of
// identify::prepare_objective (identify/simulation_objective.h, SPEC §9): the model, the
// measured base poses, and the IMU recording or the marker trajectories with the head load.
// Every error names the identification file's field or the data file, line and column.
#include "ahtsim/identify/identification.h"
#include "ahtsim/identify/simulation_objective.h"
#include "ahtsim/numerics/time_series.h"

namespace ahtsim::io {

/// Reads every file `id` uses: the model, then [base_motion] (always, except for the marker
/// objective with a fixed torso), then the marker and head-load files (Eq. 4.8) or the IMU
/// recording. Throws ahtsim::Error "origin: key: data file 'path' does not exist" for a
/// missing file and the readers' errors for a bad one.
identify::IdentificationInputs read_identification_inputs(const identify::Identification& id);

/// The [base_motion] file as planar poses (x m, y m, pitch rad), read by the reader of
/// `ahtsim simulate --base-motion` (CSV, or .mot/.sto with inDegrees honoured).
TimeSeries read_base_poses(const identify::Identification& id);

/// The head-load file (Eq. 4.8) in SI columns force_x [N], force_y [N], torque_z [N*m] on the
/// recording's clock: CSV (io/csv_file.h, units from the header or the identification file)
/// or OpenSim .sto (units from the identification file). Throws naming file and column.
TimeSeries read_head_load(const identify::Identification& id);

}  // namespace ahtsim::io
