#include "ahtsim/io/mesh_file.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "ahtsim/error.h"
#include "ahtsim/io/obj_mesh.h"
#include "ahtsim/io/vtp_mesh.h"

namespace ahtsim::io {
namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

[[noreturn]] void unknown_extension(const std::string& path) {
  throw Error(fmt::format("{}: unknown mesh format '{}' (known: .vtp, .obj)", path, lower_extension(path)));
}

}  // namespace

anatomy::TriangleMesh read_mesh(const std::string& path, double scale_to_m) {
  const std::string ext = lower_extension(path);
  if (ext == ".vtp") return read_vtp_mesh(path, scale_to_m);
  if (ext == ".obj") return read_obj_mesh(path, scale_to_m);
  unknown_extension(path);
}

void write_mesh(const std::string& path, const anatomy::TriangleMesh& mesh) {
  const std::string ext = lower_extension(path);
  if (ext == ".vtp") return write_vtp_mesh(path, mesh);
  if (ext == ".obj") return write_obj_mesh(path, mesh);
  unknown_extension(path);
}

std::string mesh_source(const std::string& path, double scale_to_m) {
  if (scale_to_m == 1.0) return path;
  return fmt::format("{} (coordinates x {:.17g} to metres)", path, scale_to_m);
}

void check_mesh_scale(const std::string& path, double scale_to_m) {
  if (!(std::isfinite(scale_to_m) && scale_to_m > 0))
    throw Error(fmt::format("{}: unit scale {} is not a positive number", path, scale_to_m));
}

}  // namespace ahtsim::io
