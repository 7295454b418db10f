#pragma once
// Exact mass properties of the solid bounded by a closed triangle mesh at uniform density
// (beyond the thesis, which used the point-cloud approximation; SPEC §10). The volume
// integrals ∫1, ∫x, ∫y, ∫z, ∫x², ∫y², ∫z², ∫xy, ∫yz, ∫zx are turned into surface integrals by
// the divergence theorem and evaluated exactly per triangle with the closed-form polynomial
// subexpressions of D. Eberly, "Polyhedral Mass Properties (Revisited)", Geometric Tools 2002
// (a simplification of B. Mirtich, J. Graphics Tools 1(2), 1996). Exact for the polyhedron
// (to rounding); the vertices are first shifted to their centroid so that a mesh far from
// its origin loses no digits.
//
// The mesh must be closed and consistently oriented: every directed edge appears once and its
// reverse once. Outward orientation gives a positive volume; an inward-oriented mesh (negative
// volume) is accepted and flipped, and the flip is stated in the source string.
#include <string>

#include "ahtsim/anatomy/mass_properties.h"
#include "ahtsim/anatomy/mesh.h"

namespace ahtsim::anatomy {

/// Edges that break closedness: directed edges that occur more than once or whose reverse
/// does not occur exactly once (0 for a closed, consistently oriented, manifold mesh).
struct MeshClosure {
  long defective_edges = 0;
  int first_vertex = -1;  ///< an example defective edge (first_vertex → second_vertex), or -1
  int second_vertex = -1;
};
MeshClosure check_closure(const TriangleMesh& mesh);

struct VolumeOptions {
  double density_kg_per_m3 = 0.0;
  /// Accept meshes with defective edges (the result is then only approximate; the count is
  /// stated in the source string). Off: such a mesh is an error.
  bool allow_defects = false;
};

/// Mass, COM and inertia about the COM of the enclosed solid. Throws ahtsim::Error naming
/// mesh.source for a non-positive density, an open mesh (unless allowed) or zero volume.
MassProperties mesh_volume_properties(const TriangleMesh& mesh, const VolumeOptions& options);

/// Signed volume enclosed by the mesh (m³; positive when outward-oriented).
double mesh_signed_volume(const TriangleMesh& mesh);

}  // namespace ahtsim::anatomy
