// Mesh readers and writers (io/vtp_mesh, io/obj_mesh, io/mesh_file; SPEC §10) against the
// shared OpenSim bone meshes (the same vertices as .vtp and .obj, closed surfaces), a VTK
// file written by VTK itself (zlib-compressed base64 binary), round trips in every write
// format, and malformed files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "ahtsim/anatomy/mesh_geometry.h"
#include "ahtsim/error.h"
#include "ahtsim/io/base64.h"
#include "ahtsim/io/mesh_file.h"
#include "ahtsim/io/obj_mesh.h"
#include "ahtsim/io/vtp_mesh.h"
#include "io/temp_file.h"

namespace {

using ahtsim::anatomy::TriangleMesh;
using ahtsim_test::error_of;
using ahtsim_test::TempFile;

const std::string kGeometry = std::string(AHTSIM_SHARED_DATA_DIR) + "/opensim-models/Geometry/";
const std::vector<std::string> kBones = {"cerv1", "cerv2", "cerv3", "cerv3sm", "cerv4", "cerv5", "cerv6",
                                         "cerv7", "jaw",   "skull", "thoracic1"};

#define REQUIRE_GEOMETRY()                                                                          \
  if (!std::filesystem::exists(kGeometry)) GTEST_SKIP() << "shared meshes not found at " << kGeometry

TEST(MeshFile, SharedMeshesReadAlikeFromVtpAndObjAndAreClosed) {
  REQUIRE_GEOMETRY();
  for (const auto& bone : kBones) {
    SCOPED_TRACE(bone);
    const TriangleMesh vtp = ahtsim::io::read_mesh(kGeometry + bone + ".vtp");
    const TriangleMesh obj = ahtsim::io::read_mesh(kGeometry + bone + ".obj");
    ASSERT_GT(vtp.vertex_count(), 100);
    ASSERT_EQ(vtp.vertex_count(), obj.vertex_count());
    // The .obj holds VTK's Float32 values printed with 17 digits; the .vtp the same values as
    // 6-decimal text, which the reader rounds to float as VTK does. So the vertices are the
    // same floats, and as doubles they differ only by tinyobjloader's last-place parsing error.
    EXPECT_TRUE(vtp.vertices_m.cast<float>() == obj.vertices_m.cast<float>());
    EXPECT_LE((vtp.vertices_m - obj.vertices_m).cwiseAbs().maxCoeff(),
              4 * std::numeric_limits<double>::epsilon() * vtp.vertices_m.cwiseAbs().maxCoeff());
    EXPECT_TRUE(vtp.triangles == obj.triangles);
    // Closed: every edge on exactly two triangles. Not quite true of two files, despite the
    // data README: jaw has 5 and skull 6 defective edges already among the polygons of the
    // .vtp (counted independently of ahtsim with a short script over the ASCII connectivity;
    // e.g. jaw edge 47–49 is on 4 cells and 24–47, 24–49, 47–78, 49–78 on one each).
    const Eigen::Index defects = bone == "jaw" ? 5 : bone == "skull" ? 6 : 0;
    EXPECT_EQ(ahtsim::anatomy::edges_not_shared_by_two_triangles(vtp), defects);
    EXPECT_EQ(ahtsim::anatomy::edges_not_shared_by_two_triangles(obj), defects);
  }
}

TEST(MeshFile, SkullHasTheDocumentedVertexCountAndScaleIsRecorded) {
  REQUIRE_GEOMETRY();
  const TriangleMesh m = ahtsim::io::read_mesh(kGeometry + "skull.vtp");
  EXPECT_EQ(m.vertex_count(), 3305);
  const TriangleMesh mm = ahtsim::io::read_mesh(kGeometry + "skull.vtp", 1000.0);
  EXPECT_NEAR((mm.vertices_m - 1000.0 * m.vertices_m).cwiseAbs().maxCoeff(), 0.0, 1e-12);
  EXPECT_NE(mm.source.find("x 1000 to metres"), std::string::npos) << mm.source;
  EXPECT_EQ(m.source, kGeometry + "skull.vtp");
}

// A two-triangle unit square as VTK 9 wrote it (zlib-compressed inline base64 binary, header
// base64-encoded apart from the data; Float32 points, Int64 cells). The DataArray texts are
// VTK's output for an UnstructuredGrid quoted in the tests of the umesh project
// (tests/test_api.py, EXPECTED_VTU); here they sit in a PolyData's Points and Polys.
const char* kVtkWrittenSquare = R"(<?xml version="1.0"?>
<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian" header_type="UInt32" compressor="vtkZLibDataCompressor">
<PolyData>
<Piece NumberOfPoints="4" NumberOfPolys="2">
<Points>
<DataArray type="Float32" Name="Points" NumberOfComponents="3" format="binary">
AQAAAACAAAAwAAAAFQAAAA==eAFjYEAGDfYIHoiNzmdgAAA65AL9
</DataArray>
</Points>
<Polys>
<DataArray type="Int64" Name="connectivity" format="binary">
AQAAAACAAAAwAAAAFQAAAA==eAFjYIAARijNhEYzQ/kwCgAA+AAJ
</DataArray>
<DataArray type="Int64" Name="offsets" format="binary">
AQAAAACAAAAQAAAADgAAAA==eAFjZoAANigNAABwAAo=
</DataArray>
</Polys>
</Piece>
</PolyData>
</VTKFile>
)";

