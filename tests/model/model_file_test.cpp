// Model files: the shipped reference models load, carry their sources, and survive
// write → read losslessly; bad files give errors naming the file, line and field.
#include "ahtsim/io/model_file.h"

#include <gtest/gtest.h>

#include "ahtsim/error.h"
#include "ahtsim/io/embedded_files.h"
#include "ahtsim/model/fields.h"

namespace ahtsim::io {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_model(text, "bad.toml");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// A minimal valid model to mutate in the error tests.
const char* kSmall = R"(format = "ahtsim-model/1"
name = "small"
base_body = "torso"
head_body = "head"
[parameters.m]
value = 2.0
[[bodies]]
name = "torso"
mass_kg = 1.0
inertia_kgm2 = { Ixx = 1.0, Iyy = 1.0, Izz = 1.0 }
[[bodies]]
name = "head"
mass_kg = "m"
inertia_kgm2 = { Ixx = 0.01, Iyy = 0.01, Izz = 0.01 }
[[joints]]
name = "neck"
parent = "torso"
child = "head"
[[joints.coordinates]]
name = "neck_angle"
axis = "rotation_z"
)";

TEST(ModelFile, ReferenceModelsLoadWithTheirNumbers) {
  const Model m = load_model("infant-4.5mo");
  EXPECT_EQ(m.bodies.size(), 9u);
  EXPECT_EQ(m.joints.size(), 8u);
  EXPECT_EQ(m.laws.size(), 8u);
  EXPECT_EQ(m.pairs.size(), 2u);
  EXPECT_DOUBLE_EQ(m.bodies[m.head_index].mass_kg, 2.29);  // thesis Table 6.6
  EXPECT_DOUBLE_EQ(m.surfaces[m.find_surface("chest")].stiffness_Pa, 13e6);
  const Model nb = load_model("infant-newborn");
  EXPECT_DOUBLE_EQ(nb.bodies[nb.head_index].mass_kg, 1.0);  // thesis Table 6.8
  EXPECT_DOUBLE_EQ(std::get<ExponentialLaw>(nb.laws.back().law).B_flexion_per_rad, 0.25);
  const Model y1 = load_model("infant-12mo");
  EXPECT_DOUBLE_EQ(y1.bodies[y1.find_body("T1")].mass_kg, 0.06);
}

TEST(ModelFile, EveryNumberOfTheReferenceModelsHasASource) {
  for (const std::string& name : embedded_names("models")) {
    const Model m = load_model(name);
    for (const auto& p : m.parameters) EXPECT_FALSE(p.source.empty()) << name << " parameter " << p.name;
    // A field is sourced when it is bound to a sourced parameter, carries its own source,
    // belongs to a sourced table, or is a structural zero/default.
    for_each_field(m, [&](const std::string& path, double v) {
      if (binding_of(m, path) || v == 0.0 || path.find("range_") != std::string::npos) return;
      bool sourced = false;
      for (std::string p = path; !p.empty(); p = p.substr(0, p.find_last_of(".[") == std::string::npos ? 0 : p.find_last_of(".[")))
        if (m.sources.count(p)) sourced = true;
      EXPECT_TRUE(sourced) << name << ": " << path << " = " << v << " has no source";
    });
  }
}

