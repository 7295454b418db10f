#include "ahtsim/io/vtp_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cerrno>
#include <cstring>
#include <limits>
#include <optional>
#include <type_traits>
#include <vector>

#include <fmt/format.h>
#include <pugixml.hpp>
#include <zlib.h>

#include "ahtsim/error.h"
#include "ahtsim/io/atomic_file.h"
#include "ahtsim/io/base64.h"
#include "ahtsim/io/mesh_file.h"

namespace ahtsim::io {
namespace {

// ---------------------------------------------------------------------------------------
// Reading

enum class Scalar { kInt8, kUInt8, kInt16, kUInt16, kInt32, kUInt32, kInt64, kUInt64, kFloat32, kFloat64 };

struct ScalarName {
  const char* name;
  Scalar type;
  std::size_t bytes;
};
constexpr ScalarName kScalars[] = {{"Int8", Scalar::kInt8, 1},       {"UInt8", Scalar::kUInt8, 1},
                                   {"Int16", Scalar::kInt16, 2},     {"UInt16", Scalar::kUInt16, 2},
                                   {"Int32", Scalar::kInt32, 4},     {"UInt32", Scalar::kUInt32, 4},
                                   {"Int64", Scalar::kInt64, 8},     {"UInt64", Scalar::kUInt64, 8},
                                   {"Float32", Scalar::kFloat32, 4}, {"Float64", Scalar::kFloat64, 8}};

bool host_is_little_endian() {
  const std::uint16_t probe = 1;
  unsigned char first;
  std::memcpy(&first, &probe, 1);
  return first == 1;
}

// The file as read: its text (for line numbers), its settings and the appended data.
struct VtpFile {
  std::string origin;
  const std::string* text = nullptr;
  bool swap_bytes = false;
  std::size_t header_bytes = 4;
  bool zlib = false;
  std::string appended;  // bytes after the '_' of <AppendedData> (raw) or its base64 text
  bool appended_base64 = false;
  bool has_appended = false;

  int line_at(std::ptrdiff_t offset) const {
    const auto end = text->begin() + std::clamp<std::ptrdiff_t>(offset, 0, static_cast<std::ptrdiff_t>(text->size()));
    return 1 + static_cast<int>(std::count(text->begin(), end, '\n'));
  }

