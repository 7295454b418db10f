// OpenSim Storage (.sto/.mot): exact round trip, header variants, errors, and OpenSim's own
// reference outputs of the arm26 tutorial (values below were read from the files by eye).
#include "ahtsim/io/sto_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <limits>
#include <string>

#include "ahtsim/error.h"
#include "io/temp_file.h"

using ahtsim::TimeSeries;
using ahtsim::io::format_sto;
using ahtsim::io::parse_storage;
using ahtsim::io::read_sto;
using ahtsim::io::read_storage;
using ahtsim::io::write_sto;
using ahtsim_test::error_of;
using ahtsim_test::TempFile;

namespace {

std::string reference_file(const std::string& name) {
  return std::string(AHTSIM_SHARED_DATA_DIR) + "/opensim-models/reference/" + name;
}

#define SKIP_WITHOUT(path)                             \
  if (!std::filesystem::exists(path))                  \
  GTEST_SKIP() << "shared data file " << (path)        \
               << " is absent (../shared/data is not " \
                  "checked out here)"

void expect_monotonic(const TimeSeries& ts) {
  for (size_t r = 1; r < ts.rows(); ++r) EXPECT_GT(ts.time_s[r], ts.time_s[r - 1]) << r;
}

}  // namespace

TEST(StoFile, FormatsVersion1Header) {
  TimeSeries ts;
  ts.time_s = {0.0, 0.5};
  ts.columns = {{"q1", "rad", {0.25, -1.0}}, {"f", "N", {3.0, 1e-9}}};
  EXPECT_EQ(format_sto(ts, "ahtsim run", false),
            "ahtsim run\nversion=1\nnRows=2\nnColumns=3\ninDegrees=no\nendheader\n"
            "time\tq1\tf\n0\t0.25\t3\n0.5\t-1\t1e-09\n");
}

TEST(StoFile, RoundTripsExactly) {
  TimeSeries ts;
  ts.time_s = {-0.1, 1.0 / 3.0, 2.5};
  ts.columns = {{"neck_angle", "deg", {1.0 / 7.0, -0.0, 89.999999999999}},
                {"torque", "N·m", {5e-324, 1e300, -123.456}}};
  const TempFile f("round.sto");
  write_sto(ts, f.path(), "Run 1", true);
  const auto back = read_storage(f.path());
  EXPECT_EQ(back.name, "Run 1");
  ASSERT_TRUE(back.in_degrees.has_value());
  EXPECT_TRUE(*back.in_degrees);
  EXPECT_EQ(back.series.time_s, ts.time_s);
  ASSERT_EQ(back.series.columns.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back.series.columns[i].name, ts.columns[i].name);
    EXPECT_EQ(back.series.columns[i].unit, "");  // Storage files carry no units
    EXPECT_EQ(back.series.columns[i].values, ts.columns[i].values);
  }
  EXPECT_EQ(read_sto(f.path()).time_s, ts.time_s);
}

TEST(StoFile, ReadsOldHeaderVariants) {
  // SIMM-style header: "name …", datacolumns/datarows/range, no version or inDegrees, blank
  // lines, space-separated labels and CRLF line ends.
  const std::string text =
      "name walk_ik.mot\r\n"
      "datacolumns 3\r\n"
      "datarows 2\r\n"
      "range 0.5 0.6\r\n"
      "\r\n"
      "endheader\r\n"
      "\r\n"
      "time   hip  knee\r\n"
      "  0.5   1.0  -2\r\n"
      "  0.6   3.0  4e1\r\n"
      "\r\n";
  const auto s = parse_storage(text, "mem");
  EXPECT_EQ(s.name, "walk_ik.mot");
  EXPECT_FALSE(s.in_degrees.has_value());
  ASSERT_EQ(s.series.rows(), 2u);
  EXPECT_EQ(s.series.time_s, (std::vector<double>{0.5, 0.6}));
  ASSERT_EQ(s.series.columns.size(), 2u);
  EXPECT_EQ(s.series.columns[1].name, "knee");
  EXPECT_EQ(s.series.columns[1].values, (std::vector<double>{-2.0, 40.0}));
  // OpenSim 4 writes extra key=value lines and may leave a trailing tab on the label line.
  const auto v4 = parse_storage(
      "Forces\nversion=1\nOpenSimVersion=4.4\nDataType=double\ninDegrees=no\nendheader\n"
      "time\ta\t\n0\t1\n",
      "mem");
  EXPECT_EQ(v4.name, "Forces");
  EXPECT_EQ(v4.in_degrees, std::optional<bool>(false));
  EXPECT_EQ(v4.series.columns.size(), 1u);
}

