// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/offset_table.h"

#include <gtest/gtest.h>

#include <sstream>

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
  EXPECT_EQ(csv.rfind("drift_deg,draft_m,station,x_m,piece,point,y_m,z_m\n", 0), 0u);  // the header first
  std::size_t rows = 0;
  for (const auto& s : t.stations)
    for (const auto& p : s.pieces) rows += p.points.size();
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), rows + 1);
  const std::string tab = offset_table_to_half_breadth_table(t, 5);
  EXPECT_EQ(std::count(tab.begin(), tab.end(), '\n'), static_cast<long>(t.stations.size()) + 3);
}

/// The records of a PDStrip geometry file as pdstrip.f90 reads them (read(9,*) nse, sym, tg; per section
/// read(9,*) x, nof, ngap, gap(1:ngap); read(9,*) y(1:nof), z(1:nof)).
struct PdstripSection {
  double x;
  std::vector<int> gaps;
  std::vector<double> y, z;
};
std::vector<PdstripSection> read_pdstrip(const std::string& text, double& tg) {
  std::istringstream in(text);
  int nse;
  std::string sym;
  in >> nse >> sym >> tg;
  std::vector<PdstripSection> out(nse);
  for (auto& s : out) {
    int nof, ngap;
    in >> s.x >> nof >> ngap;
    s.gaps.resize(ngap);
    for (int& g : s.gaps) in >> g;
    s.y.resize(nof);
    s.z.resize(nof);
    for (double& v : s.y) in >> v;
    for (double& v : s.z) in >> v;
  }
  EXPECT_EQ(sym, "F");
  EXPECT_TRUE(in) << "the file ended early";
  std::string rest;
  in >> rest;
  EXPECT_TRUE(rest.empty()) << "trailing data: " << rest;
  return out;
}

TEST(OffsetTable, PdstripGeometryWithinPdstripsLimits) {
  // PDStrip (pdstrip.f90, 2014): at most 100 sections and 100 points, first and last z on the waterline (1e-3),
  // x increasing, panels shorter than tg, tiny end sections for its trapezoidal integration (manual 21.2).
  for (double beta : {0.0, 10.0}) {
    const OffsetTable t = sr108_table(beta);
    PdstripGeometryOptions opt;
    opt.points = 40;
    const PdstripGeometry g = offset_table_to_pdstrip(t, opt);
    double tg = 0;
    const auto secs = read_pdstrip(g.text, tg);
    EXPECT_DOUBLE_EQ(tg, 9.5);
    ASSERT_EQ(static_cast<int>(secs.size()), g.sections);
    EXPECT_EQ(g.sections, static_cast<int>(t.stations.size()) + 2) << "the stations and one end section at each end";
    EXPECT_NEAR(secs.front().x, t.x_min_m, 1e-9);
    EXPECT_NEAR(secs.back().x, t.x_max_m, 1e-9);
    for (std::size_t i = 0; i < secs.size(); ++i) {
      const auto& s = secs[i];
      if (i) {
        EXPECT_GT(s.x, secs[i - 1].x);
      }
      ASSERT_LE(s.y.size(), 100u);
      EXPECT_EQ(s.z.front(), 0.0);
      EXPECT_EQ(s.z.back(), 0.0);
      EXPECT_LT(s.y.front(), s.y.back()) << "starboard waterline first";
      if (i == 0 || i + 1 == secs.size()) {
        EXPECT_GT(s.y.back() - s.y.front(), 0.01) << "PDStrip takes a section narrower than 1 cm as submerged";
        continue;
      }
      EXPECT_EQ(s.y.size(), 40u);
      double len = 0;  // evenly spaced by arc length: no panel much longer than the mean
      for (std::size_t k = 0; k + 1 < s.y.size(); ++k) len = std::max(len, std::hypot(s.y[k + 1] - s.y[k], s.z[k + 1] - s.z[k]));
      EXPECT_LT(len, tg);
      for (double z : s.z) EXPECT_LE(z, 0.0);
    }
    // the trapezoidal rule over the written sections against the midpoint rule of the table: the tiny end
    // sections close it (the end intervals count a quarter station less, 0.25 dx (A_1 + A_N), about 0.1 %)
    EXPECT_NEAR(g.trapezoid_volume_m3 / t.volume_m3(), 1.0, 3e-3) << beta;
  }
}

TEST(OffsetTable, PdstripJoinsASubmergedPieceThroughTwoGaps) {
  // [main 1..j] [bulb 1..m, 1] [main j..n] with gaps after j and j + m + 1 (the layout PDStrip's area check
  // accepts), the loop counter-clockwise.
  OffsetTable t;
  t.draft_m = 2;
  t.x_min_m = -1;
  t.x_max_m = 1;
  Station s;
  s.x_m = 0;
  s.dx_m = 2;
  SectionPiece hull;
  hull.points = {{-1, 0}, {-1, -1}, {0, -1}, {1, -1}, {1, 0}};
  SectionPiece bulb;
  bulb.submerged = true;
  for (int k = 0; k < 12; ++k) bulb.points.emplace_back(0.2 * std::cos(2 * M_PI * k / 12), -1.5 + 0.2 * std::sin(2 * M_PI * k / 12));
  s.pieces = {hull, bulb};
  t.stations = {s};
  PdstripGeometryOptions opt;
  opt.points = 9;
  opt.submerged_points = 8;
  const PdstripGeometry g = offset_table_to_pdstrip(t, opt);
  double tg;
  const auto secs = read_pdstrip(g.text, tg);
  ASSERT_EQ(secs.size(), 3u);
  const auto& m = secs[1];
  ASSERT_EQ(m.gaps.size(), 2u);
  const int j = m.gaps[0], loop = m.gaps[1] - m.gaps[0];
  EXPECT_EQ(loop, 9) << "8 points and the first repeated";
  EXPECT_EQ(m.y.size(), 9u + 9u + 1u);
  EXPECT_EQ(m.y[j - 1], m.y[j + loop]) << "the main point j is repeated after the loop";
  EXPECT_EQ(m.z[j - 1], m.z[j + loop]);
  double area = 0;  // shoelace of the loop: counter-clockwise in (y, z)
  for (int k = j; k < j + loop - 1; ++k) area += m.y[k] * m.z[k + 1] - m.y[k + 1] * m.z[k];
  EXPECT_GT(area, 0);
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
