// CSV time series: parsing, exact round trip, planar-pose units, and error messages that
// name the file, the column, the 1-based line and the offending text.
#include "ahtsim/io/csv_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "ahtsim/error.h"
#include "io/temp_file.h"

using ahtsim::TimeSeries;
using ahtsim::io::format_csv;
using ahtsim::io::parse_csv_time_series;
using ahtsim::io::read_csv_time_series;
using ahtsim::io::read_planar_pose_csv;
using ahtsim::io::write_csv;
using ahtsim_test::error_of;
using ahtsim_test::TempFile;

namespace {

constexpr double kPi = 3.14159265358979323846;

// The error reading `text` from a file, which must name the file, `column` and `line`.
void expect_error(const std::string& text, const std::string& column, int line,
                  const std::string& bad_text) {
  const TempFile f("bad.csv", text);
  const std::string msg = error_of([&] { read_csv_time_series(f.path()); });
  EXPECT_NE(msg.find(f.path() + ":" + std::to_string(line) + ":"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'" + column + "'"), std::string::npos) << msg;
  EXPECT_NE(msg.find(bad_text), std::string::npos) << msg;
}

}  // namespace

TEST(CsvFile, ParsesHeaderUnitsCommentsAndRows) {
  const std::string text =
      "# measured on the rig\r\n"
      "x [mm], time [s] ,flag,pitch[rad]\r\n"
      "\n"
      "1.5, 0.0, 7, -0.25\r\n"
      "  # a comment between rows\n"
      "+2e1,0.01,8,1e-3\n";
  const TimeSeries ts = parse_csv_time_series(text, "mem");
  ASSERT_EQ(ts.rows(), 2u);
  EXPECT_EQ(ts.time_s[0], 0.0);
  EXPECT_EQ(ts.time_s[1], 0.01);
  ASSERT_EQ(ts.columns.size(), 3u);
  EXPECT_EQ(ts.columns[0].name, "x");
  EXPECT_EQ(ts.columns[0].unit, "mm");
  EXPECT_EQ(ts.columns[1].name, "flag");
  EXPECT_EQ(ts.columns[1].unit, "");
  EXPECT_EQ(ts.columns[2].name, "pitch");
  EXPECT_EQ(ts.columns[2].unit, "rad");
  EXPECT_EQ(ts.columns[0].values, (std::vector<double>{1.5, 20.0}));
  EXPECT_EQ(ts.columns[2].values, (std::vector<double>{-0.25, 1e-3}));
}

TEST(CsvFile, OtherTimeColumnName) {
  const TimeSeries ts = parse_csv_time_series("t,a\n1,2\n3,4\n", "mem", "t");
  EXPECT_EQ(ts.time_s, (std::vector<double>{1, 3}));
  EXPECT_EQ(ts.find("a"), 0);
}

TEST(CsvFile, FormatsHeaderAndShortestNumbers) {
  TimeSeries ts;
  ts.time_s = {0.0, 0.1};
  ts.columns = {{"x", "m", {1.5, -3.0}}, {"flag", "", {2.0, 1e-7}}};
  EXPECT_EQ(format_csv(ts), "time [s],x [m],flag\n0,1.5,2\n0.1,-3,1e-07\n");
}

TEST(CsvFile, RoundTripsExactly) {
  TimeSeries ts;
  ts.time_s = {-1.0, 0.1, 1.0 / 3.0, 2.0};
  ts.columns = {{"omega", "rad/s", {1.0 / 7.0, 5e-324, -2.5e17, 0.30000000000000004}},
                {"alpha", "rad/s²", {std::sqrt(2.0), -0.0, 1e-300, 123456789.123456789}}};
  const TempFile f("round.csv");
  write_csv(ts, f.path());
  const TimeSeries back = read_csv_time_series(f.path());
  EXPECT_EQ(back.time_s, ts.time_s);
  ASSERT_EQ(back.columns.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back.columns[i].name, ts.columns[i].name);
    EXPECT_EQ(back.columns[i].unit, ts.columns[i].unit);
    EXPECT_EQ(back.columns[i].values, ts.columns[i].values);
  }
}

TEST(CsvFile, ErrorsNameFileColumnLineAndText) {
  expect_error("# c\nx,y\n1,2\n", "time", 2, "no such column");
  expect_error("time,x,y\n0,1,2\n0.1,1,abc\n", "y", 3, "'abc'");
  expect_error("time,x,y\n0,1,2\n0.1,nan,2\n", "x", 3, "'nan'");
  expect_error("time,x,y\n0,1,2\n0.1,,2\n", "x", 3, "''");
  // Too few, too many cells: counted, the line not repeated (io/text_fields.h, excerpt).
  expect_error("time,x,y\n0,1,2\n0.1,1\n", "y", 3, "2 cells for 3 columns");
  expect_error("time,x,y\n0,1,2\n0.1,1,2,3\n", "y", 3, "4 cells for 3 columns");
  expect_error("time,x\n0,1\n0.2,1\n# c\n0.2,1\n", "time", 5, "'0.2'");  // repeated time
  expect_error("time,x\n0,1\n-0.5,1\n", "time", 3, "'-0.5'");            // decreasing
  expect_error("time,x [m,y\n0,1,2\n", "x", 1, "'x [m'");                // malformed unit
  expect_error("time,x,x\n0,1,2\n", "x", 1, "twice");
  expect_error("time [ms],x\n0,1\n", "time", 1, "'ms'");
  expect_error("# only a comment\ntime [s],x\n", "time", 2, "no data rows");
}

TEST(CsvFile, EmptyFileIsAnError) {
  for (const std::string text : {"", "# just\n\n# comments\n"}) {
    const TempFile f("empty.csv", text);
    const std::string msg = error_of([&] { read_csv_time_series(f.path()); });
    EXPECT_NE(msg.find(f.path() + ":1:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("empty"), std::string::npos) << msg;
  }
  const std::string missing = error_of([] { read_csv_time_series("/nonexistent/none.csv"); });
  EXPECT_NE(missing.find("/nonexistent/none.csv"), std::string::npos) << missing;
}

TEST(CsvFile, RefusesToWriteWhatItCouldNotReadBack) {
  TimeSeries ts;
  ts.time_s = {0.0, 1.0};
  ts.columns = {{"x", "m", {1.0}}};
  EXPECT_NE(error_of([&] { format_csv(ts); }).find("'x'"), std::string::npos);
  ts.columns = {{"x", "m", {1.0, std::numeric_limits<double>::quiet_NaN()}}};
  EXPECT_NE(error_of([&] { format_csv(ts); }).find("row 2"), std::string::npos);
  ts.columns = {{"a,b", "", {1.0, 2.0}}};
  EXPECT_THROW(format_csv(ts), ahtsim::Error);
  ts.columns = {{"time", "", {1.0, 2.0}}};
  EXPECT_THROW(format_csv(ts), ahtsim::Error);
  ts.columns = {{"x", "m]", {1.0, 2.0}}};
  EXPECT_THROW(format_csv(ts), ahtsim::Error);
  ts.columns = {{"x", "", {1.0, 2.0}}, {"x", "", {1.0, 2.0}}};
  EXPECT_THROW(format_csv(ts), ahtsim::Error);
  ts.columns = {};
  ts.time_s = {1.0, 1.0};
  EXPECT_THROW(format_csv(ts), ahtsim::Error);
}

TEST(CsvFile, PlanarPoseConvertsUnitsToSi) {
  const TempFile f("pose.csv",
                   "time [s],pitch [deg],marker,y [mm],x\n"
                   "0,90,5,250,0.5\n"
                   "0.01,-45,6,-1000,0.25\n");
  const TimeSeries ts = read_planar_pose_csv(f.path());
  ASSERT_EQ(ts.columns.size(), 3u);
  EXPECT_EQ(ts.columns[0].name, "x_m");
  EXPECT_EQ(ts.columns[1].name, "y_m");
  EXPECT_EQ(ts.columns[2].name, "pitch_rad");
  EXPECT_EQ(ts.columns[0].unit, "m");
  EXPECT_EQ(ts.columns[2].unit, "rad");
  EXPECT_EQ(ts.columns[0].values, (std::vector<double>{0.5, 0.25}));
  EXPECT_NEAR(ts.columns[1].values[0], 0.25, 1e-15);
  EXPECT_NEAR(ts.columns[1].values[1], -1.0, 1e-15);
  EXPECT_NEAR(ts.columns[2].values[0], kPi / 2, 1e-15);
  EXPECT_NEAR(ts.columns[2].values[1], -kPi / 4, 1e-15);
  EXPECT_EQ(ts.time_s, (std::vector<double>{0.0, 0.01}));
}

TEST(CsvFile, PlanarPoseRejectsMissingColumnsAndOtherUnits) {
  const TempFile cm("cm.csv", "# header on line 2\ntime,x [cm],y,pitch\n0,1,2,3\n");
  std::string msg = error_of([&] { read_planar_pose_csv(cm.path()); });
  EXPECT_NE(msg.find(cm.path() + ":2:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'x'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'cm'"), std::string::npos) << msg;
  const TempFile grad("grad.csv", "time,x,y,pitch [grad]\n0,1,2,3\n");
  msg = error_of([&] { read_planar_pose_csv(grad.path()); });
  EXPECT_NE(msg.find("'pitch'"), std::string::npos) << msg;
  const TempFile none("none.csv", "time,x,y\n0,1,2\n");
  msg = error_of([&] { read_planar_pose_csv(none.path()); });
  EXPECT_NE(msg.find(none.path() + ":1:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'pitch'"), std::string::npos) << msg;
}
