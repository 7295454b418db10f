#pragma once
// OpenSim Function elements (Constant, LinearFunction, PolynomialFunction, SimmSpline,
// NaturalCubicSpline, MultiplierFunction, Sine, GCVSpline) to ScalarFunction, and back.
#include <optional>

#include "ahtsim/io/osim/osim_xml.h"
#include "ahtsim/model/function.h"

namespace ahtsim::io::osim {

/// The function held by property `property` of `owner`: OpenSim 4 writes it as a child
/// element named after its type with name="<property>" (or wrapped in <property>), OpenSim
/// 3.3 as <property><Type>…</Type></property>. nullopt when the property is absent or
/// empty; ahtsim::Error (file, line, element) for a type ahtsim does not evaluate.
std::optional<ScalarFunction> read_function(const XmlDocument& doc, const pugi::xml_node& owner, const char* property);

/// Appends the function as an OpenSim 4 element <Type name="name"> to `parent`.
void write_function(pugi::xml_node parent, const ScalarFunction& f, const char* name);

}  // namespace ahtsim::io::osim
