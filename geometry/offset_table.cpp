// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/offset_table.h"

#include "geometry/polyline.h"

#include "geometry/segment_sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "geometry/triangle_mesh.h"

namespace driftstrip {
namespace {

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.12g", v);
  return b;
}

bool segments_cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
  auto orient = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
    return (q.x() - p.x()) * (r.y() - p.y()) - (q.y() - p.y()) * (r.x() - p.x());
  };
  const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  return ((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0));
}

}  // namespace

double SectionPiece::area_m2() const {
  double a = 0;
  const std::size_t n = points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = points[i];
    const auto& q = points[(i + 1) % n];  // for a wetted piece the closing edge is the waterline
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

double Station::area_m2() const {
  double a = 0;
  for (const auto& p : pieces) a += p.area_m2();
  return a;
}

double OffsetTable::volume_m3() const {
  double v = 0;
  for (const auto& s : stations) v += s.area_m2() * s.dx_m;
  return v;
}

std::array<double, 2> half_breadths(const Station& s, double z) {
  double ymin = INFINITY, ymax = -INFINITY;
  for (const auto& p : s.pieces) {
    const std::size_t n = p.points.size();
    const std::size_t m = p.submerged ? n : n - 1;
    for (std::size_t i = 0; i < m; ++i) {
      const auto& a = p.points[i];
      const auto& b = p.points[(i + 1) % n];
      if ((a.y() - z) * (b.y() - z) > 0 || a.y() == b.y()) {
        if (a.y() == z) {
          ymin = std::min(ymin, a.x());
          ymax = std::max(ymax, a.x());
        }
        continue;
      }
      const double t = (z - a.y()) / (b.y() - a.y());
      const double y = a.x() + t * (b.x() - a.x());
      ymin = std::min(ymin, y);
      ymax = std::max(ymax, y);
    }
  }
  if (!std::isfinite(ymin)) return {NAN, NAN};
  return {-ymin, ymax};
}

void validate_piece(const SectionPiece& p, const std::string& where) {
  const std::size_t n = p.points.size();
  if (n < 3) throw InputError(where + ": a contour needs at least 3 points, found " + std::to_string(n));
  double size = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!p.points[i].allFinite()) throw InputError(where + ": point " + std::to_string(i + 1) + " is not finite");
    size = std::max(size, p.points[i].cwiseAbs().maxCoeff());
  }
  const double tol = 1e-9 * std::max(1.0, size);
  for (std::size_t i = 0; i + 1 < n; ++i)
    if ((p.points[i + 1] - p.points[i]).norm() <= tol)
      throw InputError(where + ": points " + std::to_string(i + 1) + " and " + std::to_string(i + 2) + " repeat each other");
  for (std::size_t i = 0; i < n; ++i)
    if (p.points[i].y() > tol)
      throw InputError(where + ": point " + std::to_string(i + 1) + " lies above the waterline (z = " + num(p.points[i].y()) +
                       " m): contours hold the wetted part only, z <= 0");
  if (!p.submerged) {
    if (std::abs(p.points.front().y()) > tol || std::abs(p.points.back().y()) > tol)
      throw InputError(where + ": the contour must start and end on the waterline z = 0 (first z = " + num(p.points.front().y()) +
                       ", last z = " + num(p.points.back().y()) + ")");
    if (!(p.points.front().x() < p.points.back().x()))
      throw InputError(where + ": the contour must run from the starboard waterline (smaller y) to the port waterline");
  }
  // Self-intersection of non-adjacent segments: the y-overlap sweep finds whether any pair crosses; only
  // then the pairs are run in order, to name the first one.
  const std::size_t m = p.submerged ? n : n - 1;
  auto adjacent = [&](std::size_t i, std::size_t j) { return j == i + 1 || (p.submerged && i == 0 && j == m - 1); };
  const bool crossing = any_segment_pair(p.points, m, 0.0, [&](std::size_t i, std::size_t j) {
    return !adjacent(i, j) && segments_cross(p.points[i], p.points[(i + 1) % n], p.points[j], p.points[(j + 1) % n]);
  });
  for (std::size_t i = 0; crossing && i < m; ++i)
    for (std::size_t j = i + 2; j < m; ++j) {
      if (p.submerged && i == 0 && j == m - 1) continue;
      if (segments_cross(p.points[i], p.points[(i + 1) % n], p.points[j], p.points[(j + 1) % n]))
        throw InputError(where + ": the contour crosses itself (segments " + std::to_string(i + 1) + " and " +
                         std::to_string(j + 1) + ")");
    }
  if (p.area_m2() <= 0)
    throw InputError(where + ": the contour encloses no positive area: points are in the wrong order (starboard, keel, port)");
}

