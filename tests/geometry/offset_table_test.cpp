// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/offset_table.h"

#include <gtest/gtest.h>

#include "geometry/mesh_io.h"
#include "geometry/slicing.h"
#include "geometry/svg.h"
#include "tests/geometry/test_meshes.h"

namespace driftstrip {
namespace {

OffsetTable sr108_table(double beta) {
  static const TriangleMesh m = load_mesh(testing::source_path("meshes/sr108.stl")).mesh;
  SlicingOptions o;
  o.drift_deg = beta;
  o.waterline_z_m = 9.5;
  o.stations = 24;
  o.source = "meshes/sr108.stl";
  return slice_hull(m, o);
}

TEST(OffsetTable, WriteReadWriteIsByteIdentical) {
  for (double beta : {0.0, 5.0, 10.0}) {
    const std::string a = offset_table_to_text(sr108_table(beta));
    const OffsetTable t = parse_offset_table(a, "a.off");
    EXPECT_EQ(offset_table_to_text(t), a) << "beta " << beta;
    const std::string b = offset_table_to_text(t);
    EXPECT_EQ(offset_table_to_text(parse_offset_table(b, "b.off")), b);
  }
}

std::string error_of(const std::string& text) {
  try {
    parse_offset_table(text, "bad.off");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(OffsetTable, MalformedFilesNameTheLine) {
  const std::string good = offset_table_to_text(sr108_table(5.0));
  // missing header
  EXPECT_NE(error_of(good.substr(good.find('\n') + 1)).find("bad.off:4: not a driftstrip offset file"), std::string::npos)
      << error_of(good.substr(good.find('\n') + 1));
  // wrong station count: the parser reaches 'end' where it expected a station
  {
    std::string t = good;
    t.replace(t.find("stations 24"), 11, "stations 25");
    EXPECT_NE(error_of(t).find("expected 'station"), std::string::npos) << error_of(t);
  }
  // wrong point count
  {
    std::string t = good;
    const auto p = t.find("points ", t.find("piece 1"));
    t.replace(p, t.find('\n', p) - p, "points 2");
    EXPECT_NE(error_of(t).find("bad.off:"), std::string::npos);
  }
  // NaN
  {
    std::string t = good;
    const auto p = t.find('\n', t.find("piece 1")) + 1;
    t.replace(p, t.find(' ', p) - p, "nan");
    const std::string e = error_of(t);
    EXPECT_NE(e.find("not finite"), std::string::npos) << e;
    const int line = 1 + static_cast<int>(std::count(t.begin(), t.begin() + p, '\n'));
    EXPECT_NE(e.find("bad.off:" + std::to_string(line) + ":"), std::string::npos) << e;
  }
  // unordered: contour reversed (port first)
  {
    OffsetTable t = sr108_table(5.0);
    auto& pts = t.stations[10].pieces[0].points;
    std::reverse(pts.begin(), pts.end());
    EXPECT_NE(error_of(offset_table_to_text(t)).find("starboard"), std::string::npos);
  }
  // a contour that does not reach the waterline
  {
    OffsetTable t = sr108_table(5.0);
    t.stations[10].pieces[0].points.pop_back();
    EXPECT_NE(error_of(offset_table_to_text(t)).find("waterline"), std::string::npos);
  }
  EXPECT_FALSE(error_of("").empty());
}

TEST(OffsetTable, SelfCrossingContoursNameTheFirstPair) {
  // A wetted contour whose segments 1 and 3 cross (a figure of eight down to the keel), and a submerged
  // bow-tie whose segments 1 and 3 cross; a convex contour passes.
  auto message = [](const SectionPiece& p) {
    try {
      validate_piece(p, "here");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  SectionPiece eight;
  eight.points = {{-1, 0}, {1, -1}, {-1, -1}, {1, 0}};
  EXPECT_EQ(message(eight), "here: the contour crosses itself (segments 1 and 3)");
  SectionPiece bowtie;
  bowtie.submerged = true;
  bowtie.points = {{-1, -1}, {1, -2}, {1, -1}, {-1, -2}};
  EXPECT_EQ(message(bowtie), "here: the contour crosses itself (segments 1 and 3)");
  SectionPiece u;
  u.points = {{-1, 0}, {-1, -1}, {0, -1.2}, {1, -1}, {1, 0}};
  EXPECT_EQ(message(u), "");
}

TEST(OffsetTable, CsvAndPdstripAndTable) {
  const OffsetTable t = sr108_table(10.0);
  const std::string csv = offset_table_to_csv(t);
  EXPECT_NE(csv.find("station,x_m,piece,point,y_m,z_m\n"), std::string::npos);
  std::size_t rows = 0;
  for (const auto& s : t.stations)
    for (const auto& p : s.pieces) rows += p.points.size();
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), rows + 2);
  const std::string pd = offset_table_to_pdstrip(t);
  EXPECT_EQ(pd.substr(0, pd.find('\n')), std::to_string(t.stations.size()) + " F 9.5");
  const std::string tab = offset_table_to_half_breadth_table(t, 5);
  EXPECT_EQ(std::count(tab.begin(), tab.end(), '\n'), static_cast<long>(t.stations.size()) + 3);
}

TEST(OffsetTable, SvgIsXmlWithTheParts) {
  const std::string svg = offsets_svg({sr108_table(0), sr108_table(10)}, {"beta 0", "beta 10 & more"});
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("Body plan"), std::string::npos);
  EXPECT_NE(svg.find("Plan view"), std::string::npos);
  EXPECT_NE(svg.find("beta 10 &amp; more"), std::string::npos);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
}

}  // namespace
}  // namespace driftstrip
