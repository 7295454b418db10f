#pragma once
// Every scalar number of a Model has a path, e.g. `bodies.head.mass_kg`,
// `joints.C2C0.frame_in_parent.position_m[1]`, `laws.C2C0_passive.k_flexion_Nm`,
// `surfaces.head.stiffness_Pa`, `limit_forces.<name>.upper_stiffness`,
// `bushings.<name>.rotational_stiffness_Nm_per_rad[0]`. Paths are how `--set`, parameters
// (model.h) and source annotations name a number. They are built from the schema
// (schema.h), in its order.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ahtsim/model/model.h"

namespace ahtsim {

/// Calls `visit(path, value)` for every scalar field of the model, in file order.
void for_each_field(Model& model, const std::function<void(const std::string&, double&)>& visit);
void for_each_field(const Model& model,
                    const std::function<void(const std::string&, double)>& visit);

/// Pointer to the field at `path`, or nullptr when there is none.
double* find_field(Model& model, const std::string& path);

/// Sets a named parameter (and every field bound to it) or a single field by path.
/// Setting a field directly unbinds it from any parameter. Throws ahtsim::Error naming
/// the unknown name, with the parameters the model has.
void set_value(Model& model, const std::string& name_or_path, double value);

/// One value a user put in place of a file's (`--set`, or a command-line option such as
/// `--frequency`): what it replaced and where that came from, for the outputs' provenance.
struct Override {
  std::string field;            ///< parameter name or field path (or e.g. `shake.frequency_hz`)
  double value = 0.0;           ///< the value used
  double replaced_value = 0.0;  ///< the value the file gave
  std::string replaced_source;  ///< that value's source (the file's annotation)
  std::string origin;           ///< how it was given, e.g. "--set"
};

/// The source annotation an overridden value carries in a written model file, so the file
/// never attributes the new value to the old source:
/// `override --set damping=0.3 (replaced 0.2 from thesis Table 6.6 …)`.
std::string override_source(const Override& o);

/// set_value() that also records the override: the replaced value and its source (the
/// parameter's, the field's own annotation, or the parameter the field was bound to), and
/// marks the new value's source in the model (parameter source or `sources[path]`) as
/// override_source(). Throws like set_value() for an unknown name.
Override override_value(Model& model, const std::string& name_or_path, double value,
                        const std::string& origin = "--set");

/// Copies every parameter's value into the fields bound to it.
void apply_parameters(Model& model);

/// Positions (in for_each_field order) of the fields a parameter drives, or of the one
/// field a path names; throws like set_value() for an unknown name.
std::vector<int> field_indices(const Model& model, const std::string& name_or_path);

/// Sets fields by position (from field_indices) in one pass, building no path strings: the
/// fast way to apply a Monte Carlo sample. Parameter values are not updated.
void set_fields(Model& model, const std::vector<std::pair<int, double>>& assignments);

/// The first field (other than coordinate ranges) that is NaN or infinite, with its value.
std::optional<std::pair<std::string, double>> first_non_finite_field(const Model& model);

/// Every field path, in for_each_field order.
std::vector<std::string> all_field_paths(const Model& model);

/// The parameter a field is bound to, or nullptr.
const Parameter* binding_of(const Model& model, const std::string& path);

}  // namespace ahtsim
