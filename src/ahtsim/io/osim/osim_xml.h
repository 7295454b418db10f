#pragma once
// Shared helpers of the .osim reader: a parsed document that can say where a node is
// (file:line), and typed access to OpenSim property elements. Internal to io/osim.
#include <string>
#include <vector>

#include <pugixml.hpp>

#include "ahtsim/model/model.h"

namespace ahtsim::io::osim {

class XmlDocument {
 public:
  /// Parses `text`; throws ahtsim::Error "<origin>:<line>: malformed XML: <reason>".
  XmlDocument(std::string text, std::string origin);
  const pugi::xml_document& doc() const { return doc_; }
  const std::string& origin() const { return origin_; }
  /// "file:line: <Element name="…">" for error messages.
  std::string where(const pugi::xml_node& node) const;
  [[noreturn]] void fail(const pugi::xml_node& node, const std::string& what) const;

  // Property access (a child element's text). Missing optional properties return `fallback`.
  double number(const pugi::xml_node& owner, const char* property, double fallback) const;
  double required_number(const pugi::xml_node& owner, const char* property) const;
  std::vector<double> numbers(const pugi::xml_node& owner, const char* property) const;
  Vec3 vec3(const pugi::xml_node& owner, const char* property, Vec3 fallback = {0, 0, 0}) const;
  bool boolean(const pugi::xml_node& owner, const char* property, bool fallback) const;
  std::string text(const pugi::xml_node& owner, const char* property) const;
  std::vector<double> parse_numbers(const pugi::xml_node& node, const std::string& text) const;

 private:
  std::string text_;
  std::string origin_;
  pugi::xml_document doc_;
  std::vector<size_t> line_starts_;
  int line_of(ptrdiff_t offset) const;
};

/// Objects of an OpenSim Set: children of <objects>, or the set's own children (3.3 files
/// without <objects>).
std::vector<pugi::xml_node> set_objects(const pugi::xml_node& set);

}  // namespace ahtsim::io::osim
