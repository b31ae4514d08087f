// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/loft.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <tuple>

#include "geometry/atomic_file.h"
#include "geometry/hydrostatics.h"
#include "geometry/mesh_io.h"
#include "geometry/mesh_check.h"
#include "geometry/wigley.h"
#include "tests/geometry/test_meshes.h"

namespace driftstrip {
namespace {

TEST(Pchip, ReproducesDataAndStaysMonotone) {
  const std::vector<double> x{0, 1, 2, 4}, y{0, 1, 1, 3};
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_DOUBLE_EQ(pchip(x, y, x[i]), y[i]);
  for (double t = 1.0; t <= 2.0; t += 0.05) EXPECT_NEAR(pchip(x, y, t), 1.0, 1e-12);  // flat interval stays flat
  for (double t = 0; t < 4; t += 0.01) EXPECT_LE(pchip(x, y, t), pchip(x, y, t + 0.01) + 1e-14);
  // a cubic's worth of smooth data: close to the function between nodes
  std::vector<double> xs, ys;
  for (int i = 0; i <= 20; ++i) {
    xs.push_back(i * 0.1);
    ys.push_back(std::exp(xs.back()));
  }
  EXPECT_NEAR(pchip(xs, ys, 1.05), std::exp(1.05), 1e-4);
}

TEST(Mgf, ParsesTheSr108File) {
  const SectionOffsets off = read_mgf(testing::source_path("meshes/s175_veres_sections.mgf"));
  EXPECT_EQ(off.name, "S175");
  EXPECT_DOUBLE_EQ(off.lpp_m, 175.0);
  ASSERT_EQ(off.sections.size(), 24u);
  // VERES x is positive aft: the first block (section 24, x = -87.5) is the FP, design x = +87.5.
  EXPECT_DOUBLE_EQ(off.sections.back().x_m, 87.5);
  EXPECT_NEAR(off.sections.front().x_m, -89.1625, 1e-4);
}

TEST(Mgf, ErrorsNameTheLine) {
  const std::string bad = "S175\n\n\n\n175.0\n1\n-10\n2\n1.0 2.0\nx 1.0\n";
  try {
    parse_mgf(bad, "bad.mgf");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.mgf:10"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_mgf("S175\n\n\n\n175.0\n1\n-10\n3\n1 2\n1 1\n", "trunc.mgf"), InputError);
  EXPECT_THROW(parse_mgf("", "empty.mgf"), InputError);
  EXPECT_THROW(parse_mgf("S\n\n\n\n175\n1\n0\n2\n1 1\n1 2\n2\n10\n2\n1 2\n0 0\n", "up.mgf"), InputError);  // z increasing
}

TEST(Loft, ClosedOutwardMirrorSymmetric) {
  SectionOffsets off;
  off.name = "test";
  for (int i = 0; i < 5; ++i) {
    HalfSection s;
    s.x_m = -10 + 5.0 * i;
    const double b = 2.0 - 0.1 * (i - 2) * (i - 2);
    s.points = {{b, 3.0}, {b, 1.0}, {0.7 * b, 0.2}, {0.0, 0.0}};
    off.sections.push_back(s);
  }
  TriangleMesh m = loft(off, LoftOptions{24, 0.5});
  const MeshReport r = check_mesh(m);
  EXPECT_TRUE(r.errors.empty()) << (r.errors.empty() ? "" : r.errors.front());
  EXPECT_EQ(r.border_edges, 0);
  EXPECT_EQ(r.connected_components, 1);
  EXPECT_FALSE(r.inverted);
  EXPECT_EQ(r.self_intersections, 0);
  // every vertex has its exact mirror image
  std::set<std::tuple<double, double, double>> pts;
  for (const auto& v : m.vertices) pts.insert({v.x(), v.y(), v.z()});
  for (const auto& v : m.vertices) EXPECT_TRUE(pts.count({v.x(), -v.y(), v.z()})) << v.transpose();
  const Hydrostatics h = compute_hydrostatics(m, 2.0);
  EXPECT_NEAR(h.center_of_buoyancy_m.y(), 0.0, 1e-12);  // round-off of the sums only
}

}  // namespace
}  // namespace driftstrip

namespace driftstrip {
namespace {
TEST(Loft, WigleyMeshesAreUsableHulls) {
  // The pointed ends collapse onto the centreplane; no fin, no duplicate, no hole may remain.
  for (int model : {1, 3}) {
    TriangleMesh m = wigley_mesh(journee_wigley(model), 61, 21);
    const MeshReport r = check_mesh(m);
    EXPECT_TRUE(r.errors.empty()) << (r.errors.empty() ? "" : r.errors.front());
    EXPECT_EQ(r.border_edges, 0);
    EXPECT_EQ(r.self_intersections, 0);
  }
}
}  // namespace
}  // namespace driftstrip

namespace driftstrip {
namespace {
TEST(Loft, CsvOffsetsOfABoxGiveItsVolume) {
  // Half sections of a 10 x 4 x 3 m box (x_m,y_m,z_m, deck to keel); lofted and floated at 2 m.
  std::string csv = "# a box\nx_m,y_m,z_m\n";
  for (double x : {-5.0, 0.0, 5.0}) csv += std::to_string(x) + ",2,3\n" + std::to_string(x) + ",2,0\n" + std::to_string(x) + ",0,0\n";
  const SectionOffsets off = parse_offsets_csv(csv, "box.csv");
  ASSERT_EQ(off.sections.size(), 3u);
  TriangleMesh m = loft(off, LoftOptions{12, 1.0});
  EXPECT_TRUE(check_mesh(m).errors.empty());
  EXPECT_NEAR(compute_hydrostatics(m, 2.0).volume_m3, 10 * 4 * 2, 1e-9);
  EXPECT_THROW(parse_offsets_csv("x_m,y_m,z_m\n0,1,1\n0,1,2\n1,1,1\n1,0,0\n", "up.csv"), InputError);  // z increasing
  EXPECT_THROW(parse_offsets_csv("x,y,z\n", "hdr.csv"), InputError);
  EXPECT_THROW(parse_offsets_csv("x_m,y_m,z_m\n0,nan,1\n", "nan.csv"), InputError);
}
}  // namespace
TEST(Loft, BundledSectionsGiveTheBundledMesh) {
  // meshes/sr108.stl is what `driftstrip loft meshes/s175_veres_sections.mgf -o meshes/sr108.stl` makes (meshes/README.md):
  // the project carries the data its reference mesh comes from, and the two cannot drift apart.
  const SectionOffsets off = read_mgf(testing::source_path("meshes/s175_veres_sections.mgf"));
  const std::string lofted = mesh_to_string(loft(off, LoftOptions{}), MeshFormat::StlBinary, off.name);
  EXPECT_TRUE(lofted == read_file(testing::source_path("meshes/sr108.stl"))) << "regenerate meshes/sr108.stl as meshes/README.md says";
}

}  // namespace driftstrip
