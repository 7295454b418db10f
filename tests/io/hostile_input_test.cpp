// Readers against hostile input (issue "Hardening", items 4-5; the fuzz harnesses of fuzz/
// found or confirmed each case; their inputs are kept in fuzz/regressions/): numbers that a
// lenient parser would read as 0, indices beyond any vertex, sizes in a file's header that
// announce more data than the file can hold, and a file of another kind handed to a reader,
// whose lines the error message must not repeat.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "ahtsim/error.h"
#include "ahtsim/io/csv_file.h"
#include "ahtsim/io/identification_file.h"
#include "ahtsim/io/imu_csv.h"
#include "ahtsim/io/model_file.h"
#include "ahtsim/io/obj_mesh.h"
#include "ahtsim/io/osim/external_loads_file.h"
#include "ahtsim/io/osim/id_setup_file.h"
#include "ahtsim/io/osim/ik_setup_file.h"
#include "ahtsim/io/osim/osim_reader.h"
#include "ahtsim/io/shaker_file.h"
#include "ahtsim/io/sto_file.h"
#include "ahtsim/io/study_file.h"
#include "ahtsim/io/trc_file.h"
#include "ahtsim/io/vtp_mesh.h"
#include "io/temp_file.h"

namespace {

using ahtsim_test::TempFile;

// The message of the ahtsim::Error `f` throws; fails the test for any other outcome (another
// exception type is what a reader must never throw for bad input).
std::string ahtsim_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ahtsim::Error& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an ahtsim::Error: " << e.what();
    return "";
  }
  ADD_FAILURE() << "no error";
  return "";
}

const std::string kTetrahedronVertices = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

TEST(HostileObj, VertexCoordinatesThatAreNotNumbersAreErrorsNotZeros) {
  for (const std::string bad : {"v 0 0 nan\n", "v 0 abc 0\n", "v 1\n", "v 0 0 1e999\n", "v 0 0 0x1p3\n"}) {
    SCOPED_TRACE(bad);
    const std::string message =
        ahtsim_error_of([&] { ahtsim::io::parse_obj_mesh(kTetrahedronVertices + bad + "f 1 2 3\n", "m.obj"); });
    EXPECT_NE(message.find("m.obj:4: 'v' line"), std::string::npos) << message;
  }
}

TEST(HostileObj, FaceIndicesMustNameExistingVertices) {
  for (const std::string bad : {"f 1 2 9223372036854775807\n", "f 1 2 4\n", "f 1 2 0\n", "f 1 2 -4\n", "f 1 2 3x\n",
                                "f 1/99999999999 2 3\n", "f 1//0 2 3\n", "f 1/2/3/4 2 3\n", "f 1 2\n"}) {
    SCOPED_TRACE(bad);
    const std::string message = ahtsim_error_of([&] { ahtsim::io::parse_obj_mesh(kTetrahedronVertices + bad, "m.obj"); });
    EXPECT_NE(message.find("m.obj:4:"), std::string::npos) << message;
  }
  // Negative indices count back from the last vertex: -3 -2 -1 is the triangle 1 2 3.
  const auto mesh = ahtsim::io::parse_obj_mesh(kTetrahedronVertices + "f -3 -2 -1\n", "m.obj");
  ASSERT_EQ(mesh.triangle_count(), 1);
  EXPECT_EQ(mesh.triangles(0, 0), 0);
  EXPECT_EQ(mesh.triangles(2, 0), 2);
}

TEST(HostileObj, TagLinesAreRejected) {
  // tinyobjloader would reserve memory for the argument counts a `t` line announces.
  ahtsim_error_of([&] { ahtsim::io::parse_obj_mesh(kTetrahedronVertices + "t crease 2000000000/0/0\n", "m.obj"); });
}

std::string little_endian_u64(std::uint64_t v) {
  std::string s;
  for (int k = 0; k < 8; ++k) s += static_cast<char>((v >> (8 * k)) & 0xFF);
  return s;
}

// A .vtp whose one Points array is raw appended zlib data with a UInt64 header: one block of
// `compressed` (deflate bytes) announcing `announced` bytes once decompressed.
std::string appended_zlib_vtp(std::uint64_t announced, const std::string& compressed) {
  const std::string header = little_endian_u64(1) + little_endian_u64(announced) + little_endian_u64(announced) +
                             little_endian_u64(compressed.size());
  return "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\" "
         "compressor=\"vtkZLibDataCompressor\">\n"
         "<PolyData><Piece NumberOfPoints=\"1\" NumberOfPolys=\"0\"><Points>"
         "<DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" format=\"appended\" offset=\"0\"/>"
         "</Points></Piece></PolyData>\n<AppendedData encoding=\"raw\">_" +
         header + compressed + "\n</AppendedData></VTKFile>\n";
}

