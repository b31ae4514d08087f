// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/loft.h"

#include "geometry/polyline.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "geometry/atomic_file.h"

namespace driftstrip {
namespace {

/// Whitespace tokens with the line each one came from, for error messages.
struct Tokens {
  std::vector<std::pair<std::string, int>> items;
  std::size_t pos = 0;
  std::string file;
  int last_line = 0;
  explicit Tokens(const std::string& text, std::string name) : file(std::move(name)) {
    std::istringstream in(text);
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
      ++n;
      std::istringstream ls(line);
      std::string t;
      while (ls >> t) items.emplace_back(t, n);
    }
    last_line = n;
  }
  [[noreturn]] void fail(const std::string& what, int line) const {
    throw InputError(file + ":" + std::to_string(line) + ": " + what);
  }
  double number(const std::string& what) {
    if (pos >= items.size()) fail("unexpected end of file, expected " + what, last_line);
    const auto& [t, line] = items[pos++];
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (end == t.c_str() || *end != '\0') fail("expected " + what + ", found '" + t + "'", line);
    if (!std::isfinite(v)) fail(what + " is not a finite number ('" + t + "')", line);
    return v;
  }
  int integer(const std::string& what) {
    const int line = pos < items.size() ? items[pos].second : last_line;
    const double v = number(what);
    if (v != std::floor(v) || v < 0 || v > 1e7) fail("expected " + what + " as a non-negative whole number", line);
    return static_cast<int>(v);
  }
  int line() const { return pos < items.size() ? items[pos].second : last_line; }
};

void check_half_section(const HalfSection& s, const std::string& where) {
  if (s.points.size() < 2) throw InputError(where + ": a section needs at least two points");
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    if (s.points[i].x() < 0) throw InputError(where + ": point " + std::to_string(i + 1) + " has a negative half-breadth");
    // z must not increase from the deck to the keel; a flat part (equal z) must run inboard.
    if (i > 0 && (s.points[i].y() > s.points[i - 1].y() ||
                  (s.points[i].y() == s.points[i - 1].y() && !(s.points[i].x() < s.points[i - 1].x()))))
      throw InputError(where + ": point " + std::to_string(i + 1) +
                       " is above the previous one (or repeats it): points must go from the deck down to the keel");
  }
}

/// Ear-clipping triangulation (Meisters 1975) of a simple polygon in the (y, z) plane given by
/// vertex indices; returns counter-clockwise triangles, none of zero area. Collinear and
/// coincident vertices are handled: a vertex that is not a strict ear is left for later.
std::vector<std::array<int, 3>> ear_clip(const std::vector<Eigen::Vector3d>& V, std::vector<int> poly) {
  auto yz = [&](int i) { return Eigen::Vector2d(V[i].y(), V[i].z()); };
  // drop repeated points (the keel may sit on the centreline end point)
  std::vector<int> p;
  for (int i : poly)
    if (p.empty() || (yz(i) - yz(p.back())).norm() > 0) p.push_back(i);
  while (p.size() > 1 && (yz(p.front()) - yz(p.back())).norm() == 0) p.pop_back();
  std::vector<std::array<int, 3>> out;
  if (p.size() < 3) return out;
  auto cross = [&](int a, int b, int c) {
    const Eigen::Vector2d u = yz(b) - yz(a), w = yz(c) - yz(a);
    return u.x() * w.y() - u.y() * w.x();
  };
  double area2 = 0;
  for (std::size_t i = 0; i < p.size(); ++i) area2 += cross(p[0], p[i], p[(i + 1) % p.size()]);
  if (area2 == 0) return out;  // a collapsed end (pointed bow or stern): no cap
  if (area2 < 0) std::reverse(p.begin(), p.end());
  double scale = 0;
  for (int i : p) scale = std::max(scale, yz(i).cwiseAbs().maxCoeff());
  const double eps = 1e-14 * scale * scale;
  auto inside = [&](int a, int b, int c, int q) {
    const Eigen::Vector2d x = yz(q);
    if (x == yz(a) || x == yz(b) || x == yz(c)) return false;
    auto side = [&](int i, int j) {
      const Eigen::Vector2d u = yz(j) - yz(i), w = x - yz(i);
      return u.x() * w.y() - u.y() * w.x();
    };
    return side(a, b) >= 0 && side(b, c) >= 0 && side(c, a) >= 0;
  };
  while (p.size() > 3) {
    bool clipped = false;
    for (std::size_t i = 0; i < p.size() && !clipped; ++i) {
      const int a = p[(i + p.size() - 1) % p.size()], b = p[i], c = p[(i + 1) % p.size()];
      if (cross(a, b, c) <= eps) continue;  // reflex or collinear: not an ear now
      bool empty = true;
      for (int q : p)
        if (q != a && q != b && q != c && inside(a, b, c, q)) {
          empty = false;
          break;
        }
      if (!empty) continue;
      out.push_back({a, b, c});
      p.erase(p.begin() + static_cast<long>(i));
      clipped = true;
    }
    if (!clipped) break;  // only collinear vertices remain: nothing with area left to cover
  }
  if (p.size() == 3 && cross(p[0], p[1], p[2]) > eps) out.push_back({p[0], p[1], p[2]});
  return out;
}

}  // namespace