std::string offset_table_to_text(const OffsetTable& t) {
  std::ostringstream o;
  o << "driftstrip-offsets 1\n";
  o << "# New Offset Table: wetted section contours across the direction of travel.\n";
  o << "# Travel frame (docs/conventions.md): x along the track, forward, from midship; y to port; z up, z = 0 on the\n";
  o << "# calm waterline. Each wetted contour runs from the starboard waterline round the keel to the port waterline.\n";
  o << "units m\n";
  o << "source " << t.source << "\n";
  o << "source_hash " << t.source_hash << "\n";
  o << "drift_deg " << num(t.drift_deg) << "\n";
  o << "draft_m " << num(t.draft_m) << "\n";
  o << "waterline_z_m " << num(t.waterline_z_m) << "\n";
  o << "spacing " << t.spacing << "\n";
  o << "x_range_m " << num(t.x_min_m) << " " << num(t.x_max_m) << "\n";
  for (const auto& n : t.notes) o << "note " << n << "\n";
  o << "stations " << t.stations.size() << "\n";
  for (std::size_t s = 0; s < t.stations.size(); ++s) {
    const Station& st = t.stations[s];
    o << "station " << s + 1 << " x_m " << num(st.x_m) << " dx_m " << num(st.dx_m) << " pieces " << st.pieces.size() << "\n";
    for (std::size_t k = 0; k < st.pieces.size(); ++k) {
      const auto& p = st.pieces[k];
      o << "piece " << k + 1 << " " << (p.submerged ? "submerged" : "wetted") << " points " << p.points.size() << "\n";
      for (const auto& q : p.points) o << num(q.x()) << " " << num(q.y()) << "\n";
    }
  }
  o << "end\n";
  return o.str();
}

namespace {

struct LineReader {
  std::vector<std::string> lines;
  std::size_t i = 0;
  std::string name;
  LineReader(const std::string& text, std::string n) : name(std::move(n)) {
    std::istringstream in(text);
    std::string l;
    while (std::getline(in, l)) {
      if (!l.empty() && l.back() == '\r') l.pop_back();
      lines.push_back(l);
    }
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(name + ":" + std::to_string(std::min(i, lines.size()) + (i < lines.size() ? 1 : 0)) + ": " + what);
  }
  /// Next line that is not a comment or blank; fails at the end of the file.
  std::string next(const std::string& expected) {
    while (i < lines.size() && (lines[i].empty() || lines[i][0] == '#')) ++i;
    if (i >= lines.size()) fail("unexpected end of file, expected " + expected);
    return lines[i++];
  }
  /// Line starting with `key`; returns the rest after one space.
  std::string keyed(const std::string& key) {
    const std::string l = next("'" + key + "'");
    if (l.compare(0, key.size() + 1, key + " ") != 0) {
      --i;
      fail("expected '" + key + " ...', found '" + l + "'");
    }
    return l.substr(key.size() + 1);
  }
  double number(const std::string& s, const std::string& what) {
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end == s.c_str() || *end != '\0') {
      --i;
      fail("expected " + what + " as a number, found '" + s + "'");
    }
    if (!std::isfinite(v)) {
      --i;
      fail(what + " is not finite ('" + s + "')");
    }
    return v;
  }
  long count(const std::string& s, const std::string& what, long max) {
    const double v = number(s, what);
    if (v != std::floor(v) || v < 0 || v > max) {
      --i;
      fail(what + " must be a whole number from 0 to " + std::to_string(max) + ", found '" + s + "'");
    }
    return static_cast<long>(v);
  }
};

std::vector<std::string> split(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  std::string t;
  while (in >> t) out.push_back(t);
  return out;
}

}  // namespace

