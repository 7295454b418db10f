// IMU recordings from CSV: the column mapping, unit conversion to SI, time-window selection,
// and errors for bad data that name the file, the column and the line (row).
#include "ahtsim/io/imu_csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ahtsim/error.h"
#include "io/temp_file.h"

using ahtsim::TimeSeries;
using ahtsim::io::ImuCsvMapping;
using ahtsim::io::parse_imu_column;
using ahtsim::io::read_imu_csv;
using ahtsim_test::error_of;
using ahtsim_test::TempFile;

namespace {

constexpr double kPi = 3.14159265358979323846;

const char* kRecording =
    "# lamb shake, 4 samples\n"
    "t,ax,az [g],wy,temp\n"
    "0,1.0,1.0,90,20\n"
    "4,2.0,0.5,-45,20\n"
    "8,3.0,0.0,180,20\n"
    "12,4.0,-1.0,0,20\n";

ImuCsvMapping lamb_mapping() {
  ImuCsvMapping m;
  m.time_column = "t";
  m.time_unit = "ms";
  m.columns = {parse_imu_column("accel_x=ax[m/s^2]", "test"), parse_imu_column("accel_z=az", "test"),
               parse_imu_column("gyro_y=wy[deg/s]", "test")};
  return m;
}

// The error reading `text` with `mapping`, which must name the file and contain each `part`.
void expect_error(const std::string& text, const ImuCsvMapping& mapping,
                  const std::vector<std::string>& parts) {
  const TempFile f("bad.csv", text);
  const std::string msg = error_of([&] { read_imu_csv(f.path(), mapping); });
  EXPECT_NE(msg.find(f.path()), std::string::npos) << msg;
  for (const auto& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' not in: " << msg;
}

}  // namespace

TEST(ImuCsv, MapsColumnsAndConvertsUnitsToSi) {
  const TempFile f("rec.csv", kRecording);
  const TimeSeries s = read_imu_csv(f.path(), lamb_mapping());
  ASSERT_EQ(s.rows(), 4u);
  EXPECT_DOUBLE_EQ(s.time_s[1], 0.004);
  ASSERT_EQ(s.columns.size(), 3u);
  EXPECT_EQ(s.columns[0].name, "accel_x");
  EXPECT_EQ(s.columns[0].unit, "m/s^2");
  EXPECT_DOUBLE_EQ(s.columns[0].values[2], 3.0);
  EXPECT_EQ(s.columns[1].unit, "m/s^2");
  EXPECT_DOUBLE_EQ(s.columns[1].values[1], 0.5 * 9.80665);  // header unit g, standard gravity
  EXPECT_EQ(s.columns[2].name, "gyro_y");
  EXPECT_EQ(s.columns[2].unit, "rad/s");
  EXPECT_DOUBLE_EQ(s.columns[2].values[0], kPi / 2);
  EXPECT_DOUBLE_EQ(s.columns[2].values[2], kPi);
}

TEST(ImuCsv, NegatesAReversedAxis) {
  const TempFile f("rec.csv", kRecording);
  ImuCsvMapping m = lamb_mapping();
  m.columns[1] = parse_imu_column("accel_z=-az", "test");
  EXPECT_DOUBLE_EQ(read_imu_csv(f.path(), m).columns[1].values[1], -0.5 * 9.80665);
}

TEST(ImuCsv, SelectsTheTimeWindow) {
  const TempFile f("rec.csv", kRecording);
  ImuCsvMapping m = lamb_mapping();
  m.window_start_s = 0.004;
  m.window_end_s = 0.012;
  const TimeSeries s = read_imu_csv(f.path(), m);
  ASSERT_EQ(s.rows(), 3u);
  EXPECT_DOUBLE_EQ(s.time_s.front(), 0.004);  // times are kept, not shifted
  EXPECT_DOUBLE_EQ(s.columns[0].values.front(), 2.0);
  EXPECT_DOUBLE_EQ(s.columns[0].values.back(), 4.0);
}

TEST(ImuCsv, ParsesColumnSpecifications) {
  auto c = parse_imu_column(" gyro_y = wy [deg/s] ", "--column");
  EXPECT_EQ(c.channel, "gyro_y");
  EXPECT_EQ(c.file_column, "wy");
  EXPECT_EQ(c.unit, "deg/s");
  c = parse_imu_column("az=-acc_y[g]", "--column");
  EXPECT_TRUE(c.negate);
  EXPECT_EQ(c.file_column, "acc_y");
  c = parse_imu_column("ax", "--column");
  EXPECT_FALSE(c.negate);
  EXPECT_EQ(c.channel, "ax");
  EXPECT_EQ(c.unit, "");
  EXPECT_NE(error_of([] { parse_imu_column("ax[furlongs]", "--column"); }).find("furlongs"), std::string::npos);
  EXPECT_NE(error_of([] { parse_imu_column("=ax", "--column"); }).find("--column '=ax'"), std::string::npos);
  EXPECT_NE(error_of([] { parse_imu_column("ax[g", "--column"); }).find("malformed"), std::string::npos);
}

TEST(ImuCsv, SimulatedImuColumnsMatchTheRecorderNames) {
  const auto cols = ahtsim::io::simulated_imu_columns("head_imu");
  ASSERT_EQ(cols.size(), 6u);
  EXPECT_EQ(cols[0].file_column, "head_imu_accel_x");
  EXPECT_EQ(cols[4].file_column, "head_imu_gyro_y");
}

TEST(ImuCsv, NonMonotonicTimeNamesFileColumnAndLine) {
  expect_error("t,ax,az [g],wy\n0,1,1,1\n4,1,1,1\n4,1,1,1\n", lamb_mapping(), {":4:", "column 't'", "does not increase"});
}

TEST(ImuCsv, NanNamesFileColumnAndLine) {
  expect_error("t,ax,az [g],wy\n0,1,1,1\n4,1,nan,1\n", lamb_mapping(), {":3:", "column 'az'", "'nan'"});
}

TEST(ImuCsv, MissingColumnIsNamed) {
  expect_error("t,ax,wy\n0,1,1\n4,1,1\n", lamb_mapping(), {"column 'az'", "not in the header"});
}

TEST(ImuCsv, WindowOutsideTheRecordIsAnError) {
  ImuCsvMapping m = lamb_mapping();
  m.window_start_s = 0.002;
  m.window_end_s = 0.020;
  expect_error(kRecording, m, {"column 't", "outside the record", "0.02"});
  m.window_start_s = 0.010;
  m.window_end_s = 0.005;
  expect_error(kRecording, m, {"empty or reversed"});
}

TEST(ImuCsv, UnitsMustBeStatedAndAgree) {
  ImuCsvMapping m = lamb_mapping();
  m.columns[1].unit = "m/s^2";  // header says g
  expect_error(kRecording, m, {"column 'az'", "mapping says unit 'm/s^2'", "header says 'g'"});
  m = lamb_mapping();
  m.columns[0].unit = "";  // neither the mapping nor the header states it
  expect_error(kRecording, m, {"column 'ax'", "no unit stated"});
  m = lamb_mapping();
  m.columns.push_back({"temp", "temp", "degC"});
  expect_error(kRecording, m, {"column 'temp'", "unit 'degC'"});
}

TEST(ImuCsv, TimeUnitInTheHeaderMustMatchTheMapping) {
  ImuCsvMapping m = lamb_mapping();
  m.time_unit = "s";
  expect_error("t [ms],ax,az [g],wy\n0,1,1,1\n4,1,1,1\n", m, {":1:", "column 't'", "must be s"});
}
