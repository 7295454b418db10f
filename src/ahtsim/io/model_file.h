#pragma once
// ahtsim's model file format (TOML), read and written losslessly: every field, parameter
// binding and source annotation survives write(read(file)). The format, by example:
//
//   format = "ahtsim-model/1"
//   name = "infant-4.5mo"
//   base_body = "torso"           # moved by the base motion (prescribed)
//   head_body = "head"            # its kinematics are the study outputs
//   [parameters.damping]          # a named number that fields refer to by name
//   value = 0.2
//   unit = "N·m·s/rad"
//   sd = 0.05                     # the thesis's σ, where it gives one
//   source = "thesis Table 6.6"
//   [[bodies]]
//   name = "head"
//   mass_kg = "head_mass"                                   # bound to a parameter
//   com_m = { value = [0.010, 0.040, 0.0], source = "…" }   # a number with its source
//
// A scalar field is a number, the name of a parameter, or { value = …, source = "…" };
// a vector field is an array of those, or { value = [...], source = "…" }. Any table may
// carry `source`. Unknown keys are errors. The full list of fields is in docs/model-format.md.
#include <iosfwd>
#include <optional>
#include <string>

#include "ahtsim/model/model.h"

namespace ahtsim::io {

/// Parses and validates a model; errors name `origin`, the line and the field.
Model parse_model(const std::string& toml_text, const std::string& origin);
Model read_model_file(const std::string& path);
/// Throws ahtsim::Error for content the TOML format cannot hold (see toml_cannot_hold).
std::string format_model(const Model& model);
/// What of the model the TOML format cannot hold (general joints, locked/prescribed/clamped
/// coordinates, expression, limit and bushing forces: an .osim import's extras), if anything.
std::optional<std::string> toml_cannot_hold(const Model& model);
void write_model_file(const Model& model, const std::string& path);

/// A reference model by name (`infant-4.5mo`, see models/) or a model file by path:
/// ahtsim TOML, or an OpenSim model when the path ends in ".osim" (io/osim/osim_reader.h).
Model load_model(const std::string& name_or_path);

struct ModelLoadOptions {
  std::string base_body;  ///< .osim only: the body to prescribe (default: ground or ahtsim's annotation)
  std::string head_body;  ///< overrides the model's head body
  /// Where the one warning of an .osim import (what was skipped) goes; nullptr: std::cerr.
  std::ostream* warnings = nullptr;
};
Model load_model(const std::string& name_or_path, const ModelLoadOptions& options);

/// True when `path` names an OpenSim model file (ends in ".osim").
bool is_osim_path(const std::string& path);

}  // namespace ahtsim::io
