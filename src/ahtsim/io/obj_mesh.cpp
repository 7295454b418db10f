#include "ahtsim/io/obj_mesh.h"

#include <charconv>
#include <initializer_list>
#include <limits>
#include <cmath>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <tiny_obj_loader.h>

#include "ahtsim/error.h"
#include "ahtsim/io/atomic_file.h"
#include "ahtsim/io/mesh_file.h"
#include "ahtsim/io/text_fields.h"

namespace ahtsim::io {

namespace {

// Vertices defined so far.
struct ObjCounts {
  long long vertices = 0;
};

void check_numbers(const std::string& origin, std::size_t line, const std::vector<std::string_view>& fields,
                   const char* keyword, std::initializer_list<std::size_t> allowed, const char* layout) {
  const std::size_t n = fields.size() - 1;
  bool count_ok = false;
  for (std::size_t a : allowed) count_ok = count_ok || n == a;
  if (!count_ok)
    throw Error(fmt::format("{}:{}: '{}' line has {} numbers, expected {}", origin, line, keyword, n, layout));
  for (std::size_t k = 1; k < fields.size(); ++k)
    if (!parse_finite_number(fields[k]))
      throw Error(fmt::format("{}:{}: '{}' line, number {}: '{}' is not a finite decimal number", origin, line,
                              keyword, k, excerpt(fields[k])));
}

// One part of an index triple (v, vt or vn); `count`: how many of that kind are defined.
void check_index(const std::string& origin, std::size_t line, std::string_view part, const char* what,
                 long long count, bool required) {
  if (part.empty()) {
    if (required) throw Error(fmt::format("{}:{}: a {} index is missing", origin, line, what));
    return;
  }
  long long i = 0;
  const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), i);
  if (ec != std::errc() || end != part.data() + part.size() || i == 0 || i > count || i < -count)
    throw Error(fmt::format("{}:{}: {} index '{}' is not a whole number in 1..{} (or -1..-{} counted back)", origin,
                            line, what, excerpt(part), count, count));
}

void check_element(const std::string& origin, std::size_t line, const std::vector<std::string_view>& fields,
                   const ObjCounts& seen, long long vertex_total, std::size_t min_refs) {
  if (fields.size() - 1 < min_refs)
    throw Error(fmt::format("{}:{}: '{}' line has {} vertices, at least {} needed", origin, line, fields[0],
                            fields.size() - 1, min_refs));
  for (std::size_t k = 1; k < fields.size(); ++k) {
    std::string_view parts[3];
    std::string_view rest = fields[k];
    std::size_t n = 0;
    for (;; ++n) {
      const std::size_t slash = rest.find('/');
      if (n == 2 && slash != std::string_view::npos)
        throw Error(fmt::format("{}:{}: vertex reference '{}' has more than v/vt/vn", origin, line, excerpt(fields[k])));
      parts[n] = rest.substr(0, slash);
      if (slash == std::string_view::npos) break;
      rest.remove_prefix(slash + 1);
    }
    // A positive vertex index may name a vertex defined later in the file (it is absolute);
    // a negative one counts back from the vertices defined so far.
    const bool back = !parts[0].empty() && parts[0].front() == '-';
    check_index(origin, line, parts[0], "vertex", back ? seen.vertices : vertex_total, true);
    // Texture and normal indices are not used (obj_mesh.h): whole numbers within int suffice.
    check_index(origin, line, parts[1], "texture coordinate", std::numeric_limits<int>::max(), false);
    check_index(origin, line, parts[2], "normal", std::numeric_limits<int>::max(), false);
  }
}

// Checks every line (see obj_mesh.h) before tinyobjloader parses the text.
void check_obj_text(const std::string& origin, const std::string& text) {
  const auto lines = split_lines(text);
  long long vertex_total = 0;
  for (auto l : lines) {
    const auto fields = split_whitespace(l);
    if (!fields.empty() && fields[0] == "v") ++vertex_total;
  }
  ObjCounts seen;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::size_t line = i + 1;
    const auto fields = split_whitespace(lines[i]);
    if (fields.empty() || fields[0].front() == '#') continue;
    const std::string_view key = fields[0];
    if (key == "v") {
      check_numbers(origin, line, fields, "v", {3, 4, 6, 7}, "x y z (and w, or r g b [a])");
      ++seen.vertices;
    } else if (key == "vt") {
      check_numbers(origin, line, fields, "vt", {1, 2, 3}, "u [v [w]]");
    } else if (key == "vn") {
      check_numbers(origin, line, fields, "vn", {3}, "x y z");
    } else if (key == "f") {
      check_element(origin, line, fields, seen, vertex_total, 3);
    } else if (key == "l") {
      check_element(origin, line, fields, seen, vertex_total, 2);
    } else if (key == "p") {
      check_element(origin, line, fields, seen, vertex_total, 1);
    } else if (key != "g" && key != "o" && key != "s" && key != "usemtl" && key != "mtllib") {
      // Not quoted: a file that is not .obj at all would have its line repeated.
      throw Error(fmt::format("{}:{}: not a supported Wavefront .obj line (keywords: v vt vn f l p g o s usemtl mtllib)",
                              origin, line));
    }
  }
}

