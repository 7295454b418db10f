#include "ahtsim/io/osim/osim_annotation.h"

#include <cstdlib>
#include <sstream>

#include "ahtsim/error.h"
#include "ahtsim/io/osim/osim_text.h"

namespace ahtsim::io::osim {
namespace {

std::string encode(const std::string& s) {
  std::string out;
  for (char ch : s) {
    if (ch == '%' || ch == '-' || ch == '\n' || ch == '\r') {
      char buf[4];
      std::snprintf(buf, sizeof buf, "%%%02X", static_cast<unsigned char>(ch));
      out += buf;
    } else {
      out += ch;
    }
  }
  return out;
}

std::string decode(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size()) {
      out += static_cast<char>(std::strtol(s.substr(i + 1, 2).c_str(), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, sep)) out.push_back(item);
  return out;
}

}  // namespace

Annotation read_annotation(const pugi::xml_node& model) {
  Annotation a;
  for (pugi::xml_node n = model.first_child(); n; n = n.next_sibling()) {
    if (n.type() != pugi::node_comment) continue;
    const std::string text = n.value();
    if (text.rfind("ahtsim:", 0) != 0) continue;
    const size_t eq = text.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = text.substr(7, eq - 7), value = decode(text.substr(eq + 1));
    if (key == "base_body") a.base_body = value;
    else if (key == "head_body") a.head_body = value;
    else if (key == "description") a.description = value;
    else if (key == "settle_duration_s") a.settle_duration_s = std::strtod(value.c_str(), nullptr);
    else if (key == "imu") {
      const auto f = split(value, ',');
      if (f.size() != 9) throw Error("ahtsim annotation imu=" + value + ": expected 9 fields");
      Imu s;
      s.name = f[0], s.body = f[1];
      for (int i = 0; i < 3; ++i) s.frame.position_m[i] = std::strtod(f[2 + i].c_str(), nullptr);
      for (int i = 0; i < 3; ++i) s.frame.orientation_rad[i] = std::strtod(f[5 + i].c_str(), nullptr);
      s.accelerometer_range_mps2 = std::strtod(f[8].c_str(), nullptr);
      a.imus.push_back(s);
    }
  }
  return a;
}

void write_annotation(pugi::xml_node model, const Model& m) {
  auto add = [&](const std::string& key, const std::string& value) {
    model.append_child(pugi::node_comment).set_value(("ahtsim:" + key + "=" + encode(value)).c_str());
  };
  add("base_body", m.base_body);
  add("head_body", m.head_body);
  if (!m.description.empty()) add("description", m.description);
  add("settle_duration_s", number_text(m.initial_state.settle_duration_s));
  for (const auto& s : m.imus)
    add("imu", s.name + "," + s.body + "," + number_text(s.frame.position_m[0]) + "," + number_text(s.frame.position_m[1]) +
                   "," + number_text(s.frame.position_m[2]) + "," + number_text(s.frame.orientation_rad[0]) + "," +
                   number_text(s.frame.orientation_rad[1]) + "," + number_text(s.frame.orientation_rad[2]) + "," +
                   number_text(s.accelerometer_range_mps2));
}

void apply_annotation_extras(const Annotation& a, Model& m) {
  for (const auto& s : a.imus) m.imus.push_back(s);
}

}  // namespace ahtsim::io::osim
