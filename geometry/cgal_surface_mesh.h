// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file cgal_surface_mesh.h
/// INTERNAL: included only by the two CGAL translation units (mesh_check.cpp, slicing.cpp).
/// The TriangleMesh -> CGAL::Surface_mesh conversion they share.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>

#include "geometry/triangle_mesh.h"

namespace driftstrip::cgal {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;

/// Build a Surface_mesh from a welded, manifold, consistently oriented triangle mesh.
/// @param[in] m triangle mesh
/// @param[out] out the surface mesh (cleared first)
/// @return false if the triangles do not form a polygon mesh (non-manifold or pinched vertices)
inline bool to_surface_mesh(const TriangleMesh& m, SurfaceMesh& out) {
  std::vector<Kernel::Point_3> points;
  points.reserve(m.vertices.size());
  for (const auto& v : m.vertices) points.emplace_back(v.x(), v.y(), v.z());
  std::vector<std::vector<std::size_t>> polygons;
  polygons.reserve(m.faces.size());
  for (const auto& f : m.faces) polygons.push_back({std::size_t(f[0]), std::size_t(f[1]), std::size_t(f[2])});
  namespace PMP = CGAL::Polygon_mesh_processing;
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons)) return false;
  out.clear();
  PMP::polygon_soup_to_polygon_mesh(points, polygons, out);
  return true;
}

}  // namespace driftstrip::cgal
