#pragma once
// Wavefront .obj triangle meshes (SPEC §10: bone surfaces).
//
// Read with Debian's tinyobjloader (double precision build, TINYOBJLOADER_USE_DOUBLE):
// every `v x y z` line is a vertex (all groups/objects of the file form one mesh, indices as
// in the file), every `f` line a face; texture and normal indices (`f 1/2/3`, `f 1//3`) are
// ignored. Faces of n > 3 vertices are split by a fan from their first vertex (v0 v1 v2,
// v0 v2 v3, …), exactly as the .vtp reader splits polygons, so the same surface read from
// either format gives the same triangles; tinyobjloader's own triangulation is off. Lines,
// points, materials and colours are ignored. Positions are multiplied by `scale_to_m`
// (e.g. 0.001 for a file in millimetres), which `TriangleMesh::source` records.
// tinyobjloader's decimal parser is fast but not correctly rounded: a number may come back
// a few units in the last place off the nearest double (≈1e-17 m for bone coordinates).
//
// Every line is checked before tinyobjloader sees it, because tinyobjloader reads what it
// cannot parse as 0 (a coordinate `nan`, `abc` or a missing one) and does not range-check
// indices: a `v`, `vt` or `vn` line must hold only finite decimal numbers (v: x y z, with an
// optional w or r g b [a]; vt: 1 to 3; vn: 3), an index of an `f`, `l` or `p` element must
// be a whole number ≠ 0: a vertex index names an existing vertex (1..count, or negative,
// counted back from the last vertex defined before the line); texture and normal indices,
// unused, need only fit in an int. Keywords other than
// v vt vn f l p g o s usemtl mtllib (and `#` comments) are rejected, not skipped.
//
// Bad files (cannot open, a malformed line, no vertex, a face with fewer than 3 vertices or
// an index outside the vertex list) throw ahtsim::Error naming the file, the line or face,
// the field and (at most a short excerpt of) the offending value, never a whole line.
//
// Written: a comment with the mesh's source, `v` lines with 17 significant digits (reading
// back gives the same doubles) and 1-based `f a b c` lines (read back to within the parser's last-place error).
#include <string>

#include "ahtsim/anatomy/mesh.h"

namespace ahtsim::io {

anatomy::TriangleMesh read_obj_mesh(const std::string& path, double scale_to_m = 1.0);

/// The same from the text of a file; `origin` names it in messages and in the mesh's source.
anatomy::TriangleMesh parse_obj_mesh(const std::string& text, const std::string& origin, double scale_to_m = 1.0);

/// Writes atomically (io/atomic_file); positions in metres as stored.
void write_obj_mesh(const std::string& path, const anatomy::TriangleMesh& mesh);

/// The text write_obj_mesh writes.
std::string obj_mesh_text(const anatomy::TriangleMesh& mesh);

}  // namespace ahtsim::io
