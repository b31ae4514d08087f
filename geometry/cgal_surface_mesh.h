// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file cgal_surface_mesh.h
/// INTERNAL: included only by the two CGAL translation units (mesh_check.cpp, slicing.cpp).
/// The TriangleMesh -> CGAL::Surface_mesh conversion they share.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include "geometry/triangle_mesh.h"

namespace driftstrip::cgal {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;

/// Build a Surface_mesh from a welded, manifold, consistently oriented triangle mesh, face by face with
/// Surface_mesh::add_face (the halfedge construction that CGAL's polygon_soup_to_polygon_mesh runs too),
/// which refuses a face that would give an edge a third face, run an edge twice in the same direction or
/// leave a vertex that is not a single fan: so the soup needs no separate validation pass (that pass,
/// with its std::set of edges, was a third of the slicer's set-up).
/// @param[in] m triangle mesh
/// @param[out] out the surface mesh (cleared first)
/// @return false if the triangles do not form a polygon mesh (non-manifold or pinched vertices,
///         inconsistent orientation, degenerate faces)
inline bool to_surface_mesh(const TriangleMesh& m, SurfaceMesh& out) {
  out.clear();
  out.reserve(static_cast<SurfaceMesh::size_type>(m.vertices.size()), static_cast<SurfaceMesh::size_type>(3 * m.faces.size() / 2),
              static_cast<SurfaceMesh::size_type>(m.faces.size()));
  std::vector<SurfaceMesh::Vertex_index> v;
  v.reserve(m.vertices.size());
  for (const auto& p : m.vertices) v.push_back(out.add_vertex(Kernel::Point_3(p.x(), p.y(), p.z())));
  for (const auto& f : m.faces) {
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) return false;
    if (out.add_face(v[f[0]], v[f[1]], v[f[2]]) == SurfaceMesh::null_face()) return false;
  }
  return true;
}

}  // namespace driftstrip::cgal
