#include "ahtsim/io/obj_mesh.h"

#include <cmath>
#include <vector>

#include <fmt/format.h>
#include <tiny_obj_loader.h>

#include "ahtsim/error.h"
#include "ahtsim/io/atomic_file.h"
#include "ahtsim/io/mesh_file.h"

namespace ahtsim::io {

namespace {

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
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;  // fan-split below, the same way as the .vtp reader
  config.vertex_color = false;
  config.mtl_search_path = "";
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(path, config)) {
    std::string why = reader.Error();
    while (!why.empty() && (why.back() == '\n' || why.back() == '\r')) why.pop_back();
    throw Error(fmt::format("{}: not a readable Wavefront .obj file ({})", path, why.empty() ? "cannot open" : why));
  }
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