OffsetTable parse_offset_table(const std::string& text, const std::string& name) {
  LineReader r(text, name);
  OffsetTable t;
  {
    const std::string head = r.next("the header 'driftstrip-offsets 1'");
    if (head != "driftstrip-offsets 1") {
      --r.i;
      r.fail("not a driftstrip offset file: the first line must be 'driftstrip-offsets 1'");
    }
  }
  if (r.keyed("units") != "m") {
    --r.i;
    r.fail("only 'units m' is supported");
  }
  t.source = r.keyed("source");
  t.source_hash = r.keyed("source_hash");
  t.drift_deg = r.number(r.keyed("drift_deg"), "drift_deg");
  if (std::abs(t.drift_deg) >= 90) {
    --r.i;
    r.fail("drift_deg must lie between -90 and 90");
  }
  t.draft_m = r.number(r.keyed("draft_m"), "draft_m");
  t.waterline_z_m = r.number(r.keyed("waterline_z_m"), "waterline_z_m");
  t.spacing = r.keyed("spacing");
  if (t.spacing != "uniform" && t.spacing != "cosine") {
    --r.i;
    r.fail("spacing must be 'uniform' or 'cosine'");
  }
  {
    const auto f = split(r.keyed("x_range_m"));
    if (f.size() != 2) {
      --r.i;
      r.fail("x_range_m needs two numbers");
    }
    t.x_min_m = r.number(f[0], "x_min");
    t.x_max_m = r.number(f[1], "x_max");
  }
  std::string l = r.next("'stations N'");
  while (l.compare(0, 5, "note ") == 0) {
    t.notes.push_back(l.substr(5));
    l = r.next("'stations N'");
  }
  --r.i;
  const long ns = r.count(r.keyed("stations"), "the number of stations", 100000);
  for (long s = 0; s < ns; ++s) {
    const auto f = split(r.keyed("station"));
    if (f.size() != 7 || f[1] != "x_m" || f[3] != "dx_m" || f[5] != "pieces") {
      --r.i;
      r.fail("expected 'station K x_m X dx_m DX pieces N'");
    }
    if (r.count(f[0], "station number", 100000) != s + 1) {
      --r.i;
      r.fail("stations must be numbered 1, 2, ... in order; expected " + std::to_string(s + 1));
    }
    Station st;
    st.x_m = r.number(f[2], "x_m");
    st.dx_m = r.number(f[4], "dx_m");
    if (!(st.dx_m > 0)) {
      --r.i;
      r.fail("dx_m must be positive");
    }
    if (!t.stations.empty() && !(st.x_m > t.stations.back().x_m)) {
      --r.i;
      r.fail("stations must be ordered by increasing x_m (aft to forward)");
    }
    const long np = r.count(f[6], "the number of pieces", 100);
    for (long k = 0; k < np; ++k) {
      const auto g = split(r.keyed("piece"));
      if (g.size() != 4 || g[2] != "points" || (g[1] != "wetted" && g[1] != "submerged")) {
        --r.i;
        r.fail("expected 'piece K wetted|submerged points N'");
      }
      const std::size_t piece_line = r.i;
      SectionPiece p;
      p.submerged = g[1] == "submerged";
      const long n = r.count(g[3], "the number of points", 100000);
      for (long q = 0; q < n; ++q) {
        const auto v = split(r.next("a point 'y z'"));
        if (v.size() != 2) {
          --r.i;
          r.fail("expected a point 'y z' (" + std::to_string(n) + " points in piece " + std::to_string(k + 1) + " of station " +
                 std::to_string(s + 1) + ")");
        }
        p.points.emplace_back(r.number(v[0], "y"), r.number(v[1], "z"));
      }
      validate_piece(
          p, name + ":" + std::to_string(piece_line) + ": station " + std::to_string(s + 1) + " piece " + std::to_string(k + 1));
      st.pieces.push_back(std::move(p));
    }
    t.stations.push_back(std::move(st));
  }
  if (r.next("'end'") != "end") {
    --r.i;
    r.fail("expected 'end' after the last station (is the station count right?)");
  }
  return t;
}

SectionPiece parse_contour_csv(const std::string& text, const std::string& path) {
  std::istringstream in(text);
  std::string line;
  int n = 0;
  bool header = false;
  SectionPiece p;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      if (line != "y_m,z_m") throw InputError(path + ":" + std::to_string(n) + ": expected the header 'y_m,z_m'");
      header = true;
      continue;
    }
    const auto comma = line.find(',');
    if (comma == std::string::npos) throw InputError(path + ":" + std::to_string(n) + ": expected two columns 'y,z'");
    char* e1 = nullptr;
    char* e2 = nullptr;
    const std::string a = line.substr(0, comma), b = line.substr(comma + 1);
    const double y = std::strtod(a.c_str(), &e1), z = std::strtod(b.c_str(), &e2);
    if (e1 == a.c_str() || *e1 != '\0' || e2 == b.c_str() || *e2 != '\0' || !std::isfinite(y) || !std::isfinite(z))
      throw InputError(path + ":" + std::to_string(n) + ": expected two finite numbers 'y_m,z_m', found '" + line + "'");
    p.points.emplace_back(y, z);
  }
  if (!header) throw InputError(path + ": no header 'y_m,z_m'");
  validate_piece(p, path);
  return p;
}

