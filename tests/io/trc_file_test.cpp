// TRC marker files: OpenSim's arm26 trial (values checked against the file text), round
// trips in m and mm, missing markers, and clear errors for malformed files.
#include "ahtsim/io/trc_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "ahtsim/error.h"
#include "io/temp_file.h"

using ahtsim::io::format_trc;
using ahtsim::MarkerTrajectories;
using ahtsim::io::parse_trc;
using ahtsim::io::read_trc;
using ahtsim::io::write_trc;
using ahtsim_test::error_of;
using ahtsim_test::TempFile;

namespace {

const std::string kArmTrc = std::string(AHTSIM_SHARED_DATA_DIR) + "/opensim-models/arm26_elbow_flex.trc";

const std::string kSmall =
    "PathFileType\t4\t(X/Y/Z)\tsmall.trc\n"
    "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n"
    "100\t100\t3\t2\tmm\t100\t1\t3\n"
    "Frame#\tTime\tA\t\t\tB\t\t\n"
    "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n"
    "\n"
    "1\t0\t1\t2\t3\t4\t5\t6\n"
    "2\t0.01\t\t\t\t40\t50\t60\t\n"
    "3\t0.02\t1.5\t2.5\t3.5\n";

}  // namespace

TEST(TrcFile, ReadsOpenSimArm26Trial) {
  if (!std::filesystem::exists(kArmTrc)) GTEST_SKIP() << kArmTrc << " is absent (../shared/data not checked out)";
  const MarkerTrajectories m = read_trc(kArmTrc);
  EXPECT_EQ(m.data_rate_hz, 120);
  EXPECT_EQ(m.camera_rate_hz, 120);
  EXPECT_EQ(m.units, "mm");
  ASSERT_EQ(m.frames(), 121u);
  ASSERT_EQ(m.marker_names, (std::vector<std::string>{"r_acromion", "r_humerus_epicondyle", "r_radius_styloid"}));
  // First line: "1	0	-13.05452443	839.50547557	169.5054756	-12.55937962 ..."
  EXPECT_EQ(m.frame_numbers.front(), 1);
  EXPECT_EQ(m.time_s.front(), 0.0);
  EXPECT_DOUBLE_EQ(m.positions_m[0][0][0], -13.05452443e-3);
  EXPECT_DOUBLE_EQ(m.positions_m[0][0][1], 839.50547557e-3);
  EXPECT_DOUBLE_EQ(m.positions_m[0][1][0], -12.55937962e-3);
  EXPECT_DOUBLE_EQ(m.positions_m[0][2][2], 251.4203173e-3);
  // Last line: "121	1	-12.03835742	840.52164258	170.5216426	... 231.0167559	500.5158582	230.9769121"
  EXPECT_EQ(m.frame_numbers.back(), 121);
  EXPECT_EQ(m.time_s.back(), 1.0);
  EXPECT_DOUBLE_EQ(m.positions_m[120][0][0], -12.03835742e-3);
  EXPECT_DOUBLE_EQ(m.positions_m[120][2][0], 231.0167559e-3);
  EXPECT_DOUBLE_EQ(m.positions_m[120][2][2], 230.9769121e-3);
  EXPECT_DOUBLE_EQ(m.time_s[119], 0.9916666669999999);
}

TEST(TrcFile, MissingMarkersReadAsNaN) {
  const MarkerTrajectories m = parse_trc(kSmall, "small.trc");
  ASSERT_EQ(m.frames(), 3u);
  EXPECT_DOUBLE_EQ(m.positions_m[0][1][2], 6e-3);
  EXPECT_TRUE(std::isnan(m.positions_m[1][0][0]));  // empty fields
  EXPECT_DOUBLE_EQ(m.positions_m[1][1][0], 40e-3);
  EXPECT_DOUBLE_EQ(m.positions_m[2][0][2], 3.5e-3);
  EXPECT_TRUE(std::isnan(m.positions_m[2][1][1]));  // short line
}

TEST(TrcFile, RoundTripsInMetresExactlyAndInMillimetres) {
  MarkerTrajectories m = parse_trc(kSmall, "small.trc");
  m.positions_m[0][0] = {1.0 / 3.0, -2e-7, 0.123456789012345};
  for (const char* units : {"m", "mm"}) {
    const TempFile f(std::string("round_") + units + ".trc");
    write_trc(m, f.path(), units);
    const MarkerTrajectories back = read_trc(f.path());
    EXPECT_EQ(back.units, units);
    ASSERT_EQ(back.marker_names, m.marker_names);
    ASSERT_EQ(back.time_s, m.time_s);
    EXPECT_EQ(back.frame_numbers, m.frame_numbers);
    EXPECT_EQ(back.data_rate_hz, m.data_rate_hz);
    for (size_t f2 = 0; f2 < m.frames(); ++f2)
      for (size_t k = 0; k < 2; ++k)
        for (size_t c = 0; c < 3; ++c) {
          const double a = m.positions_m[f2][k][c], b = back.positions_m[f2][k][c];
          if (std::isnan(a)) {
            EXPECT_TRUE(std::isnan(b));
          } else if (std::string(units) == "m") {
            EXPECT_EQ(a, b);
          } else {
            EXPECT_NEAR(a, b, 1e-15 * std::max(1.0, std::abs(a)));
          }
        }
  }
}

TEST(TrcFile, MalformedFilesGiveFileLineAndText) {
  auto with = [](const std::string& from, const std::string& to) {
    std::string t = kSmall;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  EXPECT_NE(error_of([&] { parse_trc(with("1\t0\t1\t2", "1\t0\tx\t2"), "f.trc"); }).find("f.trc:7: marker 'A' X: 'x' is not a finite number"),
            std::string::npos);
  EXPECT_NE(error_of([&] { parse_trc(with("\tmm\t", "\tinch\t"), "f.trc"); }).find("Units 'inch'"), std::string::npos);
  EXPECT_NE(error_of([&] { parse_trc(with("100\t100\t3\t2", "100\t100\t4\t2"), "f.trc"); }).find("f.trc:3: header says NumFrames 4 but the file has 3"),
            std::string::npos);
  EXPECT_NE(error_of([&] { parse_trc(with("\t2\tmm", "\t3\tmm"), "f.trc"); }).find("f.trc:4: header says NumMarkers 3"), std::string::npos);
  EXPECT_NE(error_of([&] { parse_trc(with("0.02", "0.005"), "f.trc"); }).find("f.trc:9: Time '0.005' does not increase"), std::string::npos);
  EXPECT_NE(error_of([&] { parse_trc(with("PathFileType", "Path"), "f.trc"); }).find("f.trc:1: not a TRC file"), std::string::npos);
  EXPECT_NE(error_of([&] { parse_trc(with("\t40\t50\t60", "\t40\t\t60"), "f.trc"); }).find("f.trc:8: marker 'B': 1 of its 3 coordinates are empty"),
            std::string::npos);
  EXPECT_NE(error_of([&] { read_trc("/nonexistent/x.trc"); }).find("/nonexistent/x.trc"), std::string::npos);
}