TEST(VtpMesh, ReadsCompressedBinaryWrittenByVtk) {
  const TriangleMesh m = ahtsim::io::parse_vtp_mesh(kVtkWrittenSquare, "square.vtp");
  Eigen::Matrix3Xd expected(3, 4);
  expected << 0, 1, 1, 0, 0, 0, 1, 1, 0, 0, 0, 0;
  EXPECT_TRUE(m.vertices_m == expected);
  Eigen::Matrix3Xi tri(3, 2);
  tri << 0, 2, 1, 3, 2, 0;
  EXPECT_TRUE(m.triangles == tri);
}

TEST(VtpMesh, FanTriangulatesPolygonsAndAcceptsALeadingZeroOffset) {
  const std::string text = R"(<VTKFile type="PolyData"><PolyData><Piece NumberOfPoints="5" NumberOfPolys="1">
<Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">0 0 0 1 0 0 2 1 0 1 2 0 0 1 0</DataArray></Points>
<Polys><DataArray type="Int32" Name="connectivity" format="ascii">0 1 2 3 4</DataArray>
<DataArray type="Int32" Name="offsets" format="ascii">0 5</DataArray></Polys></Piece></PolyData></VTKFile>)";
  const TriangleMesh m = ahtsim::io::parse_vtp_mesh(text, "pentagon.vtp");
  Eigen::Matrix3Xi tri(3, 3);
  tri << 0, 0, 0, 1, 2, 3, 2, 3, 4;
  EXPECT_TRUE(m.triangles == tri);
}

TriangleMesh skewed_tetrahedron() {
  TriangleMesh m;
  m.vertices_m.resize(3, 4);
  m.vertices_m << 0.1, 1.0 / 3.0, -2e-7, 0.05, 0, 0.3, 1e-17, 0.02, 0, 0, 0.2, 0.04;
  m.triangles.resize(3, 4);
  m.triangles << 0, 0, 0, 1, 2, 1, 3, 2, 1, 3, 2, 3;
  m.source = "test tetrahedron";
  return m;
}

TEST(VtpMesh, RoundTripsInEveryWriteFormat) {
  using ahtsim::io::VtpDataFormat;
  const TriangleMesh m = skewed_tetrahedron();
  for (auto format : {VtpDataFormat::kAscii, VtpDataFormat::kBinary, VtpDataFormat::kAppendedRaw, VtpDataFormat::kAppendedBase64})
    for (bool zlib : {false, true})
      for (bool uint64 : {false, true}) {
        SCOPED_TRACE(::testing::Message() << "format " << static_cast<int>(format) << " zlib " << zlib << " UInt64 " << uint64);
        TempFile file("mesh.vtp");
        ahtsim::io::write_vtp_mesh(file.path(), m, {format, zlib, uint64});
        const TriangleMesh back = ahtsim::io::read_mesh(file.path());
        EXPECT_TRUE(back.vertices_m == m.vertices_m);
        EXPECT_TRUE(back.triangles == m.triangles);
      }
}

TEST(VtpMesh, CompressedRoundTripSpansSeveralZlibBlocks) {
  // 5000 vertices x 24 bytes = 120000 bytes of points: four 32768-byte blocks, one partial.
  TriangleMesh m;
  m.vertices_m = Eigen::Matrix3Xd::Random(3, 5000);
  m.triangles.resize(3, 1);
  m.triangles << 0, 1, 2;
  for (auto format : {ahtsim::io::VtpDataFormat::kAppendedRaw, ahtsim::io::VtpDataFormat::kBinary}) {
    const TriangleMesh back = ahtsim::io::parse_vtp_mesh(ahtsim::io::vtp_mesh_text(m, {format, true, false}), "big.vtp");
    EXPECT_TRUE(back.vertices_m == m.vertices_m);
  }
}