std::string offset_table_to_csv(const OffsetTable& t) {
  std::ostringstream o;
  // header first (pandas.read_csv); the provenance in columns of its own
  o << "drift_deg,draft_m,station,x_m,piece,point,y_m,z_m\n";
  for (std::size_t s = 0; s < t.stations.size(); ++s)
    for (std::size_t k = 0; k < t.stations[s].pieces.size(); ++k) {
      const auto& pts = t.stations[s].pieces[k].points;
      for (std::size_t q = 0; q < pts.size(); ++q)
        o << num(t.drift_deg) << "," << num(t.draft_m) << "," << s + 1 << "," << num(t.stations[s].x_m) << "," << k + 1 << "," << q + 1 << "," << num(pts[q].x()) << ","
          << num(pts[q].y()) << "\n";
    }
  return o.str();
}

PdstripGeometry offset_table_to_pdstrip(const OffsetTable& t, const PdstripGeometryOptions& opt) {
  if (opt.points < 5 || opt.points > kPdstripMaxPoints)
    throw InputError("--points must be from 5 to " + std::to_string(kPdstripMaxPoints) + " (PDStrip's limit for a section)");
  PdstripGeometry g;
  struct Out {
    double x;
    std::vector<Eigen::Vector2d> pts;
    std::vector<int> gaps;
  };
  std::vector<Out> sections;
  auto shoelace = [](const std::vector<Eigen::Vector2d>& p) {
    double a = 0;
    for (std::size_t i = 0; i + 1 < p.size(); ++i) a += p[i].x() * p[i + 1].y() - p[i + 1].x() * p[i].y();
    return a;
  };
  std::vector<double> areas;
  for (std::size_t s = 0; s < t.stations.size(); ++s) {
    const auto& st = t.stations[s];
    const SectionPiece *best = nullptr, *bulb = nullptr;
    int piercing = 0, submerged = 0;
    for (const auto& p : st.pieces) {
      if (p.submerged) {
        ++submerged;
        if (!bulb || p.area_m2() > bulb->area_m2()) bulb = &p;
      } else {
        ++piercing;
        if (!best || p.area_m2() > best->area_m2()) best = &p;
      }
    }
    const std::string where = "station " + std::to_string(s + 1) + " (x = " + num(st.x_m) + " m)";
    if (piercing > 1)
      g.warnings.push_back(where + ": PDStrip takes one waterline-piercing piece per section; only the largest is written");
    if (submerged > 1) g.warnings.push_back(where + ": PDStrip takes one submerged piece here; only the largest is written");
    Out o{st.x_m, {}, {}};
    if (best) {
      // starboard waterline -> keel -> port waterline, evenly spaced (the cut's points come in pairs
      // 0.015 m apart at the waterline, and there may be 270 of them)
      o.pts = resample_by_arc_length(best->points, opt.points);
      o.pts.front().y() = o.pts.back().y() = 0.0;  // PDStrip: first and last z equal zwl (to 1e-3)
    }
    if (bulb) {
      // closed, counter-clockwise, first point repeated; joined in after the main point nearest to it,
      // which is repeated after the loop: [main 1..j] [bulb 1..m, 1] [main j..n], gaps after j and j+m+1
      std::vector<Eigen::Vector2d> loop = bulb->points;
      loop.push_back(loop.front());
      loop = resample_by_arc_length(loop, opt.submerged_points + 1);
      loop.back() = loop.front();
      if (shoelace(loop) < 0) std::reverse(loop.begin(), loop.end());
      if (o.pts.empty()) {
        o.pts = loop;  // a station with only a submerged piece: PDStrip takes a closed contour as submerged
      } else {
        std::size_t j = 0;
        for (std::size_t i = 1; i < o.pts.size(); ++i)
          if ((o.pts[i] - loop.front()).norm() < (o.pts[j] - loop.front()).norm()) j = i;
        std::vector<Eigen::Vector2d> joined(o.pts.begin(), o.pts.begin() + j + 1);
        joined.insert(joined.end(), loop.begin(), loop.end());
        joined.insert(joined.end(), o.pts.begin() + j, o.pts.end());
        o.gaps = {static_cast<int>(j + 1), static_cast<int>(j + 1 + loop.size())};
        o.pts = std::move(joined);
      }
    }
    if (o.pts.empty()) continue;
    if (static_cast<int>(o.pts.size()) > kPdstripMaxPoints)
      throw InputError(where + ": " + std::to_string(o.pts.size()) + " points with the submerged piece, more than PDStrip's " +
                       std::to_string(kPdstripMaxPoints) + ": give fewer --points");
    // PDStrip stops ("Frequency too high") when a panel is longer than about its reference draft tg
    for (std::size_t i = 0; i + 1 < o.pts.size(); ++i) {
      const bool gap = std::find(o.gaps.begin(), o.gaps.end(), static_cast<int>(i + 1)) != o.gaps.end();
      if (!gap && (o.pts[i + 1] - o.pts[i]).norm() >= t.draft_m)
        throw InputError(where + ": a panel of " + num((o.pts[i + 1] - o.pts[i]).norm()) + " m, longer than the draft " +
                         num(t.draft_m) + " m that PDStrip allows: give more --points");
    }
    areas.push_back(best ? best->area_m2() : 0.0);
    if (bulb) areas.back() += bulb->area_m2();
    sections.push_back(std::move(o));
  }
  if (sections.empty()) throw InputError("no station has a wetted section to write for PDStrip");
  // The tiny end sections at the ends of the wetted length, centred below the neighbouring keel: PDStrip
  // integrates by the trapezoidal rule between its first and last section and takes them as the hull's ends.
  auto tiny = [&](double x, const Out& next) {
    double yk = 0, zk = 0;
    for (const auto& p : next.pts)
      if (p.y() < zk) zk = p.y(), yk = p.x();
    const double w = opt.end_half_width_m;
    return Out{x, {{yk - w, 0}, {yk - 0.7 * w, -0.7 * w}, {yk, -w}, {yk + 0.7 * w, -0.7 * w}, {yk + w, 0}}, {}};
  };
  if (t.x_min_m < sections.front().x - 1e-9) {
    sections.insert(sections.begin(), tiny(t.x_min_m, sections.front()));
    areas.insert(areas.begin(), 0.0);
  }
  if (t.x_max_m > sections.back().x + 1e-9) {
    sections.push_back(tiny(t.x_max_m, sections.back()));
    areas.push_back(0.0);
  }
  if (static_cast<int>(sections.size()) > kPdstripMaxSections)
    throw InputError(std::to_string(sections.size()) + " sections with the two end sections, more than PDStrip's " +
                     std::to_string(kPdstripMaxSections) + ": cut fewer --stations");
  std::ostringstream o;
  o << sections.size() << " F " << num(t.draft_m) << "\n";
  for (const auto& s : sections) {
    o << num(s.x) << " " << s.pts.size() << " " << s.gaps.size();
    for (int gp : s.gaps) o << " " << gp;
    o << "\n";
    for (std::size_t i = 0; i < s.pts.size(); ++i) o << (i ? " " : "") << num(s.pts[i].x());
    o << "\n";
    for (std::size_t i = 0; i < s.pts.size(); ++i) o << (i ? " " : "") << num(s.pts[i].y());
    o << "\n";
  }
  for (std::size_t i = 0; i + 1 < sections.size(); ++i)
    g.trapezoid_volume_m3 += 0.5 * (areas[i] + areas[i + 1]) * (sections[i + 1].x - sections[i].x);
  g.text = o.str();
  g.sections = static_cast<int>(sections.size());
  return g;
}

