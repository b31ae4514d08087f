// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file mesh_check.h
/// Checks that tell whether a triangle mesh is a usable hull. The implementation uses CGAL
/// (self-intersection test on a Surface_mesh); this header is plain C++ so that callers do not
/// compile CGAL.
#include "geometry/triangle_mesh.h"

#include <string>
#include <vector>

namespace driftstrip {

/// What check_mesh found.
struct MeshReport {
  int triangles = 0, vertices = 0;
  std::array<Eigen::Vector3d, 2> bounding_box{};
  int connected_components = 0;
  int border_edges = 0;               ///< edges with one face: an open deck is fine, a hole below the waterline is not
  double border_z_min_m = 0;          ///< lowest point of any border edge (m, mesh frame)
  int non_manifold_edges = 0;         ///< edges with three or more faces
  int inconsistent_edges = 0;         ///< edges whose two faces run it in the same direction (orientation flips)
  int degenerate_faces = 0;           ///< faces with (near) zero area
  int duplicate_faces = 0;            ///< faces with the same three vertices as another face
  int self_intersections = 0;         ///< pairs of faces that intersect other than at shared edges/vertices; -1 when not tested
  double signed_volume_m3 = 0;        ///< > 0: outward, < 0: inward normals
  bool inverted = false;              ///< normals point inward
  std::vector<std::string> errors;    ///< defects that make the hull unusable, each with the fix
  std::vector<std::string> warnings;  ///< defects that were tolerated or repaired
};

/// Options of check_mesh.
struct MeshCheckOptions {
  bool test_self_intersections = true;  ///< O(F log F) with CGAL's AABB tree; skipped for non-manifold meshes
  bool repair_orientation = true;       ///< flip inward normals (with a warning) instead of an error
};

/// Check a welded mesh and, if asked, repair its global orientation in place.
/// @param[in,out] mesh welded triangle mesh (see weld_vertices)
/// @param[in] opt what to test and repair
/// @return the report; report.errors is empty when the mesh can be used as a hull
MeshReport check_mesh(TriangleMesh& mesh, const MeshCheckOptions& opt = {});

}  // namespace driftstrip
