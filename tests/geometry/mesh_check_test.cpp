// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/mesh_check.h"

#include <gtest/gtest.h>

#include "tests/geometry/test_meshes.h"

namespace driftstrip {
namespace {

TEST(MeshCheck, CleanBox) {
  TriangleMesh m = testing::box_mesh(4, 2, 1, 2);
  const MeshReport r = check_mesh(m);
  EXPECT_TRUE(r.errors.empty());
  EXPECT_EQ(r.border_edges, 0);
  EXPECT_EQ(r.connected_components, 1);
  EXPECT_EQ(r.self_intersections, 0);
  EXPECT_NEAR(r.signed_volume_m3, 8.0, 1e-12);
}

TEST(MeshCheck, InvertedNormalsAreRepairedOrRefused) {
  TriangleMesh m = testing::box_mesh(4, 2, 1);
  flip_orientation(m);
  TriangleMesh m2 = m;
  const MeshReport r = check_mesh(m);
  EXPECT_TRUE(r.inverted);
  EXPECT_TRUE(r.errors.empty());
  EXPECT_GT(signed_volume(m), 0);
  MeshCheckOptions opt;
  opt.repair_orientation = false;
  EXPECT_FALSE(check_mesh(m2, opt).errors.empty());
}

TEST(MeshCheck, PinchedVertexIsWarnedAndTheSelfIntersectionTestSkipped) {
  TriangleMesh m = testing::pinched_boxes();
  const MeshReport r = check_mesh(m);
  EXPECT_EQ(r.non_manifold_edges, 0);
  EXPECT_EQ(r.self_intersections, -1);
  bool warned = false;
  for (const auto& w : r.warnings) warned = warned || w.find("pinched") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(MeshCheck, DefectsAreNamed) {
  TriangleMesh m = testing::box_mesh(4, 2, 1);
  m.faces.push_back(m.faces[0]);  // duplicated face -> also non-manifold edges
  MeshReport r = check_mesh(m);
  EXPECT_EQ(r.duplicate_faces, 1);
  EXPECT_GT(r.non_manifold_edges, 0);
  EXPECT_FALSE(r.errors.empty());

  TriangleMesh open = testing::box_mesh(4, 2, 1);
  open.faces.erase(open.faces.begin());
  r = check_mesh(open);
  EXPECT_EQ(r.border_edges, 3);
  EXPECT_EQ(r.border_z_min_m, 0.0);

  TriangleMesh flipped_one = testing::box_mesh(4, 2, 1);
  std::swap(flipped_one.faces[3][1], flipped_one.faces[3][2]);
  r = check_mesh(flipped_one);
  EXPECT_EQ(r.inconsistent_edges, 3);
  EXPECT_FALSE(r.errors.empty());

  TriangleMesh two = testing::box_mesh(4, 2, 1);
  TriangleMesh other = testing::box_mesh(1, 1, 1, 1, 10.0);
  const int base = static_cast<int>(two.vertices.size());
  for (auto v : other.vertices) two.vertices.push_back(v);
  for (auto f : other.faces) two.faces.push_back({f[0] + base, f[1] + base, f[2] + base});
  r = check_mesh(two);
  EXPECT_EQ(r.connected_components, 2);
  EXPECT_TRUE(r.errors.empty());
  EXPECT_FALSE(r.warnings.empty());

  TriangleMesh crossing = testing::box_mesh(4, 2, 1);
  TriangleMesh inner = testing::box_mesh(4, 0.5, 2, 1, 1.0);  // pokes through the deck
  const int b2 = static_cast<int>(crossing.vertices.size());
  for (auto v : inner.vertices) crossing.vertices.push_back(v);
  for (auto f : inner.faces) crossing.faces.push_back({f[0] + b2, f[1] + b2, f[2] + b2});
  r = check_mesh(crossing);
  EXPECT_GT(r.self_intersections, 0);
  EXPECT_FALSE(r.errors.empty());
}

TEST(MeshCheck, FrameHints) {
  // a hull in millimetres, and one with y up, given without the options
  TriangleMesh mm = testing::box_mesh(4000, 1000, 800);
  auto has = [](const MeshReport& r, const std::string& what) {
    for (const auto& w : r.warnings)
      if (w.find(what) != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(has(check_mesh(mm), "--units mm"));
  TriangleMesh tall = testing::box_mesh(1, 1, 4);
  EXPECT_TRUE(has(check_mesh(tall), "--up y"));
  TriangleMesh ok = testing::box_mesh(4, 1, 2);
  EXPECT_TRUE(check_mesh(ok).warnings.empty());
  TriangleMesh wide = testing::box_mesh(1, 4, 1);
  EXPECT_TRUE(has(check_mesh(wide), "wider"));
}

TEST(MeshCheck, NanAndEmpty) {
  TriangleMesh m = testing::box_mesh(4, 2, 1);
  m.vertices[0].x() = NAN;
  EXPECT_FALSE(check_mesh(m).errors.empty());
  TriangleMesh e;
  EXPECT_FALSE(check_mesh(e).errors.empty());
}

}  // namespace
}  // namespace driftstrip