std::string offset_table_to_half_breadth_table(const OffsetTable& t, int waterlines) {
  std::ostringstream o;
  char b[64];
  o << "New Offset Table: drift " << num(t.drift_deg) << " deg, draft " << num(t.draft_m) << " m, " << t.source << "\n";
  o << "half-breadths (m) from the track centreline, starboard / port, at heights z above the keel\n";
  o << "station    x (m) ";
  std::vector<double> zs;
  for (int k = 0; k < waterlines; ++k) {
    const double zk = t.draft_m * (waterlines == 1 ? 1.0 : double(k) / (waterlines - 1));
    zs.push_back(zk);
    std::snprintf(b, sizeof b, " | z=%6.2f stbd  port", zk);
    o << b;
  }
  o << "\n";
  for (std::size_t s = 0; s < t.stations.size(); ++s) {
    std::snprintf(b, sizeof b, "%7zu %8.3f ", s + 1, t.stations[s].x_m);
    o << b;
    for (double zk : zs) {
      // The keel line itself has no width; sample a hair above it.
      const double z = std::min(0.0, zk - t.draft_m + (zk == 0 ? 1e-6 * t.draft_m : 0.0));
      const auto hb = half_breadths(t.stations[s], z);
      if (std::isnan(hb[0]))
        std::snprintf(b, sizeof b, " |       -      -  ");
      else
        std::snprintf(b, sizeof b, " |  %7.3f %7.3f", hb[0], hb[1]);
      o << b;
    }
    o << "\n";
  }
  return o.str();
}

}  // namespace driftstrip
