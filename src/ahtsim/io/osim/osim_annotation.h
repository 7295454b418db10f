#pragma once
// ahtsim's annotation in the .osim files it exports: what OpenSim has no property for
// (which body is the prescribed base and which the head, the settling time, the
// description, IMUs), as XML comments <!--ahtsim:key=value--> directly inside <Model>,
// which OpenSim ignores. Values are percent-encoded ('%', '-' and line breaks) so that a
// comment never contains "--".
#include <string>
#include <vector>

#include <pugixml.hpp>

#include "ahtsim/model/model.h"

namespace ahtsim::io::osim {

struct Annotation {
  std::string base_body;
  std::string head_body;
  std::string description;
  double settle_duration_s = 0.0;
  std::vector<Imu> imus;
};

Annotation read_annotation(const pugi::xml_node& model);
void write_annotation(pugi::xml_node model, const Model& m);
/// Adds the annotated IMUs to the model.
void apply_annotation_extras(const Annotation& a, Model& m);

}  // namespace ahtsim::io::osim
