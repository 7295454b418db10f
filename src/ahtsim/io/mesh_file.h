#pragma once
// Triangle mesh files by extension (SPEC §10): .vtp (io/vtp_mesh) and .obj (io/obj_mesh).
#include <string>

#include "ahtsim/anatomy/mesh.h"

namespace ahtsim::io {

/// Reads a .vtp or .obj mesh (extension case-insensitive); positions × `scale_to_m`
/// (e.g. 0.001 for millimetres). Other extensions: ahtsim::Error.
anatomy::TriangleMesh read_mesh(const std::string& path, double scale_to_m = 1.0);

/// Writes a .vtp (ASCII) or .obj mesh atomically, chosen by extension.
void write_mesh(const std::string& path, const anatomy::TriangleMesh& mesh);

/// TriangleMesh::source of a mesh read from `path`: the path, and the scale unless it is 1.
std::string mesh_source(const std::string& path, double scale_to_m);

/// Throws ahtsim::Error naming `path` unless `scale_to_m` is finite and positive.
void check_mesh_scale(const std::string& path, double scale_to_m);

}  // namespace ahtsim::io