  [[noreturn]] void fail(const pugi::xml_node& node, const std::string& what) const {
    std::string element = std::string("<") + node.name();
    if (const auto name = node.attribute("Name")) element += fmt::format(" Name=\"{}\"", name.value());
    throw Error(fmt::format("{}:{}: {}>: {}", origin, line_at(node.offset_debug()), element, what));
  }
};

const ScalarName& scalar_of(const VtpFile& f, const pugi::xml_node& array) {
  const std::string type = array.attribute("type").value();
  for (const auto& s : kScalars)
    if (type == s.name) return s;
  f.fail(array, fmt::format("type \"{}\" is not a VTK numeric type (Int8 … UInt64, Float32, Float64)", type));
}

template <class T>
double element_value(const char* p, bool swap) {
  char b[sizeof(T)];
  std::memcpy(b, p, sizeof(T));
  if (swap) std::reverse(b, b + sizeof(T));
  T v;
  std::memcpy(&v, b, sizeof(T));
  return static_cast<double>(v);
}

double binary_value(Scalar t, const char* p, bool swap) {
  switch (t) {
    case Scalar::kInt8: return element_value<std::int8_t>(p, swap);
    case Scalar::kUInt8: return element_value<std::uint8_t>(p, swap);
    case Scalar::kInt16: return element_value<std::int16_t>(p, swap);
    case Scalar::kUInt16: return element_value<std::uint16_t>(p, swap);
    case Scalar::kInt32: return element_value<std::int32_t>(p, swap);
    case Scalar::kUInt32: return element_value<std::uint32_t>(p, swap);
    case Scalar::kInt64: return element_value<std::int64_t>(p, swap);
    case Scalar::kUInt64: return element_value<std::uint64_t>(p, swap);
    case Scalar::kFloat32: return element_value<float>(p, swap);
    case Scalar::kFloat64: return element_value<double>(p, swap);
  }
  return 0;
}

std::vector<double> ascii_values(const VtpFile& f, const pugi::xml_node& array, Scalar type) {
  std::vector<double> values;
  const char* p = array.child_value();
  while (true) {
    while (*p && std::isspace(static_cast<unsigned char>(*p))) ++p;
    if (!*p) break;
    char* end = nullptr;
    const double v = std::strtod(p, &end);
    if (end == p || (*end && !std::isspace(static_cast<unsigned char>(*end)))) {
      const char* stop = p;
      while (*stop && !std::isspace(static_cast<unsigned char>(*stop))) ++stop;
      f.fail(array, fmt::format("value {}: '{}' is not a number", values.size() + 1, std::string(p, stop)));
    }
    values.push_back(type == Scalar::kFloat32 ? static_cast<double>(static_cast<float>(v)) : v);
    p = end;
  }
  return values;
}

// One header word at `pos` of `bytes`, read as the unsigned integer it is (a UInt64 above
// 2^53 would not survive a detour through double).
std::uint64_t header_word(const VtpFile& f, const pugi::xml_node& array, const std::string& bytes, std::size_t pos) {
  if (pos > bytes.size() || f.header_bytes > bytes.size() - pos)
    f.fail(array, "binary data ends inside its header (file truncated?)");
  unsigned char b[8];
  std::memcpy(b, bytes.data() + pos, f.header_bytes);
  if (f.swap_bytes) std::reverse(b, b + f.header_bytes);
  if (f.header_bytes == 8) {
    std::uint64_t v;
    std::memcpy(&v, b, 8);
    return v;
  }
  std::uint32_t v;
  std::memcpy(&v, b, 4);
  return v;
}

// Deflate (RFC 1951), zlib's format, cannot expand data by more than 1032:1 (zlib's
// technical notes, "Maximum Compression Factor"): a block announcing more than that many
// bytes per compressed byte is corrupt, and is rejected before any memory is reserved for it.
constexpr std::uint64_t kDeflateMaxExpansion = 1032;

// The data bytes of [header][data] starting at `start` of `bytes`. Every size read from
// the header is checked against the bytes that are there before it is used (no arithmetic
// that could wrap, no allocation the data cannot fill).
std::string unpack(const VtpFile& f, const pugi::xml_node& array, const std::string& bytes, std::size_t start) {
  const std::size_t hb = f.header_bytes;
  if (!f.zlib) {
    const std::uint64_t n = header_word(f, array, bytes, start);
    const std::size_t available = bytes.size() - start - hb;
    if (n > available)
      f.fail(array, fmt::format("header announces {} bytes but only {} follow (file truncated?)", n, available));
    return bytes.substr(start + hb, n);
  }
  const std::uint64_t blocks = header_word(f, array, bytes, start);
  const std::uint64_t block_size = header_word(f, array, bytes, start + hb);
  const std::uint64_t last_size = header_word(f, array, bytes, start + 2 * hb);
  if (blocks > (bytes.size() - start) / hb - 3)
    f.fail(array, fmt::format("compression header announces {} blocks but the data ends before their sizes (corrupt header)", blocks));
  std::size_t pos = start + (3 + blocks) * hb;
  std::string out;
  for (std::uint64_t b = 0; b < blocks; ++b) {
    const std::uint64_t packed = header_word(f, array, bytes, start + (3 + b) * hb);
    const std::uint64_t size = (b + 1 == blocks && last_size != 0) ? last_size : block_size;
    if (packed > bytes.size() - pos)
      f.fail(array, fmt::format("compressed block {} runs past the end of the data (file truncated?)", b + 1));
    if (size > kDeflateMaxExpansion * packed)
      f.fail(array, fmt::format("compression header: block {} of {} compressed bytes announces {} bytes, more than "
                                "zlib can expand them to ({}:1)", b + 1, packed, size, kDeflateMaxExpansion));
    std::string block(size, '\0');
    uLongf got = static_cast<uLongf>(size);
    const int rc = uncompress(reinterpret_cast<Bytef*>(block.data()), &got,
                              reinterpret_cast<const Bytef*>(bytes.data() + pos), static_cast<uLong>(packed));
    if (rc != Z_OK || got != size)
      f.fail(array, fmt::format("zlib block {} of {} does not decompress to {} bytes (zlib code {})", b + 1, blocks, size, rc));
    out += block;
    pos += packed;
  }
  return out;
}

std::string decoded(const VtpFile& f, const pugi::xml_node& array, std::string_view base64) {
  auto bytes = decode_base64(base64);
  if (!bytes) f.fail(array, "data is not valid base64");
  return *bytes;
}

std::string binary_bytes(const VtpFile& f, const pugi::xml_node& array, const std::string& format) {
  if (format == "binary") return unpack(f, array, decoded(f, array, array.child_value()), 0);
  if (!f.has_appended) f.fail(array, "format=\"appended\" but the file has no <AppendedData>");
  const auto attr = array.attribute("offset");
  char* end = nullptr;
  const unsigned long long offset = std::strtoull(attr.value(), &end, 10);
  if (!attr || end == attr.value() || *end || offset > f.appended.size())
    f.fail(array, fmt::format("offset \"{}\" is not a position in the appended data ({} bytes)", attr.value(), f.appended.size()));
  if (f.appended_base64) return unpack(f, array, decoded(f, array, std::string_view(f.appended).substr(offset)), 0);
  return unpack(f, array, f.appended, offset);
}

// The values of a DataArray, converted to double (exact for every integer a mesh holds).
// `expected`: the number of values the array must hold (nullopt: any).
std::vector<double> array_values(const VtpFile& f, const pugi::xml_node& array, std::optional<std::size_t> expected) {
  const ScalarName& type = scalar_of(f, array);
  const std::string format = array.attribute("format").as_string("ascii");
  std::vector<double> values;
  if (format == "ascii") {
    values = ascii_values(f, array, type.type);
  } else if (format == "binary" || format == "appended") {
    const std::string bytes = binary_bytes(f, array, format);
    if (bytes.size() % type.bytes != 0)
      f.fail(array, fmt::format("{} data bytes are not a whole number of {} values", bytes.size(), type.name));
    for (std::size_t i = 0; i < bytes.size(); i += type.bytes) values.push_back(binary_value(type.type, bytes.data() + i, f.swap_bytes));
  } else {
    f.fail(array, fmt::format("format \"{}\" is not ascii, binary or appended", format));
  }
  if (expected && values.size() != *expected) f.fail(array, fmt::format("{} values, expected {}", values.size(), *expected));
  for (double v : values)
    if (!std::isfinite(v)) f.fail(array, fmt::format("value {} is not finite", v));
  return values;
}

pugi::xml_node named_array(const VtpFile& f, const pugi::xml_node& parent, const char* name) {
  for (auto a : parent.children("DataArray"))
    if (std::string(a.attribute("Name").value()) == name) return a;
  f.fail(parent, fmt::format("no <DataArray Name=\"{}\">", name));
}

std::size_t count_attribute(const VtpFile& f, const pugi::xml_node& node, const char* name) {
  const auto attr = node.attribute(name);
  if (!attr) return 0;
  char* end = nullptr;
  errno = 0;
  const long long n = std::strtoll(attr.value(), &end, 10);
  if (end == attr.value() || *end || n < 0 || errno == ERANGE)
    f.fail(node, fmt::format("{}=\"{}\" is not a count", name, attr.value()));
  // Triangle vertex indices are int (anatomy::TriangleMesh): no count can exceed that.
  if (n > std::numeric_limits<int>::max() / 3)
    f.fail(node, fmt::format("{}=\"{}\" is more than a mesh can hold ({})", name, attr.value(), std::numeric_limits<int>::max() / 3));
  return static_cast<std::size_t>(n);
}

std::size_t as_index(const VtpFile& f, const pugi::xml_node& array, double v, std::size_t limit, std::size_t i) {
  if (v != std::floor(v) || v < 0 || v >= static_cast<double>(limit))
    f.fail(array, fmt::format("value {} ({}) is not an index below {}", i + 1, v, limit));
  return static_cast<std::size_t>(v);
}

// Fan triangles of the piece's polygons, vertex indices shifted by `first_vertex`.
void read_polys(const VtpFile& f, const pugi::xml_node& piece, std::size_t points, std::size_t first_vertex, std::vector<int>& tri) {
  const std::size_t polys = count_attribute(f, piece, "NumberOfPolys");
  if (polys == 0) return;
  const auto node = piece.child("Polys");
  if (!node) f.fail(piece, fmt::format("NumberOfPolys=\"{}\" but no <Polys>", polys));
  const auto offsets_node = named_array(f, node, "offsets");
  const auto conn_node = named_array(f, node, "connectivity");
  // VTK writes end offsets; accept a leading 0 (start offsets + final end) too.
  std::vector<double> offsets = array_values(f, offsets_node, std::nullopt);
  if (offsets.size() == polys + 1 && offsets.front() == 0) offsets.erase(offsets.begin());
  if (offsets.size() != polys) f.fail(offsets_node, fmt::format("{} values, expected NumberOfPolys = {}", offsets.size(), polys));
  // The connectivity first, so that every offset is checked against its length.
  const std::vector<double> conn = array_values(f, conn_node, std::nullopt);
  std::size_t begin = 0;
  std::vector<std::size_t> ends;
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    const double e = offsets[i];
    if (e != std::floor(e) || e < static_cast<double>(begin) + 3)
      f.fail(offsets_node, fmt::format("cell {} ends at offset {}: a polygon needs at least 3 vertices after offset {}", i + 1, e, begin));
    if (e > static_cast<double>(conn.size()))
      f.fail(offsets_node, fmt::format("cell {} ends at offset {}, past the {} connectivity values", i + 1, e, conn.size()));
    begin = static_cast<std::size_t>(e);
    ends.push_back(begin);
  }
  const std::size_t used = ends.empty() ? 0 : ends.back();
  if (conn.size() != used) f.fail(conn_node, fmt::format("{} values, expected {}", conn.size(), used));
  begin = 0;
  for (std::size_t end : ends) {
    auto vertex = [&](std::size_t k) { return static_cast<int>(first_vertex + as_index(f, conn_node, conn[k], points, k)); };
    for (std::size_t k = begin + 1; k + 1 < end; ++k) tri.insert(tri.end(), {vertex(begin), vertex(k), vertex(k + 1)});
    begin = end;
  }
}

void read_piece(const VtpFile& f, const pugi::xml_node& piece, std::vector<double>& xyz, std::vector<int>& tri) {
  if (count_attribute(f, piece, "NumberOfStrips") > 0) f.fail(piece, "triangle strips are not supported (NumberOfStrips > 0)");
  const std::size_t points = count_attribute(f, piece, "NumberOfPoints");
  if (points == 0) f.fail(piece, "NumberOfPoints is missing or 0");
  const auto array = piece.child("Points").child("DataArray");
  if (!array) f.fail(piece, "no <Points><DataArray>");
  if (array.attribute("NumberOfComponents").as_int(1) != 3)
    f.fail(array, fmt::format("NumberOfComponents=\"{}\", expected 3", array.attribute("NumberOfComponents").value()));
  const std::size_t first_vertex = xyz.size() / 3;
  const std::vector<double> p = array_values(f, array, 3 * points);
  xyz.insert(xyz.end(), p.begin(), p.end());
  read_polys(f, piece, points, first_vertex, tri);
}

// Splits off the appended data: raw bytes may hold anything, so the XML parser only sees
// the text up to the '_' that starts it (VTK's own reader does the same).
std::string xml_part(VtpFile& f, const std::string& text) {
  const std::size_t tag = text.find("<AppendedData");
  if (tag == std::string::npos) return text;
  const std::size_t close = text.find('>', tag);
  const std::size_t mark = close == std::string::npos ? close : text.find('_', close);
  if (mark == std::string::npos)
    throw Error(fmt::format("{}:{}: <AppendedData>: no '_' marking the start of the data", f.origin, f.line_at(tag)));
  f.has_appended = true;
  const std::string head = text.substr(0, mark);
  f.appended = text.substr(mark + 1);
  pugi::xml_document tag_doc;
  tag_doc.load_string((text.substr(tag, close + 1 - tag) + "</AppendedData>").c_str());
  const std::string encoding = tag_doc.child("AppendedData").attribute("encoding").as_string("raw");
  if (encoding == "base64") {
    f.appended_base64 = true;
    f.appended = f.appended.substr(0, f.appended.rfind("</AppendedData>"));
  } else if (encoding != "raw") {
    throw Error(fmt::format("{}:{}: <AppendedData>: encoding \"{}\" is not raw or base64", f.origin, f.line_at(tag), encoding));
  }
  return head + "</AppendedData></VTKFile>";
}

void read_settings(VtpFile& f, const pugi::xml_node& root) {
  const std::string order = root.attribute("byte_order").as_string("LittleEndian");
  if (order != "LittleEndian" && order != "BigEndian") f.fail(root, fmt::format("byte_order \"{}\" is not LittleEndian or BigEndian", order));
  f.swap_bytes = (order == "LittleEndian") != host_is_little_endian();
  const std::string header = root.attribute("header_type").as_string("UInt32");
  if (header != "UInt32" && header != "UInt64") f.fail(root, fmt::format("header_type \"{}\" is not UInt32 or UInt64", header));
  f.header_bytes = header == "UInt64" ? 8 : 4;
  const std::string compressor = root.attribute("compressor").value();
  if (!compressor.empty() && compressor != "vtkZLibDataCompressor")
    f.fail(root, fmt::format("compressor \"{}\" is not supported (only vtkZLibDataCompressor)", compressor));
  f.zlib = !compressor.empty();
}

}  // namespace

