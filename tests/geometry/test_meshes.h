// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Small meshes with known properties, for the geometry tests.
#include <string>

#include "geometry/triangle_mesh.h"

namespace driftstrip::testing {

/// Closed box [x0, x0+L] x [-B/2, B/2] x [0, D], outward, each face split into n x n quads.
inline TriangleMesh box_mesh(double L, double B, double D, int n = 1, double x0 = 0.0) {
  TriangleMesh m;
  auto quad_grid = [&](Eigen::Vector3d o, Eigen::Vector3d u, Eigen::Vector3d v) {
    const int base = static_cast<int>(m.vertices.size());
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) m.vertices.push_back(o + u * (double(i) / n) + v * (double(j) / n));
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const int a = base + i * (n + 1) + j, b = a + (n + 1), c = b + 1, d = a + 1;
        m.faces.push_back({a, b, c});
        m.faces.push_back({a, c, d});
      }
  };
  const Eigen::Vector3d o(x0, -B / 2, 0), ex(L, 0, 0), ey(0, B, 0), ez(0, 0, D);
  // u x v points outward on each face
  quad_grid(o, ey, ex);       // bottom, normal -z
  quad_grid(o + ez, ex, ey);  // deck, +z
  quad_grid(o, ex, ez);       // starboard y = -B/2, normal -y
  quad_grid(o + ey, ez, ex);  // port, +y
  quad_grid(o, ez, ey);       // aft end, -x
  quad_grid(o + ex, ey, ez);  // forward end, +x
  weld_vertices(m);
  return m;
}

/// Two 2 x 1 x 1 boxes touching at one corner (the first's highest, the second's lowest), welded: every
/// edge has two faces of opposite direction, but the shared vertex carries two separate fans, which no
/// halfedge mesh can hold (a "pinched" vertex).
inline TriangleMesh pinched_boxes() {
  TriangleMesh m = box_mesh(2, 1, 1);
  const TriangleMesh b = box_mesh(2, 1, 1);
  const int n = static_cast<int>(m.vertices.size());
  Eigen::Vector3d lo = b.vertices[0], hi = m.vertices[0];
  for (const auto& v : b.vertices) lo = lo.cwiseMin(v);
  for (const auto& v : m.vertices) hi = hi.cwiseMax(v);
  for (const auto& v : b.vertices) m.vertices.push_back(v + (hi - lo));
  for (const auto& f : b.faces) m.faces.push_back({f[0] + n, f[1] + n, f[2] + n});
  weld_vertices(m);
  return m;
}

inline std::string source_path(const std::string& rel) { return std::string(DRIFTSTRIP_SOURCE_DIR) + "/" + rel; }
inline std::string shared_path(const std::string& rel) { return std::string(DRIFTSTRIP_SHARED_DIR) + "/" + rel; }

}  // namespace driftstrip::testing