std::string deflated_zeros(std::size_t n) {
  const std::string zeros(n, '\0');
  std::string out(compressBound(static_cast<uLong>(n)), '\0');
  uLongf got = static_cast<uLongf>(out.size());
  EXPECT_EQ(compress2(reinterpret_cast<Bytef*>(out.data()), &got, reinterpret_cast<const Bytef*>(zeros.data()),
                      static_cast<uLong>(n), Z_BEST_COMPRESSION),
            Z_OK);
  out.resize(got);
  return out;
}

TEST(HostileVtp, ZlibBlocksAnnouncingMoreThanDeflateCanExpandAreRejectedBeforeAllocating) {
  // The 24 bytes of the three Float64 of one point are a valid block; deflate expands at most
  // 1032:1, so 2 GiB or 2^40 bytes from a few compressed bytes cannot be true. The message is
  // that check's (an allocation first would end in std::bad_alloc or a zlib size mismatch).
  const std::string compressed = deflated_zeros(24);
  EXPECT_EQ(ahtsim::io::parse_vtp_mesh(appended_zlib_vtp(24, compressed), "ok.vtp").vertex_count(), 1);
  for (const std::uint64_t announced : {std::uint64_t{1} << 31, std::uint64_t{1} << 40, ~std::uint64_t{0}}) {
    SCOPED_TRACE(announced);
    const std::string message =
        ahtsim_error_of([&] { ahtsim::io::parse_vtp_mesh(appended_zlib_vtp(announced, compressed), "big.vtp"); });
    EXPECT_NE(message.find("big.vtp:"), std::string::npos) << message;
    EXPECT_NE(message.find("Name=\"Points\""), std::string::npos) << message;
    EXPECT_NE(message.find(std::to_string(announced) + " bytes, more than zlib can expand"), std::string::npos) << message;
  }
}

TEST(HostileVtp, CompressedSizesPastTheEndOfTheDataAreRejected) {
  // A compressed size of 2^64 - 1 would wrap a position computed as pos + size.
  std::string vtp = appended_zlib_vtp(24, deflated_zeros(24));
  const std::string header_end = little_endian_u64(24) + little_endian_u64(24);
  const auto at = vtp.find(header_end) + header_end.size();
  vtp.replace(at, 8, little_endian_u64(~std::uint64_t{0}));
  const std::string message = ahtsim_error_of([&] { ahtsim::io::parse_vtp_mesh(vtp, "wrap.vtp"); });
  EXPECT_NE(message.find("runs past the end of the data"), std::string::npos) << message;
}

TEST(HostileVtp, CountsAndOffsetsBeyondTheMeshIndexTypeAreRejected) {
  const std::string head = "<VTKFile type=\"PolyData\"><PolyData><Piece NumberOfPoints=\"";
  const std::string message = ahtsim_error_of(
      [&] { ahtsim::io::parse_vtp_mesh(head + "99999999999999999999\"></Piece></PolyData></VTKFile>", "n.vtp"); });
  EXPECT_NE(message.find("NumberOfPoints=\"99999999999999999999\""), std::string::npos) << message;
  // An offset of 1e300 (converted to an integer, undefined behaviour) against 3 connectivity values.
  const std::string polys =
      head + "3\" NumberOfPolys=\"1\"><Points><DataArray type=\"Float64\" NumberOfComponents=\"3\">0 0 0 1 0 0 0 1 0"
             "</DataArray></Points><Polys><DataArray type=\"Int32\" Name=\"connectivity\">0 1 2</DataArray>"
             "<DataArray type=\"Int32\" Name=\"offsets\">1e300</DataArray></Polys></Piece></PolyData></VTKFile>";
  const std::string offsets_message = ahtsim_error_of([&] { ahtsim::io::parse_vtp_mesh(polys, "o.vtp"); });
  EXPECT_NE(offsets_message.find("past the 3 connectivity values"), std::string::npos) << offsets_message;
}

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// Whole numbers read as TOML floats and converted to int: beyond int (or NaN) the conversion
// is undefined, so the reader must reject them first.
TEST(HostileToml, CountsBeyondIntAreRejectedBeforeTheConversion) {
  const std::string identify = std::string(AHTSIM_SOURCE_DIR) + "/examples/identify/phantom-200g.toml";
  const std::string fit = text_of(identify);
  // (no structured bindings: C++17 lambdas cannot capture them)
  for (const auto& change : std::vector<std::pair<std::string, std::string>>{
           {"threads = 1e300", "fit.threads"}, {"threads = 1\nmax_iterations = 1e300", "fit.max_iterations"}}) {
    const std::string& to = change.first;
    const std::string& field = change.second;
    SCOPED_TRACE(to);
    const std::string message =
        ahtsim_error_of([&] { ahtsim::io::parse_identification(replaced(fit, "threads = 0", to), identify); });
    EXPECT_NE(message.find(field), std::string::npos) << message;
  }
  const std::string study = std::string(AHTSIM_SOURCE_DIR) + "/examples/studies/d-combined-4.5mo.toml";
  for (const std::string min : {"nan", "1e300", "-1", "2.5"}) {
    SCOPED_TRACE(min);
    const std::string message = ahtsim_error_of(
        [&] { ahtsim::io::parse_study(text_of(study) + "\n[extremes]\nmin = " + min + "\n", study); });
    EXPECT_NE(message.find("extremes.min: must be a whole number"), std::string::npos) << message;
  }
}