anatomy::TriangleMesh parse_vtp_mesh(const std::string& text, const std::string& origin, double scale_to_m) {
  check_mesh_scale(origin, scale_to_m);
  VtpFile f;
  f.origin = origin;
  f.text = &text;
  const std::string xml = xml_part(f, text);
  pugi::xml_document doc;
  const auto parsed = doc.load_buffer(xml.data(), xml.size());
  if (!parsed)
    throw Error(fmt::format("{}:{}: not well-formed XML ({})", origin, f.line_at(parsed.offset), parsed.description()));
  const auto root = doc.child("VTKFile");
  if (!root) throw Error(origin + ": not a VTK XML file (no <VTKFile> root element)");
  if (std::string(root.attribute("type").value()) != "PolyData")
    f.fail(root, fmt::format("type \"{}\" is not PolyData", root.attribute("type").value()));
  read_settings(f, root);
  const auto poly = root.child("PolyData");
  if (!poly.child("Piece")) f.fail(poly ? poly : root, "no <PolyData><Piece>");
  std::vector<double> xyz;
  std::vector<int> tri;
  for (auto piece : poly.children("Piece")) read_piece(f, piece, xyz, tri);
  anatomy::TriangleMesh mesh;
  mesh.vertices_m = Eigen::Map<const Eigen::Matrix3Xd>(xyz.data(), 3, static_cast<Eigen::Index>(xyz.size() / 3)) * scale_to_m;
  mesh.triangles = Eigen::Map<const Eigen::Matrix3Xi>(tri.data(), 3, static_cast<Eigen::Index>(tri.size() / 3));
  mesh.source = mesh_source(origin, scale_to_m);
  return mesh;
}