SectionOffsets parse_mgf(const std::string& text, const std::string& name) {
  Tokens tk(text, name);
  SectionOffsets out;
  if (tk.items.empty()) tk.fail("empty file, expected a VERES section geometry (.mgf)", 1);
  out.name = tk.items[0].first;
  const int name_line = tk.items[0].second;
  while (tk.pos < tk.items.size() && tk.items[tk.pos].second == name_line) ++tk.pos;
  out.lpp_m = tk.number("Lpp (m)");
  if (out.lpp_m <= 0) tk.fail("Lpp must be positive", tk.line());
  // Blocks follow until the end of the file; VERES gives no section count.
  for (int k = 0; tk.pos < tk.items.size(); ++k) {
    const int line = tk.line();
    tk.integer("section number");
    HalfSection s;
    s.x_m = -tk.number("section x (m, positive aft)");  // VERES x points aft; design x forward
    const int n = tk.integer("the number of points");
    for (int i = 0; i < n; ++i) {
      const double y = tk.number("half-breadth y (m)");
      const double z = tk.number("height z (m)");
      s.points.emplace_back(y, z);
    }
    check_half_section(s, name + ":" + std::to_string(line) + ": section " + std::to_string(k + 1));
    out.sections.push_back(std::move(s));
  }
  if (out.sections.size() < 2) tk.fail("at least two sections are needed", tk.last_line);
  std::stable_sort(out.sections.begin(), out.sections.end(),
                   [](const HalfSection& a, const HalfSection& b) { return a.x_m < b.x_m; });
  for (std::size_t i = 1; i < out.sections.size(); ++i)
    if (out.sections[i].x_m == out.sections[i - 1].x_m)
      throw InputError(name + ": two sections at the same x = " + std::to_string(-out.sections[i].x_m) + " m");
  return out;
}

SectionOffsets read_mgf(const std::string& path) { return parse_mgf(read_file(path), path); }

SectionOffsets parse_offsets_csv(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  std::string line;
  int n = 0;
  SectionOffsets out;
  out.name = name;
  bool header = false;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      if (line != "x_m,y_m,z_m") throw InputError(name + ":" + std::to_string(n) + ": expected the header 'x_m,y_m,z_m'");
      header = true;
      continue;
    }
    double v[3];
    std::istringstream ls(line);
    std::string cell;
    for (int c = 0; c < 3; ++c) {
      if (!std::getline(ls, cell, ',')) throw InputError(name + ":" + std::to_string(n) + ": expected 3 columns x_m,y_m,z_m");
      char* end = nullptr;
      v[c] = std::strtod(cell.c_str(), &end);
      if (end == cell.c_str() || *end != '\0' || !std::isfinite(v[c]))
        throw InputError(name + ":" + std::to_string(n) + ": column " + std::to_string(c + 1) + " is not a finite number");
    }
    if (out.sections.empty() || out.sections.back().x_m != v[0]) out.sections.push_back({v[0], {}});
    out.sections.back().points.emplace_back(v[1], v[2]);
  }
  if (!header) throw InputError(name + ": no header 'x_m,y_m,z_m' found");
  for (std::size_t i = 0; i < out.sections.size(); ++i) {
    check_half_section(out.sections[i], name + ": station x = " + std::to_string(out.sections[i].x_m));
    if (i > 0 && out.sections[i].x_m <= out.sections[i - 1].x_m)
      throw InputError(name + ": stations must be sorted by increasing x (aft to forward)");
  }
  if (out.sections.size() < 2) throw InputError(name + ": at least two stations are needed");
  return out;
}