// A file name longer than the system's limit (ENAMETOOLONG): std::filesystem's throwing
// lookups raise std::filesystem::filesystem_error for it; a reader says "not found".
TEST(HostileInput, PathsTooLongToLookUpAreNotFoundErrors) {
  const std::string long_name(5000, 'a');
  TempFile loads("el.xml", "<OpenSimDocument><ExternalLoads name=\"x\"><objects><ExternalForce name=\"f\">"
                           "<applied_to_body>b</applied_to_body><force_identifier>f_v</force_identifier>"
                           "</ExternalForce></objects><datafile>" + long_name + ".mot</datafile></ExternalLoads></OpenSimDocument>");
  const std::string message = ahtsim_error_of([&] { ahtsim::io::osim::read_external_loads(loads.path(), "."); });
  EXPECT_NE(message.find("not found"), std::string::npos) << message;
  // A model named by a study or on the command line: neither a shipped name nor a file.
  const std::string model_message = ahtsim_error_of([&] { ahtsim::io::load_model(long_name + ".toml"); });
  EXPECT_NE(model_message.find("no such file exists"), std::string::npos) << model_message.substr(0, 100);
}

// Another file handed to a reader (a password file as a marker file, say): the error names
// the file and says what is wrong, but repeats none of its lines.
TEST(HostileInput, ErrorsOfEveryReaderDoNotRepeatTheLinesOfAForeignFile) {
  const std::string marker = "SECRET-7f3a";
  const std::string foreign = "root:x:0:0:" + marker + ":/root:/bin/bash\ndaemon " + marker + " x 1 1\n" + marker + "\n";
  const std::vector<std::pair<std::string, std::function<void(const std::string&)>>> readers = {
      {"model", [](const std::string& t) { ahtsim::io::parse_model(t, "f.toml"); }},
      {"shaker", [](const std::string& t) { ahtsim::io::parse_shaker(t, "f.toml"); }},
      {"study", [](const std::string& t) { ahtsim::io::parse_study(t, "f.toml"); }},
      {"identification", [](const std::string& t) { ahtsim::io::parse_identification(t, "f.toml"); }},
      {"osim", [](const std::string& t) { ahtsim::io::parse_osim(t, "f.osim"); }},
      {"trc", [](const std::string& t) { ahtsim::io::parse_trc(t, "f.trc"); }},
      {"storage", [](const std::string& t) { ahtsim::io::parse_storage(t, "f.sto"); }},
      {"csv", [](const std::string& t) { ahtsim::io::parse_csv_time_series(t, "f.csv"); }},
      {"imu csv", [](const std::string& t) { ahtsim::io::parse_imu_csv(t, "f.csv", {"time", "s", {{"ax", "ax", "g", false}}, {}, {}}); }},
      {"obj", [](const std::string& t) { ahtsim::io::parse_obj_mesh(t, "f.obj"); }},
      {"vtp", [](const std::string& t) { ahtsim::io::parse_vtp_mesh(t, "f.vtp"); }},
      {"ik setup", [](const std::string& t) { TempFile f("ik.xml", t); ahtsim::io::osim::read_ik_setup(f.path()); }},
      {"id setup", [](const std::string& t) { TempFile f("id.xml", t); ahtsim::io::osim::read_id_setup(f.path()); }},
      {"external loads", [](const std::string& t) { TempFile f("el.xml", t); ahtsim::io::osim::read_external_loads(f.path(), "."); }},
  };
  for (const auto& reader : readers) {
    const auto& read = reader.second;
    SCOPED_TRACE(reader.first);
    const std::string message = ahtsim_error_of([&] { read(foreign); });
    EXPECT_EQ(message.find(marker), std::string::npos) << message;
    // A CSV header line of that file as a first row: only a short excerpt of one cell.
    const std::string as_rows = ahtsim_error_of([&] { read("time,ax\n0,1\n" + foreign); });
    EXPECT_EQ(as_rows.find(":/root:/bin/bash"), std::string::npos) << as_rows;
  }
}

}  // namespace
