// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file mesh_check.h
/// Checks that tell whether a triangle mesh is a usable hull. The implementation uses CGAL
/// (self-intersection test on a Surface_mesh); this header is plain C++ so that callers do not
/// compile CGAL.
#include "geometry/triangle_mesh.h"

#include <optional>
#include <string>
#include <vector>

namespace driftstrip {

/// One defect that makes a mesh unusable as a hull unless the user accepts it by name.
struct MeshDefect {
  std::string kind;                    ///< the name --accept-defects takes: "self-intersections", "duplicate-faces",
                                       ///< "non-manifold-edges", "inconsistent-orientation", "inward-normals"
  int count = 0;                       ///< how many faces, edges or pairs
  std::string message;                 ///< what, how many, where, and the fix
  std::vector<int> faces;              ///< #P faces involved (the first few), indices into the welded mesh
  std::vector<Eigen::Vector3d> points;  ///< #P their centroids (m, mesh frame)
};

/// Names of the defects check_mesh reports (the values --accept-defects takes).
const std::vector<std::string>& mesh_defect_kinds();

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
  std::vector<MeshDefect> defects;    ///< defects that make the hull unusable (not accepted), with where they are
  std::vector<std::string> errors;    ///< the messages of `defects` and of fatal input faults, each with the fix
  std::vector<std::string> warnings;  ///< defects that were tolerated, accepted or repaired
};

/// Options of check_mesh.
struct MeshCheckOptions {
  bool test_self_intersections = true;  ///< O(F log F) with CGAL's AABB tree; skipped for non-manifold meshes
  bool repair_orientation = true;       ///< flip inward normals (with a warning) instead of an error
  /// With a waterline, only faces reaching below it are tested for self-intersections: crossings of faces
  /// wholly above it change neither the hydrostatics nor the sections (both use the hull below it only).
  std::optional<double> waterline_z_m;
  /// Defect kinds (mesh_defect_kinds()) the user accepts: reported as warnings instead of errors.
  std::vector<std::string> accept;
};

/// Check a welded mesh and, if asked, repair its global orientation in place.
/// @param[in,out] mesh welded triangle mesh (see weld_vertices)
/// @param[in] opt what to test and repair
/// @return the report; report.errors is empty when the mesh can be used as a hull
MeshReport check_mesh(TriangleMesh& mesh, const MeshCheckOptions& opt = {});

}  // namespace driftstrip
