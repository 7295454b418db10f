#include "ahtsim/io/osim/osim_xml.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "ahtsim/error.h"
#include "ahtsim/io/text_fields.h"

namespace ahtsim::io::osim {

XmlDocument::XmlDocument(std::string text, std::string origin) : text_(std::move(text)), origin_(std::move(origin)) {
  line_starts_.push_back(0);
  for (size_t i = 0; i < text_.size(); ++i)
    if (text_[i] == '\n') line_starts_.push_back(i + 1);
  const pugi::xml_parse_result r =
      doc_.load_buffer(text_.data(), text_.size(), pugi::parse_default | pugi::parse_comments);
  if (!r)
    throw Error(origin_ + ":" + std::to_string(line_of(r.offset)) + ": malformed XML: " + r.description());
}

int XmlDocument::line_of(ptrdiff_t offset) const {
  auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), static_cast<size_t>(std::max<ptrdiff_t>(offset, 0)));
  return static_cast<int>(it - line_starts_.begin());
}

std::string XmlDocument::where(const pugi::xml_node& node) const {
  std::string element = std::string("<") + node.name();
  if (const char* n = node.attribute("name").value(); *n) element += std::string(" name=\"") + n + "\"";
  return origin_ + ":" + std::to_string(line_of(node.offset_debug())) + ": " + element + ">";
}

void XmlDocument::fail(const pugi::xml_node& node, const std::string& what) const {
  throw Error(where(node) + ": " + what);
}

std::vector<double> XmlDocument::parse_numbers(const pugi::xml_node& node, const std::string& text) const {
  std::vector<double> out;
  const char* p = text.c_str();
  while (*p) {
    while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r' || *p == ',') ++p;
    if (!*p) break;
    const char* start = p;
    while (*p && *p != ' ' && *p != '\t' && *p != '\n' && *p != '\r' && *p != ',') ++p;
    std::string token(start, p);
    std::string lower = token;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (lower == "inf" || lower == "+inf" || lower == "infinity") { out.push_back(INFINITY); continue; }
    if (lower == "-inf" || lower == "-infinity") { out.push_back(-INFINITY); continue; }
    if (lower == "nan") fail(node, "value \"" + excerpt(token) + "\" is not a number");
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    if (end == token.c_str() || *end) fail(node, "value \"" + excerpt(token) + "\" is not a number");
    out.push_back(v);
  }
  return out;
}

std::vector<double> XmlDocument::numbers(const pugi::xml_node& owner, const char* property) const {
  const pugi::xml_node n = owner.child(property);
  return n ? parse_numbers(n, n.text().get()) : std::vector<double>{};
}

double XmlDocument::number(const pugi::xml_node& owner, const char* property, double fallback) const {
  const pugi::xml_node n = owner.child(property);
  if (!n) return fallback;
  const auto v = parse_numbers(n, n.text().get());
  if (v.size() != 1) fail(n, "must hold one number");
  return v[0];
}

double XmlDocument::required_number(const pugi::xml_node& owner, const char* property) const {
  if (!owner.child(property)) fail(owner, std::string("<") + property + "> is required");
  return number(owner, property, 0.0);
}

Vec3 XmlDocument::vec3(const pugi::xml_node& owner, const char* property, Vec3 fallback) const {
  const pugi::xml_node n = owner.child(property);
  if (!n) return fallback;
  const auto v = parse_numbers(n, n.text().get());
  if (v.size() != 3) fail(n, "must hold three numbers");
  return {v[0], v[1], v[2]};
}

bool XmlDocument::boolean(const pugi::xml_node& owner, const char* property, bool fallback) const {
  const pugi::xml_node n = owner.child(property);
  if (!n) return fallback;
  std::string t = n.text().get();
  t.erase(std::remove_if(t.begin(), t.end(), [](unsigned char c) { return std::isspace(c) != 0; }), t.end());
  if (t == "true" || t == "1") return true;
  if (t == "false" || t == "0" || t.empty()) return false;
  fail(n, "\"" + excerpt(t) + "\" is not true or false");
}

std::string XmlDocument::text(const pugi::xml_node& owner, const char* property) const {
  std::string t = owner.child(property).text().get();
  const auto b = t.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return t.substr(b, t.find_last_not_of(" \t\r\n") - b + 1);
}

std::vector<pugi::xml_node> set_objects(const pugi::xml_node& set) {
  std::vector<pugi::xml_node> out;
  const pugi::xml_node objects = set.child("objects") ? set.child("objects") : set;
  for (pugi::xml_node c = objects.first_child(); c; c = c.next_sibling())
    if (c.type() == pugi::node_element && std::string(c.name()) != "groups") out.push_back(c);
  return out;
}

}  // namespace ahtsim::io::osim
