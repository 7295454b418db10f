#pragma once
// Shared reading of OpenSim tool setup files (OpenSimDocument XML, pugixml): locating the tool
// element, reading its properties as OpenSim does (text trimmed; "Unassigned" and empty mean
// "not given"), and resolving relative paths against the setup file's folder (OpenSim's tools
// change to that folder before they open anything: IO::CwdChanger::changeToParentOf).
// Errors name the file, the line and the element.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <pugixml.hpp>

namespace ahtsim::io::osim {

/// A parsed setup document and the tool element inside it.
struct SetupDocument {
  std::string path;    ///< the setup file
  std::string folder;  ///< its folder (relative paths resolve against it)
  std::string text;    ///< the file's text (for line numbers)
  pugi::xml_document doc;
  pugi::xml_node tool;  ///< <InverseKinematicsTool> etc.

  /// "file:line: <element>" for messages about `node`.
  std::string where(const pugi::xml_node& node) const;
  /// The trimmed text of child `name` of `parent`; nullopt when absent, empty or "Unassigned".
  std::optional<std::string> text_of(const pugi::xml_node& parent, const char* name) const;
  double number(const pugi::xml_node& parent, const char* name, double fallback) const;
  bool flag(const pugi::xml_node& parent, const char* name, bool fallback) const;
  std::optional<std::array<double, 2>> range(const pugi::xml_node& parent, const char* name) const;
  /// Whitespace-separated words of child `name` (empty when absent).
  std::vector<std::string> words(const pugi::xml_node& parent, const char* name) const;
  /// `file` resolved against `folder` unless absolute.
  std::string resolve(const std::string& file) const;
  /// The tool's property `name` (a file), resolved; throws ahtsim::Error when it is missing
  /// or Unassigned.
  std::string required_file(const char* name) const;
  /// The tool's output file property `name` joined to its results_directory (default "."),
  /// resolved; empty when the property is not given.
  std::string output_file(const char* name) const;
};

/// Reads `path` and finds the tool element `tool_tag` (under <OpenSimDocument> or as root).
/// Throws ahtsim::Error for unreadable or malformed XML (with the line) or a missing tool.
void load_setup(const std::string& path, const char* tool_tag, SetupDocument& out);

}  // namespace ahtsim::io::osim