anatomy::TriangleMesh read_vtp_mesh(const std::string& path, double scale_to_m) {
  check_mesh_scale(path, scale_to_m);
  return parse_vtp_mesh(read_text_file(path), path, scale_to_m);
}

// ---------------------------------------------------------------------------------------
// Writing

namespace {

constexpr std::size_t kBlockBytes = 32768;  // VTK's default vtkZLibDataCompressor block size

template <class T>
std::string raw_bytes(const T* data, std::size_t count) {
  return std::string(reinterpret_cast<const char*>(data), count * sizeof(T));
}

std::string header_bytes(const std::vector<std::uint64_t>& words, bool uint64) {
  std::string out;
  for (std::uint64_t w : words) {
    if (uint64) {
      out += raw_bytes(&w, 1);
    } else {
      const auto v = static_cast<std::uint32_t>(w);
      out += raw_bytes(&v, 1);
    }
  }
  return out;
}

// [header][data] of one array; header and data base64-encoded apart when `base64` (as VTK does).
std::string packed(const std::string& data, const VtpWriteOptions& o, bool base64) {
  std::string header;
  std::string body;
  if (!o.zlib) {
    header = header_bytes({data.size()}, o.header_uint64);
    body = data;
  } else {
    const std::size_t blocks = (data.size() + kBlockBytes - 1) / kBlockBytes;
    std::vector<std::uint64_t> words{blocks, kBlockBytes, data.size() % kBlockBytes};
    for (std::size_t b = 0; b < blocks; ++b) {
      const std::size_t n = std::min(kBlockBytes, data.size() - b * kBlockBytes);
      std::string out(compressBound(static_cast<uLong>(n)), '\0');
      uLongf got = static_cast<uLongf>(out.size());
      if (compress2(reinterpret_cast<Bytef*>(out.data()), &got, reinterpret_cast<const Bytef*>(data.data() + b * kBlockBytes),
                    static_cast<uLong>(n), Z_DEFAULT_COMPRESSION) != Z_OK)
        throw Error("zlib compression failed while writing a .vtp mesh");
      out.resize(got);
      body += out;
      words.push_back(got);
    }
    header = header_bytes(words, o.header_uint64);
  }
  return base64 ? encode_base64(header) + encode_base64(body) : header + body;
}

struct Arrays {
  std::vector<double> points;
  std::vector<std::int32_t> connectivity, offsets;
};

Arrays arrays_of(const anatomy::TriangleMesh& mesh) {
  Arrays a;
  a.points.assign(mesh.vertices_m.data(), mesh.vertices_m.data() + mesh.vertices_m.size());
  a.connectivity.assign(mesh.triangles.data(), mesh.triangles.data() + mesh.triangles.size());
  for (Eigen::Index t = 1; t <= mesh.triangle_count(); ++t) a.offsets.push_back(static_cast<std::int32_t>(3 * t));
  return a;
}

template <class T>
std::string ascii_text(const std::vector<T>& v, std::size_t per_line) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i % per_line == 0) s += "\n          ";
    if constexpr (std::is_floating_point_v<T>)
      s += fmt::format("{:.17g} ", v[i]);
    else
      s += fmt::format("{} ", v[i]);
  }
  return s + "\n        ";
}

}  // namespace