TEST(StoFile, ErrorsNameFileColumnLineAndText) {
  const std::string head = "n\nversion=1\nendheader\ntime\tq\tu\n";  // data from line 5
  struct Case {
    std::string text, column, where, bad;
  } cases[] = {
      {head + "0\t1\t2\n0.1\t1\tx7\n", "u", ":6:", "'x7'"},
      {head + "0\t1\t2\n0.1\tnan\t2\n", "q", ":6:", "'nan'"},
      {head + "0\t1\t2\n0.1\t1\n", "u", ":6:", "2 values for 3"},
      {head + "0\t1\t2\n0\t1\t2\n", "time", ":6:", "'0'"},
      {"n\nnRows=3\nendheader\ntime\tq\n0\t1\n", "", ":2:", "3 rows"},
      {"n\nnColumns=2\nendheader\ntime\tq\tu\n0\t1\t2\n", "", ":2:", "2 columns"},
      {"n\ninDegrees=maybe\nendheader\ntime\n", "", ":2:", "'maybe'"},
      {"n\nendheader\nframe\tq\n0\t1\n", "time", ":3:", "frame"},
      {"n\nendheader\ntime\tq\tq\n0\t1\t1\n", "q", ":3:", "twice"},
  };
  for (const Case& c : cases) {
    const TempFile f("bad.sto", c.text);
    const std::string msg = error_of([&] { read_sto(f.path()); });
    EXPECT_NE(msg.find(f.path() + c.where), std::string::npos) << msg;
    if (!c.column.empty()) {
      EXPECT_NE(msg.find("'" + c.column + "'"), std::string::npos) << msg;
    }
    EXPECT_NE(msg.find(c.bad), std::string::npos) << msg;
  }
  const TempFile none("none.sto", "time\tq\n0\t1\n");
  EXPECT_NE(error_of([&] { read_sto(none.path()); }).find("endheader"), std::string::npos);
}

TEST(StoFile, RefusesToWriteInconsistentData) {
  TimeSeries ts;
  ts.time_s = {0.0, 1.0};
  ts.columns = {{"q", "rad", {1.0, 2.0}}};
  EXPECT_NO_THROW(format_sto(ts, "ok", false));
  EXPECT_NE(error_of([&] { format_sto(ts, "deg?", true); }).find("'q'"), std::string::npos);
  ts.columns[0].unit = "deg";
  EXPECT_THROW(format_sto(ts, "rad?", false), ahtsim::Error);
  ts.columns[0].unit = "";
  EXPECT_THROW(format_sto(ts, "", false), ahtsim::Error);
  EXPECT_THROW(format_sto(ts, "a=b", false), ahtsim::Error);
  ts.columns[0].name = "two words";
  EXPECT_THROW(format_sto(ts, "n", false), ahtsim::Error);
  ts.columns[0] = {"q", "", {1.0, std::numeric_limits<double>::infinity()}};
  EXPECT_THROW(format_sto(ts, "n", false), ahtsim::Error);
  ts.columns[0] = {"q", "", {1.0}};
  EXPECT_THROW(format_sto(ts, "n", false), ahtsim::Error);
}