// Hand-made inline binary arrays: big-endian data, and header and data base64-encoded in one
// stream (both legal VTK; the writer produces neither).
template <class T>
std::string big_endian_bytes(const std::vector<T>& values) {
  std::string out;
  for (T v : values) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    std::reverse(b, b + sizeof(T));  // the tests run on little-endian hosts
    out.append(b, sizeof(T));
  }
  return out;
}

TEST(VtpMesh, ReadsBigEndianDataAndHeaderEncodedWithItsData) {
  const std::vector<double> xyz = {0, 0, 0, 0.25, 0, 0, 0, 0.5, 0};
  const std::vector<std::int32_t> conn = {0, 1, 2}, offsets = {3};
  auto array = [](const std::string& data) {
    const std::uint32_t n = static_cast<std::uint32_t>(data.size());
    return ahtsim::io::encode_base64(big_endian_bytes(std::vector<std::uint32_t>{n}) + data);
  };
  const std::string text = R"(<VTKFile type="PolyData" byte_order="BigEndian"><PolyData><Piece NumberOfPoints="3" NumberOfPolys="1">
<Points><DataArray type="Float64" NumberOfComponents="3" format="binary">)" + array(big_endian_bytes(xyz)) +
                           R"(</DataArray></Points><Polys><DataArray type="Int32" Name="connectivity" format="binary">)" +
                           array(big_endian_bytes(conn)) + R"(</DataArray><DataArray type="Int32" Name="offsets" format="binary">)" +
                           array(big_endian_bytes(offsets)) + "</DataArray></Polys></Piece></PolyData></VTKFile>";
  const TriangleMesh m = ahtsim::io::parse_vtp_mesh(text, "big-endian.vtp");
  EXPECT_EQ(m.vertices_m(0, 1), 0.25);
  EXPECT_EQ(m.vertices_m(1, 2), 0.5);
  EXPECT_EQ(m.triangles(2, 0), 2);
}

TEST(ObjMesh, RoundTripsAndFanTriangulates) {
  const TriangleMesh m = skewed_tetrahedron();
  TempFile file("mesh.obj");
  ahtsim::io::write_mesh(file.path(), m);
  const TriangleMesh back = ahtsim::io::read_mesh(file.path());
  // 17 significant digits identify each double; tinyobjloader's parser lands within a few ulp.
  for (Eigen::Index i = 0; i < m.vertices_m.size(); ++i)
    EXPECT_NEAR(back.vertices_m(i), m.vertices_m(i), 8 * std::numeric_limits<double>::epsilon() * std::abs(m.vertices_m(i)));
  EXPECT_TRUE(back.triangles == m.triangles);
  TempFile quad("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1/1/1 2/2/2 3/3/3 4/4/4\n");
  const TriangleMesh q = ahtsim::io::read_mesh(quad.path(), 0.001);
  Eigen::Matrix3Xi tri(3, 2);
  tri << 0, 0, 1, 2, 2, 3;
  EXPECT_TRUE(q.triangles == tri);
  EXPECT_DOUBLE_EQ(q.vertices_m(0, 1), 0.001);
}

