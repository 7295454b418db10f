#pragma once
// VTK XML PolyData (.vtp) triangle meshes, the geometry format of OpenSim (SPEC §10).
//
// Why not VTK's own reader: Debian's libvtk9-dev pulls in several hundred MB of libraries
// (rendering, Qt, MPI, …) for one file format. OpenSim's geometry files use a small, fully
// documented subset of VTK's XML formats ("VTK File Formats", VTK User's Guide, and
// vtkXMLDataParser), so this is a small reader on pugixml, the XML parser ahtsim already
// uses for .osim files, with every supported case tested.
//
// Read: <VTKFile type="PolyData"> with attributes byte_order (LittleEndian, default, or
// BigEndian), header_type (UInt32, default, or UInt64) and compressor (none, or
// vtkZLibDataCompressor; LZ4/LZMA are refused). Every <Piece> of <PolyData> is read (pieces
// are concatenated); of each piece, <Points> (its DataArray of NumberOfComponents="3") and
// <Polys> (DataArrays Name="connectivity" and Name="offsets"; offsets are the cumulative end
// of each cell as VTK writes them, a leading 0 is accepted too). <Verts> and <Lines> are
// ignored (not surfaces); a piece with triangle strips (NumberOfStrips > 0) is refused.
// DataArray formats:
//   ascii    whitespace-separated numbers in the element text;
//   binary   base64 in the element text, of [header][data];
//   appended at byte `offset` after the '_' that starts <AppendedData>, whose encoding is
//            "raw" (bytes as they are) or "base64" (each array base64-encoded on its own).
// [header][data]: uncompressed, header = one header_type word (number of data bytes);
// zlib-compressed (vtkZLibDataCompressor), header = [number of blocks, uncompressed block
// size, uncompressed size of a partial last block (0 = full), compressed size of each block],
// then each block zlib-compressed. Base64 is decoded group by group, so a header encoded
// apart from its data (with '=' padding in the middle, as VTK writes it) reads as well as one
// encoded together with it. All numeric types (Int8 … UInt64, Float32, Float64) are read;
// Float32 values — ASCII included — are rounded to float first, as VTK holds them, so a .vtp
// and an .obj written from the same VTK data give identical doubles.
// Polygons of n > 3 vertices are split by a fan from their first vertex (v0 v1 v2, v0 v2 v3,
// …): exact for the convex, near-planar cells of bone meshes (OpenSim's meshes have up to 12
// vertices per cell) and the same split as io/obj_mesh, keeping a closed surface closed.
// Positions are multiplied by `scale_to_m`, recorded in TriangleMesh::source.
//
// Bad files throw ahtsim::Error "file:line N: <Element …>: what" (the line of the element,
// or of the XML syntax error).
//
// Write: ASCII (Float64 points with 17 significant digits, so that they read back to the
// same doubles), inline binary, or appended data (raw or base64), binary forms optionally
// zlib-compressed in VTK's 32768-byte blocks; triangles as cells of three.
#include <string>

#include "ahtsim/anatomy/mesh.h"

namespace ahtsim::io {

anatomy::TriangleMesh read_vtp_mesh(const std::string& path, double scale_to_m = 1.0);

/// Parses .vtp text; `origin` names it in messages (and in TriangleMesh::source).
anatomy::TriangleMesh parse_vtp_mesh(const std::string& text, const std::string& origin, double scale_to_m = 1.0);

enum class VtpDataFormat { kAscii, kBinary, kAppendedRaw, kAppendedBase64 };

struct VtpWriteOptions {
  VtpDataFormat format = VtpDataFormat::kAscii;
  bool zlib = false;               ///< compress binary/appended arrays (vtkZLibDataCompressor)
  bool header_uint64 = false;      ///< header_type UInt64 instead of UInt32
};

/// The text (bytes, for raw appended data) of the .vtp file.
std::string vtp_mesh_text(const anatomy::TriangleMesh& mesh, const VtpWriteOptions& options = {});

/// Writes atomically (io/atomic_file).
void write_vtp_mesh(const std::string& path, const anatomy::TriangleMesh& mesh, const VtpWriteOptions& options = {});

}  // namespace ahtsim::io