double pchip(const std::vector<double>& x, const std::vector<double>& y, double xq) {
  const std::size_t n = x.size();
  if (n == 1) return y[0];
  std::size_t k = std::upper_bound(x.begin(), x.end(), xq) - x.begin();
  k = std::clamp<std::size_t>(k, 1, n - 1) - 1;
  auto slope = [&](std::size_t i) { return (y[i + 1] - y[i]) / (x[i + 1] - x[i]); };
  // Derivative at node i: weighted harmonic mean of the neighbouring slopes, zero at extrema
  // (Fritsch & Carlson 1980, with the three-point end formula of Moler, Numerical Computing with MATLAB, pchip).
  auto deriv = [&](std::size_t i) -> double {
    if (n == 2) return slope(0);
    if (i == 0 || i == n - 1) {
      const std::size_t a = i == 0 ? 0 : n - 2, b = i == 0 ? 1 : n - 3;
      const double h0 = x[a + 1] - x[a], h1 = x[b + 1] - x[b];
      const double d0 = slope(a), d1 = slope(b);
      double d = ((2 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
      if (d * d0 <= 0)
        d = 0;
      else if (d0 * d1 <= 0 && std::abs(d) > std::abs(3 * d0))
        d = 3 * d0;
      return d;
    }
    const double d0 = slope(i - 1), d1 = slope(i);
    if (d0 * d1 <= 0) return 0.0;
    const double h0 = x[i] - x[i - 1], h1 = x[i + 1] - x[i];
    const double w1 = 2 * h1 + h0, w2 = h1 + 2 * h0;
    return (w1 + w2) / (w1 / d0 + w2 / d1);
  };
  const double h = x[k + 1] - x[k];
  const double t = (xq - x[k]) / h;
  const double m0 = deriv(k) * h, m1 = deriv(k + 1) * h;
  const double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * y[k] + (t3 - 2 * t2 + t) * m0 + (-2 * t3 + 3 * t2) * y[k + 1] + (t3 - t2) * m1;
}

TriangleMesh loft_half_sections(const std::vector<HalfSection>& sections) {
  TriangleMesh mesh;
  const int S = static_cast<int>(sections.size());
  const int P = static_cast<int>(sections.front().points.size());
  // The starboard half (y <= 0) is built with outward faces, then mirrored: the mirror of an
  // outward face, with its winding reversed, is outward on port. Vertices on the centreline
  // (deck centre, end-cap centres, keel) are their own mirror images and weld together.
  std::vector<int> twin;
  auto add = [&](double x, double y, double z) {
    mesh.vertices.emplace_back(x, -y, z);
    mesh.vertices.emplace_back(x, y, z);
    twin.push_back(static_cast<int>(mesh.vertices.size()) - 1);
    twin.push_back(static_cast<int>(mesh.vertices.size()) - 2);
    return static_cast<int>(mesh.vertices.size()) - 2;  // the starboard copy
  };
  std::vector<int> skin(S * P), deck_centre(S);
  for (int s = 0; s < S; ++s) {
    for (int j = 0; j < P; ++j) skin[s * P + j] = add(sections[s].x_m, sections[s].points[j].x(), sections[s].points[j].y());
    deck_centre[s] = add(sections[s].x_m, 0.0, sections[s].points[0].y());
  }
  auto v = [&](int s, int j) { return skin[s * P + j]; };
  std::vector<std::array<int, 3>> half;
  for (int s = 0; s + 1 < S; ++s) {
    for (int j = 0; j + 1 < P; ++j) {  // skin, normal towards -y on a wall-sided starboard side
      half.push_back({v(s, j), v(s + 1, j + 1), v(s + 1, j)});
      half.push_back({v(s, j), v(s, j + 1), v(s + 1, j + 1)});
    }
    // deck half, normal +z
    half.push_back({v(s, 0), v(s + 1, 0), deck_centre[s + 1]});
    half.push_back({v(s, 0), deck_centre[s + 1], deck_centre[s]});
  }
  for (int e = 0; e < 2; ++e) {  // end caps: -x at the aft end, +x at the forward end
    // The starboard half of the end section, deck edge -> keel -> deck centre, triangulated by
    // ear clipping: a flat bottom or a knuckle gives collinear points, which ear clipping never
    // turns into zero-area triangles (strips between levels would).
    const int s = e == 0 ? 0 : S - 1;
    std::vector<int> poly;
    for (int j = 0; j < P; ++j) poly.push_back(v(s, j));
    poly.push_back(deck_centre[s]);
    for (const auto& t : ear_clip(mesh.vertices, poly)) {
      std::array<int, 3> f = t;  // counter-clockwise in (y, z): normal +x
      if (e == 0) std::swap(f[1], f[2]);
      half.push_back(f);
    }
  }
  // A face with all three corners on the centreplane (the knife edge of a pointed end meeting
  // the keel) coincides with its own mirror image: the pair would be a zero-thickness fin.
  half.erase(std::remove_if(half.begin(), half.end(),
                            [&](const std::array<int, 3>& t) {
                              return mesh.vertices[t[0]].y() == 0 && mesh.vertices[t[1]].y() == 0 && mesh.vertices[t[2]].y() == 0;
                            }),
             half.end());
  mesh.faces = half;
  for (auto t : half) {
    for (int& i : t) i = twin[i];
    std::swap(t[1], t[2]);
    mesh.faces.push_back(t);
  }
  weld_vertices(mesh);
  if (signed_volume(mesh) < 0) flip_orientation(mesh);  // only for sections given bottom-up; never for valid input
  return mesh;
}

TriangleMesh loft(const SectionOffsets& offsets, const LoftOptions& opt) {
  if (offsets.sections.size() < 2) throw InputError(offsets.name + ": lofting needs at least two sections");
  if (opt.points_per_side < 3) throw InputError("points per side must be at least 3");
  const int P = opt.points_per_side;
  std::vector<double> xs;
  std::vector<std::vector<Eigen::Vector2d>> res;
  for (auto s : offsets.sections) {
    check_half_section(s, offsets.name + ": section at x = " + std::to_string(s.x_m));
    // Close the keel on the centreline if the offsets stop short of it (flat bottom given to its edge).
    if (s.points.back().x() > 0) s.points.emplace_back(0.0, s.points.back().y() - 1e-9 * std::max(1.0, s.points.back().y()));
    xs.push_back(s.x_m);
    res.push_back(resample_by_arc_length(s.points, P));
  }
  // Interpolated stations per interval; bounded, so that absurd coordinates cannot ask for
  // billions of stations (found by fuzzing, tests/fuzz/corpus/mgf).
  constexpr double kMaxStations = 100000;
  double total = 0;
  std::vector<int> subs(xs.size(), 1);
  for (std::size_t k = 0; k + 1 < xs.size(); ++k) {
    const double d = std::ceil((xs[k + 1] - xs[k]) / opt.max_station_spacing_m);
    total += d;
    if (!(total <= kMaxStations))
      throw InputError(
          offsets.name + ": lofting at " + std::to_string(opt.max_station_spacing_m) +
          " m spacing would need more than 100000 stations: check the section x values (metres?) or give a larger --spacing");
    subs[k] = std::max(1, static_cast<int>(d));
  }
  std::vector<HalfSection> out;
  for (std::size_t k = 0; k < xs.size(); ++k) {
    const int sub = subs[k];
    for (int i = 0; i < sub; ++i) {
      if (k + 1 == xs.size() && i > 0) break;
      const double xq = k + 1 < xs.size() ? xs[k] + (xs[k + 1] - xs[k]) * i / sub : xs[k];
      HalfSection h;
      h.x_m = xq;
      for (int j = 0; j < P; ++j) {
        std::vector<double> yj(xs.size()), zj(xs.size());
        for (std::size_t m = 0; m < xs.size(); ++m) {
          yj[m] = res[m][j].x();
          zj[m] = res[m][j].y();
        }
        const double y = i == 0 ? yj[k] : std::max(0.0, pchip(xs, yj, xq));
        const double z = i == 0 ? zj[k] : pchip(xs, zj, xq);
        h.points.emplace_back(y, z);
      }
      // A monotone interpolant of monotone columns keeps z decreasing along the section; enforce
      // it against round-off so that the end caps stay simple polygons.
      for (int j = 1; j < P; ++j) h.points[j].y() = std::min(h.points[j].y(), h.points[j - 1].y());
      out.push_back(std::move(h));
    }
  }
  return loft_half_sections(out);
}

}  // namespace driftstrip