TEST(StoFile, ReadsOpenSimInverseKinematicsMot) {
  const std::string path = reference_file("arm26_InverseKinematics.mot");
  SKIP_WITHOUT(path);
  // Header: "Coordinates", version=1, nRows=121, nColumns=3, inDegrees=yes, two free-text
  // lines and blank lines, endheader; labels time r_shoulder_elev r_elbow_flex.
  // First row:  0.00000000  -0.03394423  -0.05440752
  // Last row:   1.00000000  -0.03549721  90.17066638
  const auto s = read_storage(path);
  EXPECT_EQ(s.name, "Coordinates");
  EXPECT_EQ(s.in_degrees, std::optional<bool>(true));
  ASSERT_EQ(s.series.rows(), 121u);
  ASSERT_EQ(s.series.columns.size(), 2u);
  EXPECT_EQ(s.series.columns[0].name, "r_shoulder_elev");
  EXPECT_EQ(s.series.columns[1].name, "r_elbow_flex");
  EXPECT_EQ(s.series.time_s.front(), 0.0);
  EXPECT_EQ(s.series.columns[0].values.front(), -0.03394423);
  EXPECT_EQ(s.series.columns[1].values.front(), -0.05440752);
  EXPECT_EQ(s.series.time_s.back(), 1.0);
  EXPECT_EQ(s.series.columns[1].values.back(), 90.17066638);
  expect_monotonic(s.series);
}

TEST(StoFile, ReadsOpenSimInverseDynamicsSto) {
  const std::string path = reference_file("arm26_InverseDynamics_filtered.sto");
  SKIP_WITHOUT(path);
  // Header: "Inverse Dynamics", version=1, nRows=121, nColumns=3, inDegrees=no, endheader;
  // labels time r_shoulder_elev_moment r_elbow_flex_moment.
  // First row: -0.00000020  0.07203129  -0.00419195
  // Last row:   0.99999940  2.77471352   2.72541261
  const auto s = read_storage(path);
  EXPECT_EQ(s.name, "Inverse Dynamics");
  EXPECT_EQ(s.in_degrees, std::optional<bool>(false));
  ASSERT_EQ(s.series.rows(), 121u);
  ASSERT_EQ(s.series.columns.size(), 2u);
  EXPECT_EQ(s.series.columns[0].name, "r_shoulder_elev_moment");
  EXPECT_EQ(s.series.time_s.front(), -0.00000020);
  EXPECT_EQ(s.series.columns[0].values.front(), 0.07203129);
  EXPECT_EQ(s.series.columns[1].values.front(), -0.00419195);
  EXPECT_EQ(s.series.time_s.back(), 0.99999940);
  EXPECT_EQ(s.series.columns[0].values.back(), 2.77471352);
  expect_monotonic(s.series);
}

TEST(StoFile, ReadsOpenSimUnfilteredInverseDynamicsSto) {
  const std::string path = reference_file("arm26_InverseDynamics_unfiltered.sto");
  SKIP_WITHOUT(path);
  // First row: 0.00000000  0.19708056  0.05407205; last: 1.00000000  2.70424474  2.65928951.
  const TimeSeries ts = read_sto(path);
  ASSERT_EQ(ts.rows(), 121u);
  ASSERT_EQ(ts.columns.size(), 2u);
  EXPECT_EQ(ts.columns[0].values.front(), 0.19708056);
  EXPECT_EQ(ts.columns[1].values.back(), 2.65928951);
  expect_monotonic(ts);
}

TEST(StoFile, DescriptionLinesGoBeforeEndheaderAndReadBack) {
  TimeSeries ts;
  ts.time_s = {0.0, 0.5};
  ts.columns = {{"r_elbow_flex", "deg", {1.5, 2.5}}};
  const std::string text = format_sto(ts, "Coordinates", true, {"", "Units are S.I. units (second, meters, Newtons, ...)", "Angles are in degrees."});
  EXPECT_EQ(text,
            "Coordinates\nversion=1\nnRows=2\nnColumns=2\ninDegrees=yes\n\nUnits are S.I. units (second, meters, Newtons, ...)\n"
            "Angles are in degrees.\nendheader\ntime\tr_elbow_flex\n0\t1.5\n0.5\t2.5\n");
  const auto back = parse_storage(text, "mem.mot");
  EXPECT_EQ(back.name, "Coordinates");
  EXPECT_EQ(back.series.columns[0].values, ts.columns[0].values);
  EXPECT_NE(error_of([&] { format_sto(ts, "x", true, {"a=b"}); }).find("description line 'a=b'"), std::string::npos);
  EXPECT_NE(error_of([&] { format_sto(ts, "x", true, {"endheader"}); }).find("description line"), std::string::npos);
}
