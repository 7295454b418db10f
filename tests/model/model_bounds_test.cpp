// What a model file may hold, checked when it is read (model/schema.h, validate.cpp): names
// that every output format can carry, and the physical upper bounds of the schema. Each
// refusal names the file, the field and the value; the bounds are checked against the
// shipped models and OpenSim's examples, which they must all admit.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "ahtsim/engine/engine.h"
#include "ahtsim/error.h"
#include "ahtsim/io/atomic_file.h"
#include "ahtsim/io/model_file.h"
#include "ahtsim/io/osim/osim_reader.h"
#include "ahtsim/model/schema.h"

namespace ahtsim {
namespace {

// The message of the Error that `read` throws ("" when it does not throw).
template <class F>
std::string refusal(F&& read) {
  try {
    read();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

std::string infant_text() { return io::format_model(io::load_model("infant-4.5mo")); }

// `text` with its first `from` replaced by `to` (the test fails when `from` is absent).
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "no '" << from << "' in the exported model";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

void expect_all(const std::string& message, std::initializer_list<std::string> needles) {
  ASSERT_FALSE(message.empty()) << "the model was accepted";
  for (const auto& n : needles) EXPECT_NE(message.find(n), std::string::npos) << "no '" << n << "' in: " << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << "a one-line message: " << message;
}

TEST(ModelBounds, AContactStiffnessOf1e300IsRefusedAtReading) {
  const std::string text = replaced(infant_text(), "value = 13000000.0", "value = 1e300");
  expect_all(refusal([&] { io::parse_model(text, "stiff.toml"); }),
             {"stiff.toml", "stiffness_Pa", "1e+300", "at most 1e+12 Pa", "diamond"});
}

TEST(ModelBounds, ASettleDurationOf1e9sIsRefusedAtReading) {
  const std::string text = replaced(infant_text(), "settle_duration_s = { value = 2.0", "settle_duration_s = { value = 1e9");
  expect_all(refusal([&] { io::parse_model(text, "slow.toml"); }),
             {"slow.toml", "initial_state.settle_duration_s", "1000000000", "at most 10000 s"});
}

TEST(ModelBounds, TheSettleBoundIsTheEnginesLongestRun) {
  for (const auto& f : schema::initial_state_fields())
    if (std::string(f.key) == "settle_duration_s") EXPECT_EQ(f.max, kMaxRunDuration_s);
}

TEST(ModelBounds, MassesJustAboveTheBoundAreRefusedAndAtItAccepted) {
  const std::string text = infant_text();
  const std::string key = "value = 2.29";  // the head mass parameter (kg)
  expect_all(refusal([&] { io::parse_model(replaced(text, key, "value = 10001.0"), "heavy.toml"); }),
             {"heavy.toml", "mass_kg", "10001", "at most 10000 kg"});
  EXPECT_EQ(refusal([&] { io::parse_model(replaced(text, key, "value = 10000.0"), "heavy.toml"); }), "");
}

TEST(ModelBounds, EveryShippedModelIsWithinTheBounds) {
  for (const char* name : {"infant-newborn", "infant-4.5mo", "infant-12mo", "lamb1", "lamb2", "lamb5", "lamb6",
                           "phantom-200g", "phantom-400g"})
    EXPECT_EQ(refusal([&] { io::load_model(name); }), "") << name;
}

TEST(ModelBounds, AnOsimContactStiffnessOf1e300IsRefusedAtReading) {
  const std::string path = std::string(AHTSIM_SHARED_DATA_DIR) + "/opensim-models/bouncing_block.osim";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent (../shared/data not checked out)";
  const std::string text = replaced(io::read_text_file(path), "<stiffness>100000000</stiffness>", "<stiffness>1e300</stiffness>");
  expect_all(refusal([&] { io::parse_osim(text, "block.osim"); }), {"block.osim", "stiffness_Pa", "1e+300", "at most"});
}

TEST(ModelNames, NamesNoFileFormatCanCarryAreRefusedNamingFileFieldAndName) {
  const std::string text = infant_text();
  // TOML basic strings: \n and \t are the control characters themselves.
  expect_all(refusal([&] { io::parse_model(replaced(text, "name = 'head'", "name = \"head\\nbody\""), "nl.toml"); }),
             {"nl.toml", "bodies", "\"head\\nbody\"", "control character", "CSV headers"});
  expect_all(refusal([&] { io::parse_model(replaced(text, "name = 'head'", "name = \"he\\tad\""), "tab.toml"); }),
             {"tab.toml", "bodies", "\"he\\tad\"", "control character"});
  expect_all(refusal([&] { io::parse_model(replaced(text, "name = 'head'", "name = \"head,neck\""), "comma.toml"); }),
             {"comma.toml", "bodies", "\"head,neck\"", "comma"});
  expect_all(refusal([&] { io::parse_model(replaced(text, "name = 'head'", "name = 'he\"ad'"), "quote.toml"); }),
             {"quote.toml", "bodies", "double quote"});
  expect_all(refusal([&] { io::parse_model(replaced(text, "name = 'head'", "name = \"\""), "empty.toml"); }),
             {"empty.toml", "bodies", "is empty"});
}

TEST(ModelNames, ACoordinateNameWithANewlineIsRefused) {
  const Model m = io::load_model("infant-4.5mo");
  ASSERT_FALSE(m.joints.empty());
  ASSERT_FALSE(m.joints[0].coordinates.empty());
  const std::string q = m.joints[0].coordinates[0].name;
  const std::string text = replaced(infant_text(), "name = '" + q + "'", "name = \"" + q + "\\n\"");
  expect_all(refusal([&] { io::parse_model(text, "q.toml"); }),
             {"q.toml", "joints." + m.joints[0].name + ".coordinates", "\"" + q + "\\n\"", "control character"});
}

TEST(ModelNames, AnOsimNameWithACommaIsRefused) {
  const std::string path = std::string(AHTSIM_SHARED_DATA_DIR) + "/opensim-models/double_pendulum.osim";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent (../shared/data not checked out)";
  const std::string text = replaced(io::read_text_file(path), "<Coordinate name=\"q1\">", "<Coordinate name=\"q,1\">");
  expect_all(refusal([&] { io::parse_osim(text, "pendulum.osim"); }), {"pendulum.osim", "\"q,1\"", "comma"});
}

TEST(ModelNames, NameProblemAcceptsWhatOpenSimNamesUse) {
  for (const char* ok : {"r_humerus", "C0-C2", "head (skull)", "pelvis.1", "ground/offset"})
    EXPECT_EQ(schema::name_problem(ok), "") << ok;
  EXPECT_NE(schema::name_problem(std::string("a\0b", 3)), "");
  EXPECT_NE(schema::name_problem("a\x7f"), "");
  EXPECT_NE(schema::name_problem("a\r"), "");
}

}  // namespace
}  // namespace ahtsim
