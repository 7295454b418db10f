// Overrides in the outputs' provenance: after `simulate --set damping=0.3` (and a field path,
// and a shake option) summary.json records each override with the value it replaced — checked
// against the shipped model and shaker files read here with toml++, not through ahtsim — and
// the embedded model text never attributes the new value to the replaced value's source.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "support/run_command.h"
#include "support/temp_dir_test.h"

namespace {

namespace fs = std::filesystem;

class OverrideProvenance : public ahtsim::testing::TempDirTest {
 protected:
  OverrideProvenance() : TempDirTest("override") {}
  nlohmann::json summary_of(const std::string& args) const {
    const auto r = ahtsim::testing::run_cli("simulate " + args + " --duration 0.2 --out " + (dir_ / "out").string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    std::ifstream in(dir_ / "out" / "summary.json");
    return nlohmann::json::parse(in);
  }
};

const nlohmann::json* find_override(const nlohmann::json& summary, const std::string& field) {
  for (const auto& o : summary.at("provenance").at("overrides"))
    if (o.at("field") == field) return &o;
  return nullptr;
}

TEST_F(OverrideProvenance, SetParameterIsRecordedWithTheValueItReplaced) {
  const toml::table shipped = toml::parse_file(std::string(AHTSIM_SOURCE_DIR) + "/models/infant-4.5mo.toml");
  const double shipped_damping = shipped["parameters"]["damping"]["value"].value<double>().value();
  const std::string shipped_source = shipped["parameters"]["damping"]["source"].value<std::string>().value();
  ASSERT_NE(shipped_damping, 0.3);

  const nlohmann::json j = summary_of("--set damping=0.3");
  const nlohmann::json* o = find_override(j, "damping");
  ASSERT_NE(o, nullptr) << j.at("provenance").dump(2);
  EXPECT_EQ(o->at("value").get<double>(), 0.3);
  EXPECT_EQ(o->at("replaced_value").get<double>(), shipped_damping);
  EXPECT_EQ(o->at("replaced_source").get<std::string>(), shipped_source);
  EXPECT_EQ(o->at("origin").get<std::string>(), "--set");

  // The model as run: damping 0.3, its source the override, not the thesis's table.
  const toml::table ran = toml::parse(j.at("model").at("model_file").get<std::string>());
  EXPECT_EQ(ran["parameters"]["damping"]["value"].value<double>().value(), 0.3);
  const std::string source = ran["parameters"]["damping"]["source"].value<std::string>().value();
  EXPECT_NE(source, shipped_source);
  EXPECT_EQ(source.rfind("override --set damping=0.3 (replaced ", 0), 0u) << source;
  EXPECT_NE(source.find(shipped_source), std::string::npos) << source;  // named only as what was replaced
}

TEST_F(OverrideProvenance, SetFieldPathMarksThatFieldAsOverridden) {
  const toml::table shipped = toml::parse_file(std::string(AHTSIM_SOURCE_DIR) + "/models/infant-4.5mo.toml");
  double shipped_k = 0;
  // The law's k_flexion_Nm, as the shipped file gives it (a number or a parameter name).
  for (const auto& law : *shipped["laws"].as_array()) {
    const auto& t = *law.as_table();
    if (t["name"].value<std::string>() != "C2C0_passive") continue;
    if (auto v = t["k_flexion_Nm"].value<double>()) shipped_k = *v;
    else shipped_k = shipped["parameters"][t["k_flexion_Nm"].value<std::string>().value()]["value"].value<double>().value();
  }
  ASSERT_GT(shipped_k, 0);
  const nlohmann::json j = summary_of("--set laws.C2C0_passive.k_flexion_Nm=0.005");
  const nlohmann::json* o = find_override(j, "laws.C2C0_passive.k_flexion_Nm");
  ASSERT_NE(o, nullptr) << j.at("provenance").dump(2);
  EXPECT_EQ(o->at("replaced_value").get<double>(), shipped_k);
  const toml::table ran = toml::parse(j.at("model").at("model_file").get<std::string>());
  bool found = false;
  for (const auto& law : *ran["laws"].as_array()) {
    const auto& t = *law.as_table();
    if (t["name"].value<std::string>() != "C2C0_passive") continue;
    found = true;
    EXPECT_EQ(t["k_flexion_Nm"]["value"].value<double>().value_or(0), 0.005);
    const std::string source = t["k_flexion_Nm"]["source"].value<std::string>().value_or("");
    EXPECT_EQ(source.rfind("override --set laws.C2C0_passive.k_flexion_Nm=0.005 (replaced ", 0), 0u) << source;
  }
  EXPECT_TRUE(found);
}

TEST_F(OverrideProvenance, ShakeOptionsReplacingTheShakerFileAreRecorded) {
  const toml::table shaker = toml::parse_file(std::string(AHTSIM_SOURCE_DIR) + "/shakers/adult-male-50th.toml");
  const double shipped_f = shaker["shakes"]["arc"]["frequency_hz"].value<double>().value();
  const nlohmann::json j = summary_of("--frequency 3");
  const nlohmann::json* o = find_override(j, "shake.frequency_hz");
  ASSERT_NE(o, nullptr) << j.at("provenance").dump(2);
  EXPECT_EQ(o->at("value").get<double>(), 3.0);
  EXPECT_EQ(o->at("replaced_value").get<double>(), shipped_f);
  EXPECT_EQ(o->at("origin").get<std::string>(), "--frequency");
  // No override given: an empty list, not a missing key.
  EXPECT_TRUE(summary_of("").at("provenance").at("overrides").empty());
}

}  // namespace