std::string vtp_mesh_text(const anatomy::TriangleMesh& mesh, const VtpWriteOptions& o) {
  if (!host_is_little_endian()) throw Error("writing .vtp meshes is implemented for little-endian hosts only");
  const Arrays a = arrays_of(mesh);
  const bool appended = o.format == VtpDataFormat::kAppendedRaw || o.format == VtpDataFormat::kAppendedBase64;
  const bool binary = o.format != VtpDataFormat::kAscii;
  std::string appended_data;
  auto data_array = [&](const char* type, const char* name, int components, const std::string& bytes, const std::string& ascii) {
    std::string head = fmt::format(R"(<DataArray type="{}" Name="{}" NumberOfComponents="{}")", type, name, components);
    if (!binary) return head + R"( format="ascii">)" + ascii + "</DataArray>";
    if (!appended) return head + R"( format="binary">)" + packed(bytes, o, true) + "</DataArray>";
    head += fmt::format(R"( format="appended" offset="{}"/>)", appended_data.size());
    appended_data += packed(bytes, o, o.format == VtpDataFormat::kAppendedBase64);
    return head;
  };
  const std::string points = data_array("Float64", "Points", 3, raw_bytes(a.points.data(), a.points.size()), ascii_text(a.points, 3));
  const std::string conn = data_array("Int32", "connectivity", 1, raw_bytes(a.connectivity.data(), a.connectivity.size()),
                                      ascii_text(a.connectivity, 3));
  const std::string offs = data_array("Int32", "offsets", 1, raw_bytes(a.offsets.data(), a.offsets.size()), ascii_text(a.offsets, 12));
  std::string s = "<?xml version=\"1.0\"?>\n";
  s += fmt::format(R"(<VTKFile type="PolyData" version="1.0" byte_order="LittleEndian" header_type="{}"{}>)",
                   o.header_uint64 ? "UInt64" : "UInt32", binary && o.zlib ? R"( compressor="vtkZLibDataCompressor")" : "");
  std::string source = mesh.source.empty() ? "(none)" : mesh.source;
  for (std::size_t i; (i = source.find("--")) != std::string::npos;) source.replace(i, 2, "- -");  // not allowed in XML comments
  s += "\n  <!-- ahtsim triangle mesh, metres; source: " + source + " -->\n  <PolyData>\n";
  s += fmt::format(R"(    <Piece NumberOfPoints="{}" NumberOfVerts="0" NumberOfLines="0" NumberOfStrips="0" NumberOfPolys="{}">)",
                   mesh.vertex_count(), mesh.triangle_count());
  s += "\n      <Points>\n        " + points + "\n      </Points>\n      <Polys>\n        " + conn + "\n        " + offs +
       "\n      </Polys>\n    </Piece>\n  </PolyData>\n";
  if (appended)
    s += fmt::format("  <AppendedData encoding=\"{}\">\n   _", o.format == VtpDataFormat::kAppendedRaw ? "raw" : "base64") +
         appended_data + "\n  </AppendedData>\n";
  return s + "</VTKFile>\n";
}

void write_vtp_mesh(const std::string& path, const anatomy::TriangleMesh& mesh, const VtpWriteOptions& options) {
  write_file_atomically(path, vtp_mesh_text(mesh, options));
}

}  // namespace ahtsim::io