TEST(ModelFile, WriteReadIsLossless) {
  for (const std::string& name : embedded_names("models")) {
    const Model a = load_model(name);
    const std::string text = format_model(a);
    const Model b = parse_model(text, "roundtrip.toml");
    EXPECT_EQ(format_model(b), text) << name;
    std::vector<std::pair<std::string, double>> fa, fb;
    for_each_field(a, [&](const std::string& p, double v) { fa.emplace_back(p, v); });
    for_each_field(b, [&](const std::string& p, double v) { fb.emplace_back(p, v); });
    EXPECT_EQ(fa, fb) << name;
    EXPECT_EQ(a.sources, b.sources);
    ASSERT_EQ(a.parameters.size(), b.parameters.size());
    for (size_t i = 0; i < a.parameters.size(); ++i) {
      EXPECT_EQ(a.parameters[i].name, b.parameters[i].name);
      EXPECT_EQ(a.parameters[i].value, b.parameters[i].value);
      EXPECT_EQ(a.parameters[i].source, b.parameters[i].source);
      EXPECT_EQ(a.parameters[i].standard_deviation, b.parameters[i].standard_deviation);
      auto ta = a.parameters[i].targets, tb = b.parameters[i].targets;
      std::sort(ta.begin(), ta.end()), std::sort(tb.begin(), tb.end());
      EXPECT_EQ(ta, tb);
    }
  }
}

TEST(ModelFile, SetValueChangesParameterAndBoundFields) {
  Model m = load_model("infant-4.5mo");
  set_value(m, "damping", 0.35);
  for (const auto& l : m.laws) EXPECT_DOUBLE_EQ(std::get<ExponentialLaw>(l.law).damping_Nms_per_rad, 0.35);
  set_value(m, "laws.C2C0_passive.damping_Nms_per_rad", 0.1);  // one field, unbound from damping
  EXPECT_DOUBLE_EQ(std::get<ExponentialLaw>(m.laws.back().law).damping_Nms_per_rad, 0.1);
  set_value(m, "damping", 0.5);
  EXPECT_DOUBLE_EQ(std::get<ExponentialLaw>(m.laws.back().law).damping_Nms_per_rad, 0.1);
  EXPECT_DOUBLE_EQ(std::get<ExponentialLaw>(m.laws.front().law).damping_Nms_per_rad, 0.5);
  try {
    set_value(m, "dampnig", 1.0);
    FAIL() << "unknown name accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("dampnig"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("damping"), std::string::npos);  // lists the parameters
  }
}

TEST(ModelFile, SmallModelParses) { EXPECT_EQ(error_of(kSmall), ""); }

TEST(ModelFile, BadInputNamesFileLineAndField) {
  auto replace = [](std::string s, const std::string& a, const std::string& b) {
    s.replace(s.find(a), a.size(), b);
    return s;
  };
  struct Case {
    std::string text;
    std::vector<std::string> must_contain;
  };
  const std::vector<Case> cases = {
      {replace(kSmall, "mass_kg = 1.0", "mass_kg = -1.0"), {"bad.toml", "bodies.torso.mass_kg", "-1", "positive"}},
      {replace(kSmall, "mass_kg = 1.0\n", ""), {"bad.toml", "mass_kg", "required"}},
      {replace(kSmall, "mass_kg = 1.0", "mass_kg = \"mass\""), {"bad.toml:9", "mass", "not a parameter"}},
      {replace(kSmall, "mass_kg = 1.0", "mass_kg = 1.0\ncolour = 1.0"), {"bad.toml:10", "colour", "unknown key"}},
      {replace(kSmall, "child = \"head\"", "child = \"hed\""), {"joints.neck.child", "hed", "no body"}},
      {replace(kSmall, "axis = \"rotation_z\"", "axis = \"twist\""), {"bad.toml:21", "twist"}},
      {replace(kSmall, "Iyy = 0.01, Izz = 0.01", "Iyy = 0.01, Izz = 0.05"), {"inertia_kgm2", "triangle"}},
      {replace(kSmall, "[[joints]]", "[[joints]"), {"bad.toml:15", "malformed TOML"}},
      {replace(kSmall, "ahtsim-model/1", "ahtsim-model/9"), {"bad.toml:1", "format"}},
  };
  for (const auto& c : cases) {
    const std::string e = error_of(c.text);
    ASSERT_FALSE(e.empty()) << "accepted:\n" << c.text;
    for (const auto& s : c.must_contain) EXPECT_NE(e.find(s), std::string::npos) << "'" << s << "' not in: " << e;
  }
}

}  // namespace
}  // namespace ahtsim::io