TEST(Base64, EncodesRfc4648VectorsAndDecodesSeparatelyPaddedParts) {
  EXPECT_EQ(ahtsim::io::encode_base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(ahtsim::io::encode_base64("fo"), "Zm8=");
  EXPECT_EQ(ahtsim::io::encode_base64("f"), "Zg==");
  EXPECT_EQ(*ahtsim::io::decode_base64("Zg==Zm8=\n Zm9v"), "ffofoo");
  EXPECT_FALSE(ahtsim::io::decode_base64("Zm9"));
  EXPECT_FALSE(ahtsim::io::decode_base64("Z=9v"));
  EXPECT_FALSE(ahtsim::io::decode_base64("Zm!v"));
}

std::string vtp_error(const std::string& text) {
  return error_of([&] { ahtsim::io::parse_vtp_mesh(text, "bad.vtp"); });
}

const std::string kHead = "<VTKFile type=\"PolyData\">\n<PolyData>\n<Piece NumberOfPoints=\"3\" NumberOfPolys=\"1\">\n<Points>\n";
const std::string kGoodPoints = "<DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 0 1 0</DataArray>\n";
const std::string kPolysHead = "</Points>\n<Polys>\n";
const std::string kTail = "</Polys>\n</Piece>\n</PolyData>\n</VTKFile>\n";
std::string polys(const std::string& conn, const std::string& offsets) {
  return "<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">" + conn +
         "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">" + offsets + "</DataArray>\n";
}

TEST(VtpMesh, MalformedFilesGiveErrorsWithFileLineAndElement) {
  EXPECT_EQ(vtp_error(kHead + kGoodPoints + kPolysHead + polys("0 1 2", "3") + kTail), "(no throw)");
  EXPECT_EQ(vtp_error(kHead + kGoodPoints + kPolysHead + polys("0 1 7", "3") + kTail),
            "bad.vtp:8: <DataArray Name=\"connectivity\">: value 3 (7) is not an index below 3");
  EXPECT_EQ(vtp_error(kHead + kGoodPoints + kPolysHead + polys("0 1 x", "3") + kTail),
            "bad.vtp:8: <DataArray Name=\"connectivity\">: value 3: 'x' is not a number");
  EXPECT_EQ(vtp_error(kHead + kGoodPoints + kPolysHead + polys("0 1", "2") + kTail),
            "bad.vtp:9: <DataArray Name=\"offsets\">: cell 1 ends at offset 2: a polygon needs at least 3 vertices after offset 0");
  EXPECT_EQ(vtp_error(kHead + "<DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 0 1</DataArray>\n" +
                      kPolysHead + polys("0 1 2", "3") + kTail),
            "bad.vtp:5: <DataArray>: 8 values, expected 9");
  EXPECT_EQ(vtp_error(kHead + "<DataArray type=\"Float17\" NumberOfComponents=\"3\">0</DataArray>\n" + kPolysHead + kTail),
            "bad.vtp:5: <DataArray>: type \"Float17\" is not a VTK numeric type (Int8 … UInt64, Float32, Float64)");
  EXPECT_EQ(vtp_error(kHead + kGoodPoints + kPolysHead + kTail),
            "bad.vtp:7: <Polys>: no <DataArray Name=\"offsets\">");
  EXPECT_EQ(vtp_error(kHead + kGoodPoints + "</Points>\n<Polys>\n</Piece>"),
            "bad.vtp:8: not well-formed XML (Start-end tags mismatch)");
  EXPECT_EQ(vtp_error("<VTKFile type=\"UnstructuredGrid\"/>"), "bad.vtp:1: <VTKFile>: type \"UnstructuredGrid\" is not PolyData");
  EXPECT_EQ(vtp_error("<VTKFile type=\"PolyData\" compressor=\"vtkLZ4DataCompressor\"/>"),
            "bad.vtp:1: <VTKFile>: compressor \"vtkLZ4DataCompressor\" is not supported (only vtkZLibDataCompressor)");
  // Truncated compressed data: the VTK-written square with its points' last bytes cut off.
  std::string cut = kVtkWrittenSquare;
  cut.replace(cut.find("eAFjYEAGDfYIHoiNzmdgAAA65AL9"), 28, "eAFjYEAGDfYIHoiN");
  EXPECT_EQ(vtp_error(cut), "bad.vtp:6: <DataArray Name=\"Points\">: compressed block 1 runs past the end of the data (file truncated?)");
  EXPECT_EQ(error_of([] { ahtsim::io::read_mesh("/nonexistent/bone.vtp"); }).rfind("/nonexistent/bone.vtp: cannot open", 0), 0u);
  EXPECT_EQ(error_of([] { ahtsim::io::read_mesh("bone.stl"); }), "bone.stl: unknown mesh format '.stl' (known: .vtp, .obj)");
  EXPECT_EQ(error_of([] { ahtsim::io::read_mesh("bone.vtp", -1); }), "bone.vtp: unit scale -1 is not a positive number");
}

TEST(ObjMesh, MalformedFilesGiveErrorsWithFileAndFace) {
  TempFile out_of_range("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n");
  const std::string e = error_of([&] { ahtsim::io::read_mesh(out_of_range.path()); });
  EXPECT_NE(e.find(out_of_range.path()), std::string::npos) << e;
  EXPECT_NE(e.find("9"), std::string::npos) << e;
  TempFile empty("empty.obj", "# nothing\n");
  EXPECT_EQ(error_of([&] { ahtsim::io::read_mesh(empty.path()); }), empty.path() + ": no vertex ('v x y z' line) in the .obj file");
  EXPECT_EQ(error_of([] { ahtsim::io::read_mesh("/nonexistent/bone.obj"); }).rfind("/nonexistent/bone.obj: ", 0), 0u);
}

}  // namespace
