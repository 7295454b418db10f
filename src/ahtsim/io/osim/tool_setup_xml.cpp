#include "ahtsim/io/osim/tool_setup_xml.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "ahtsim/error.h"
#include "ahtsim/io/atomic_file.h"
#include "ahtsim/io/text_fields.h"

namespace ahtsim::io::osim {
namespace {

size_t line_of(const std::string& text, ptrdiff_t offset) {
  if (offset < 0) return 0;
  const auto end = text.begin() + std::min<ptrdiff_t>(offset, static_cast<ptrdiff_t>(text.size()));
  return 1 + static_cast<size_t>(std::count(text.begin(), end, '\n'));
}

}  // namespace

std::string SetupDocument::where(const pugi::xml_node& node) const {
  return fmt::format("{}:{}: <{}>", path, line_of(text, node.offset_debug()), node.name());
}

std::optional<std::string> SetupDocument::text_of(const pugi::xml_node& parent, const char* name) const {
  const pugi::xml_node n = parent.child(name);
  if (!n) return std::nullopt;
  const std::string t(trim(n.child_value()));
  if (t.empty() || t == "Unassigned") return std::nullopt;
  return t;
}

double SetupDocument::number(const pugi::xml_node& parent, const char* name, double fallback) const {
  const auto t = text_of(parent, name);
  if (!t) return fallback;
  std::string lower = *t;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower == "inf" || lower == "infinity") return INFINITY;
  if (lower == "-inf" || lower == "-infinity") return -INFINITY;
  const auto v = parse_finite_number(*t);
  if (!v) throw Error(fmt::format("{}: '{}' is not a number", where(parent.child(name)), excerpt(*t)));
  return *v;
}

bool SetupDocument::flag(const pugi::xml_node& parent, const char* name, bool fallback) const {
  const auto t = text_of(parent, name);
  if (!t) return fallback;
  if (*t == "true") return true;
  if (*t == "false") return false;
  throw Error(fmt::format("{}: '{}' is neither true nor false", where(parent.child(name)), excerpt(*t)));
}

std::optional<std::array<double, 2>> SetupDocument::range(const pugi::xml_node& parent, const char* name) const {
  const auto w = words(parent, name);
  if (w.empty()) return std::nullopt;
  const auto a = w.size() == 2 ? parse_finite_number(w[0]) : std::nullopt;
  const auto b = w.size() == 2 ? parse_finite_number(w[1]) : std::nullopt;
  if (!a || !b || !(*a <= *b))
    throw Error(fmt::format("{}: '{}' is not two increasing numbers", where(parent.child(name)),
                            excerpt(*text_of(parent, name))));
  return std::array<double, 2>{*a, *b};
}

std::vector<std::string> SetupDocument::words(const pugi::xml_node& parent, const char* name) const {
  std::vector<std::string> out;
  const auto t = text_of(parent, name);
  if (t)
    for (auto w : split_whitespace(*t)) out.emplace_back(w);
  return out;
}

std::string SetupDocument::resolve(const std::string& file) const {
  const std::filesystem::path p(file);
  if (p.is_absolute()) return file;
  return (std::filesystem::path(folder) / p).lexically_normal().string();
}

std::string SetupDocument::required_file(const char* name) const {
  const auto t = text_of(tool, name);
  if (!t) throw Error(fmt::format("{}: <{}> is missing or Unassigned", where(tool), name));
  return resolve(*t);
}

std::string SetupDocument::output_file(const char* name) const {
  const auto o = text_of(tool, name);
  if (!o) return "";
  const auto dir = text_of(tool, "results_directory");
  return resolve((std::filesystem::path(dir.value_or(".")) / *o).string());
}

void load_setup(const std::string& path, const char* tool_tag, SetupDocument& out) {
  out.path = path;
  out.folder = std::filesystem::path(path).parent_path().string();
  if (out.folder.empty()) out.folder = ".";
  out.text = read_text_file(path);
  const pugi::xml_parse_result r = out.doc.load_buffer(out.text.data(), out.text.size());
  if (!r)
    throw Error(fmt::format("{}:{}: malformed XML: {}", path, line_of(out.text, r.offset), r.description()));
  pugi::xml_node root = out.doc.document_element();
  out.tool = std::string(root.name()) == tool_tag ? root : root.child(tool_tag);
  if (!out.tool)
    throw Error(fmt::format("{}: no <{}> element (root element <{}>): not an OpenSim {} setup file", path,
                            tool_tag, root.name(), tool_tag));
}

}  // namespace ahtsim::io::osim
