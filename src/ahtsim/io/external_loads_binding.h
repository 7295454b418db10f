#pragma once
// Binding an OpenSim ExternalLoads file (io/osim/external_loads_file.h) to a model and its
// data: names resolved to model frames, identifiers to three data columns each, and each
// component made a function of time as OpenSim 4's ExternalForce::extendConnectToModel does
// (inverse/external_loads.h describes the rules and applies the loads).
#include <string>

#include "ahtsim/inverse/external_loads.h"
#include "ahtsim/io/osim/external_loads_file.h"
#include "ahtsim/model/model.h"
#include "ahtsim/numerics/time_series.h"

namespace ahtsim::io {

/// Binds `setup` to `model` and `data` (the datafile's columns; `data_origin` names it in
/// messages). Throws ahtsim::Error naming the file, the ExternalForce and the value for an
/// unknown body or frame and for an identifier that does not select exactly three columns.
inverse::ExternalLoadSet bind_external_loads(const Model& model, const osim::ExternalLoadsSetup& setup,
                                    const TimeSeries& data, const std::string& data_origin);

/// Reads the ExternalLoads file and its datafile (io/sto_file) and binds them.
inverse::ExternalLoadSet read_external_loads_for(const Model& model, const std::string& loads_path, const std::string& run_folder);

}  // namespace ahtsim::io
