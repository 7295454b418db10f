#pragma once
// JSON records of the anatomy toolset's results (SPEC §10), as the CLI writes them.
#include <nlohmann/json.hpp>

#include "ahtsim/anatomy/average_shape.h"
#include "ahtsim/anatomy/registration.h"

namespace ahtsim::io {

/// method, converged, reason, iterations, residuals (m), pairs, the 4×4 matrix (rows), the
/// translations (m) and body-fixed X-Y-Z Euler angles (rad and deg), with the convention in
/// words; `moving`/`fixed` name the inputs.
nlohmann::json registration_json(const anatomy::RegistrationResult& r, const std::string& moving, const std::string& fixed);

/// Inputs with their alignments, the mean mesh's source, spread summary and per-vertex spread (m).
nlohmann::json average_shape_json(const anatomy::AverageShape& a);

}  // namespace ahtsim::io
