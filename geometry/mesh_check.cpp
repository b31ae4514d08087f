// SPDX-License-Identifier: GPL-3.0-or-later
// One of the two translation units that include CGAL (the other is slicing.cpp).
#include "geometry/mesh_check.h"

#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include "geometry/cgal_surface_mesh.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

namespace driftstrip {
namespace {

using cgal::Kernel;
using cgal::SurfaceMesh;

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

Eigen::Vector3d centroid(const TriangleMesh& m, int f) {
  const auto& t = m.faces[f];
  return (m.vertices[t[0]] + m.vertices[t[1]] + m.vertices[t[2]]) / 3.0;
}

std::string point_text(const Eigen::Vector3d& p) {
  std::ostringstream s;
  s.precision(6);
  s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

/// Record a defect: an error, or a warning when the user accepted its kind.
void add_defect(MeshReport& r, const MeshCheckOptions& opt, MeshDefect d) {
  if (std::find(opt.accept.begin(), opt.accept.end(), d.kind) != opt.accept.end()) {
    r.warnings.push_back(d.message + " [accepted: --accept-defects " + d.kind + "]");
    return;
  }
  r.errors.push_back(d.message + " (accept it with --accept-defects " + d.kind + " if it cannot change the answer)");
  r.defects.push_back(std::move(d));
}

}  // namespace

const std::vector<std::string>& mesh_defect_kinds() {
  static const std::vector<std::string> kinds{"duplicate-faces", "non-manifold-edges", "inconsistent-orientation",
                                              "inward-normals", "self-intersections"};
  return kinds;
}

MeshReport check_mesh(TriangleMesh& mesh, const MeshCheckOptions& opt) {
  MeshReport r;
  r.triangles = static_cast<int>(mesh.faces.size());
  r.vertices = static_cast<int>(mesh.vertices.size());
  if (mesh.faces.empty()) {
    r.errors.push_back("the mesh has no triangles: give a surface mesh of the hull");
    return r;
  }
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    if (!mesh.vertices[i].allFinite()) {
      r.errors.push_back("vertex " + std::to_string(i) + " has a non-finite coordinate (NaN or infinity): fix the export");
      return r;
    }
  r.bounding_box = bounding_box(mesh);
  const double size = (r.bounding_box[1] - r.bounding_box[0]).norm();

  // Edge topology from the soup: how many faces use each undirected edge, and in which direction.
  std::vector<std::array<int, 3>> face_keys;
  face_keys.reserve(mesh.faces.size());
  std::vector<int> parent(mesh.vertices.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (int f = 0; f < r.triangles; ++f) {
    const auto& t = mesh.faces[f];
    std::array<int, 3> key = t;
    std::sort(key.begin(), key.end());
    face_keys.push_back(key);
    if (face_area_vector(mesh, f).norm() <= 1e-12 * size * size) ++r.degenerate_faces;
    for (int i = 0; i < 3; ++i) parent[find_root(parent, t[i])] = find_root(parent, t[(i + 1) % 3]);
  }
  std::sort(face_keys.begin(), face_keys.end());
  for (std::size_t i = 1; i < face_keys.size(); ++i)
    if (face_keys[i] == face_keys[i - 1]) ++r.duplicate_faces;
  const std::vector<EdgeUse> half_edges = sorted_edge_uses(mesh);
  r.border_z_min_m = INFINITY;
  for (std::size_t i = 0; i < half_edges.size();) {
    std::size_t j = i;
    int forward = 0;
    while (j < half_edges.size() && half_edges[j].a == half_edges[i].a && half_edges[j].b == half_edges[i].b) forward += half_edges[j++].forward;
    const std::size_t count = j - i;
    if (count == 1) {
      ++r.border_edges;
      r.border_z_min_m = std::min({r.border_z_min_m, mesh.vertices[half_edges[i].a].z(), mesh.vertices[half_edges[i].b].z()});
    } else if (count > 2) {
      ++r.non_manifold_edges;
    } else if (forward != 1) {
      ++r.inconsistent_edges;
    }
    i = j;
  }
  if (r.border_edges == 0) r.border_z_min_m = 0;
  std::set<int> roots;
  for (const auto& t : mesh.faces) roots.insert(find_root(parent, t[0]));
  r.connected_components = static_cast<int>(roots.size());

  for (const auto& k : opt.accept)
    if (std::find(mesh_defect_kinds().begin(), mesh_defect_kinds().end(), k) == mesh_defect_kinds().end()) {
      std::string known;
      for (const auto& n : mesh_defect_kinds()) known += (known.empty() ? "" : ", ") + n;
      throw InputError("--accept-defects: unknown defect '" + k + "' (known: " + known + ")");
    }
  if (r.duplicate_faces > 0) {
    MeshDefect d{"duplicate-faces", r.duplicate_faces, "", {}, {}};
    for (std::size_t i = 1; i < face_keys.size() && d.points.size() < 5; ++i)
      if (face_keys[i] == face_keys[i - 1]) {
        const auto& k = face_keys[i];
        d.points.push_back((mesh.vertices[k[0]] + mesh.vertices[k[1]] + mesh.vertices[k[2]]) / 3.0);
      }
    d.message = std::to_string(r.duplicate_faces) + " duplicated faces (the first near " + point_text(d.points.front()) +
                "): the export wrote some triangles twice; remove duplicates in the CAD tool";
    add_defect(r, opt, std::move(d));
  }
  if (r.non_manifold_edges > 0)
    add_defect(r, opt,
               {"non-manifold-edges", r.non_manifold_edges,
                std::to_string(r.non_manifold_edges) +
                    " non-manifold edges (three or more faces on one edge): the hull surface must be a single sheet; "
                    "remove internal faces or duplicated shells",
                {},
                {}});
  if (r.inconsistent_edges > 0)
    add_defect(r, opt,
               {"inconsistent-orientation", r.inconsistent_edges,
                std::to_string(r.inconsistent_edges) +
                    " edges where neighbouring faces have opposite orientation: re-orient the faces consistently "
                    "(e.g. 'unify normals' in the CAD or mesh tool)",
                {},
                {}});
  if (r.degenerate_faces > 0)
    r.warnings.push_back(std::to_string(r.degenerate_faces) +
                         " degenerate (zero-area) faces: they carry no area and are ignored");
  if (r.connected_components > 1)
    r.warnings.push_back(std::to_string(r.connected_components) +
                         " separate bodies: hydrostatics add them up; check that no stray part (a rudder, a box) was exported");
  if (r.border_edges > 0) {
    std::ostringstream s;
    s << r.border_edges << " border edges (open surface), lowest at z = " << r.border_z_min_m
      << " m: an open deck is fine, but the waterline must lie below z = " << r.border_z_min_m << " m";
    r.warnings.push_back(s.str());
  }

  // Frame hints: a hull is longer than it is wide or tall, and (in metres) shorter than a kilometre.
  {
    const Eigen::Vector3d ext = r.bounding_box[1] - r.bounding_box[0];
    if (ext.z() > ext.x() && ext.z() > ext.y())
      r.warnings.push_back("the mesh is taller (z) than it is long: if the file has y up, give --up y");
    else if (ext.y() > ext.x())
      r.warnings.push_back("the mesh is wider (y) than it is long (x): x must run along the ship; check the export axes");
    if (ext.maxCoeff() > 1000.0)
      r.warnings.push_back("the mesh is " + std::to_string(ext.maxCoeff()) +
                           " units long: if that is millimetres, give --units mm (driftstrip works in metres)");
  }

  // Orientation from the signed volume (valid for a closed hull or one open at the top).
  r.signed_volume_m3 = signed_volume(mesh);
  if (r.inconsistent_edges == 0 && r.non_manifold_edges == 0 && r.signed_volume_m3 < 0) {
    r.inverted = true;
    if (opt.repair_orientation) {
      flip_orientation(mesh);
      r.signed_volume_m3 = -r.signed_volume_m3;
      r.warnings.push_back("the face normals pointed into the hull; they were flipped");
    } else {
      add_defect(r, opt, {"inward-normals", 1, "the face normals point into the hull: flip them (or run without --no-repair)", {}, {}});
    }
  }

  r.self_intersections = -1;
  if (opt.test_self_intersections && r.non_manifold_edges == 0 && r.inconsistent_edges == 0 && r.duplicate_faces == 0) {
    namespace PMP = CGAL::Polygon_mesh_processing;
    SurfaceMesh sm;
    if (cgal::to_surface_mesh(mesh, sm)) {
      std::vector<std::pair<SurfaceMesh::Face_index, SurfaceMesh::Face_index>> pairs;
      if (opt.waterline_z_m) {
        // Only faces reaching below the waterline can change the answer: test those alone (half of the
        // SR108's faces, half the time of the test).
        std::vector<SurfaceMesh::Face_index> wet;
        for (int f = 0; f < r.triangles; ++f) {
          const auto& t = mesh.faces[f];
          if (std::min({mesh.vertices[t[0]].z(), mesh.vertices[t[1]].z(), mesh.vertices[t[2]].z()}) < *opt.waterline_z_m)
            wet.push_back(SurfaceMesh::Face_index(static_cast<SurfaceMesh::size_type>(f)));
        }
        PMP::self_intersections(wet, sm, std::back_inserter(pairs));
      } else {
        PMP::self_intersections(sm, std::back_inserter(pairs));
      }
      r.self_intersections = static_cast<int>(pairs.size());
      // add_face keeps the order of mesh.faces, so a Surface_mesh face index is our face index.
      MeshDefect wet{"self-intersections", 0, "", {}, {}};
      for (const auto& [fa, fb] : pairs) {
        const int a = static_cast<int>(fa.idx()), b = static_cast<int>(fb.idx());
        ++wet.count;
        if (wet.faces.size() < 10) {
          wet.faces.insert(wet.faces.end(), {a, b});
          wet.points.push_back(centroid(mesh, a));
          wet.points.push_back(centroid(mesh, b));
        }
      }
      if (wet.count > 0) {
        std::ostringstream m;
        m << wet.count << " pairs of intersecting faces" << (opt.waterline_z_m ? " reaching below the waterline" : "")
          << ": the surface crosses itself, which counts volume twice; faces";
        for (std::size_t i = 0; i + 1 < wet.faces.size() && i < 6; i += 2)
          m << (i ? "; " : " ") << wet.faces[i] << " at " << point_text(wet.points[i]) << " and " << wet.faces[i + 1] << " at "
            << point_text(wet.points[i + 1]);
        if (wet.count > 3) m << "; ...";
        m << " ('driftstrip check --json' lists them); repair the mesh before use";
        wet.message = m.str();
        add_defect(r, opt, std::move(wet));
      }
    } else {
      r.warnings.push_back("vertices shared by separate fans of faces (pinched vertices): self-intersection test skipped");
    }
  }
  return r;
}

}  // namespace driftstrip