// Fan triangulation of all faces of all shapes, with index checks.
Eigen::Matrix3Xi obj_triangles(const std::string& path, const std::vector<tinyobj::shape_t>& shapes,
                               Eigen::Index vertex_count) {
  std::vector<int> tri;
  for (const auto& shape : shapes) {
    std::size_t first = 0;
    for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
      const std::size_t n = shape.mesh.num_face_vertices[f];
      auto index = [&](std::size_t k) {
        const int v = shape.mesh.indices[first + k].vertex_index;
        if (v < 0 || v >= vertex_count)
          throw Error(fmt::format("{}: face {} of '{}': vertex index {} outside 1..{}", path, f + 1,
                                  shape.name, v + 1, vertex_count));
        return v;
      };
      if (n < 3) throw Error(fmt::format("{}: face {} of '{}' has {} vertices (at least 3 needed)", path, f + 1, shape.name, n));
      for (std::size_t k = 1; k + 1 < n; ++k) tri.insert(tri.end(), {index(0), index(k), index(k + 1)});
      first += n;
    }
  }
  return Eigen::Map<const Eigen::Matrix3Xi>(tri.data(), 3, static_cast<Eigen::Index>(tri.size() / 3));
}

}  // namespace

anatomy::TriangleMesh read_obj_mesh(const std::string& path, double scale_to_m) {
  check_mesh_scale(path, scale_to_m);
  return parse_obj_mesh(read_text_file(path), path, scale_to_m);
}

anatomy::TriangleMesh parse_obj_mesh(const std::string& text, const std::string& path, double scale_to_m) {
  check_mesh_scale(path, scale_to_m);
  check_obj_text(path, text);
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;  // fan-split below, the same way as the .vtp reader
  config.vertex_color = false;
  config.mtl_search_path = "";
  tinyobj::ObjReader reader;
  // No material file is read (the mesh needs none); tinyobjloader's own message is not
  // quoted because it may hold a line of the file.
  if (!reader.ParseFromString(text, "", config))
    throw Error(fmt::format("{}: not a readable Wavefront .obj file (tinyobjloader rejects it)", path));
  const auto& v = reader.GetAttrib().vertices;
  if (v.empty()) throw Error(path + ": no vertex ('v x y z' line) in the .obj file");
  anatomy::TriangleMesh mesh;
  mesh.vertices_m = Eigen::Map<const Eigen::Matrix<tinyobj::real_t, 3, Eigen::Dynamic>>(
                        v.data(), 3, static_cast<Eigen::Index>(v.size() / 3))
                        .cast<double>() *
                    scale_to_m;
  mesh.triangles = obj_triangles(path, reader.GetShapes(), mesh.vertex_count());
  mesh.source = mesh_source(path, scale_to_m);
  return mesh;
}

std::string obj_mesh_text(const anatomy::TriangleMesh& mesh) {
  std::string s = fmt::format("# ahtsim triangle mesh, metres; source: {}\n", mesh.source.empty() ? "(none)" : mesh.source);
  for (Eigen::Index i = 0; i < mesh.vertex_count(); ++i)
    s += fmt::format("v {:.17g} {:.17g} {:.17g}\n", mesh.vertices_m(0, i), mesh.vertices_m(1, i), mesh.vertices_m(2, i));
  for (Eigen::Index t = 0; t < mesh.triangle_count(); ++t)
    s += fmt::format("f {} {} {}\n", mesh.triangles(0, t) + 1, mesh.triangles(1, t) + 1, mesh.triangles(2, t) + 1);
  return s;
}

void write_obj_mesh(const std::string& path, const anatomy::TriangleMesh& mesh) {
  write_file_atomically(path, obj_mesh_text(mesh));
}

}  // namespace ahtsim::io
