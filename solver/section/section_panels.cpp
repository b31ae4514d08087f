// SPDX-License-Identifier: GPL-3.0-or-later
#include "solver/section/section_panels.h"

#include <algorithm>
#include <cmath>

namespace driftstrip {

SectionContour panel_contour(const SectionPiece& piece, int panels, double corner_deg, const PanelSpacing& spacing) {
  // Points closer than 1e-7 of the contour length carry no shape but give arbitrary turning
  // angles (false corners) and near-zero panels: drop them, keeping both waterline ends.
  double raw_len = 0;
  for (std::size_t i = 1; i < piece.points.size(); ++i) raw_len += (piece.points[i] - piece.points[i - 1]).norm();
  const double tiny = 1e-7 * raw_len;
  std::vector<Eigen::Vector2d> p;
  for (const auto& q : piece.points)
    if (p.empty() || (q - p.back()).norm() > tiny) p.push_back(q);
  if ((p.back() - piece.points.back()).norm() > 0) {
    if (p.size() > 1) p.back() = piece.points.back();
    else p.push_back(piece.points.back());
  }
  const std::size_t n = p.size();
  std::vector<double> len(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) len[i] = (p[i + 1] - p[i]).norm();
  // Turning angle at each interior vertex.
  std::vector<double> turn(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Eigen::Vector2d a = (p[i] - p[i - 1]).normalized(), b = (p[i + 1] - p[i]).normalized();
    turn[i] = std::acos(std::clamp(a.dot(b), -1.0, 1.0));
  }
  double total_len = 0;
  for (double l : len) total_len += l;
  // Weighted arc length: each segment's length times a density that grows with the curvature
  // around it (bilges get more panels) ...
  const double lref = spacing.curvature_weight * total_len / (2 * M_PI);
  std::vector<double> w(n, 0.0);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double density = 1.0 + (len[i] > 0 ? lref * 0.5 * (turn[i] + turn[i + 1]) / len[i] : 0.0);
    w[i + 1] = w[i] + len[i] * density;
  }
  // ... and the panel ends are spaced in it by t - c sin(2 pi t)/(2 pi), which shortens the panels
  // at both waterline ends, where the potential varies fastest, by the factor 1 - c.
  const double c = spacing.end_clustering;
  auto map = [c](double t) { return t - c * std::sin(2 * M_PI * t) / (2 * M_PI); };
  auto inverse = [&](double m) {  // map is monotone for c < 1: Newton from t = m
    double t = m;
    for (int it = 0; it < 50; ++it) {
      const double f = map(t) - m, d = 1 - c * std::cos(2 * M_PI * t);
      const double step = f / d;
      t -= step;
      if (std::abs(step) < 1e-15) break;
    }
    return std::clamp(t, 0.0, 1.0);
  };
  // Sharp corners (chines, a flat bottom's edge) are kept as panel ends so that the area is kept:
  // each stretch between corners gets its rounded share of the panels in the mapped parameter
  // tau, so that mirror-image stretches get the same number (a symmetric contour stays symmetric).
  std::vector<std::size_t> corners{0};
  for (std::size_t i = 1; i + 1 < n; ++i)
    if (turn[i] > corner_deg * M_PI / 180.0) corners.push_back(i);
  corners.push_back(n - 1);
  SectionContour out;
  out.points.push_back(p.front());
  std::size_t seg = 0;
  for (std::size_t k = 0; k + 1 < corners.size(); ++k) {
    const double ta = inverse(w[corners[k]] / w.back()), tb = inverse(w[corners[k + 1]] / w.back());
    const int m = std::max(1, static_cast<int>(std::lround((tb - ta) * panels)));
    for (int q = 1; q < m; ++q) {
      const double t = w.back() * map(ta + (tb - ta) * q / m);
      while (seg + 2 < n && w[seg + 1] < t) ++seg;
      const double dw = w[seg + 1] - w[seg];
      const double u = dw > 0 ? std::clamp((t - w[seg]) / dw, 0.0, 1.0) : 0.0;
      out.points.push_back(p[seg] + u * (p[seg + 1] - p[seg]));
    }
    out.points.push_back(p[corners[k + 1]]);
  }
  // never two points closer than `tiny` (rounding of the mapped parameter near a corner)
  SectionContour clean;
  for (const auto& q : out.points)
    if (clean.points.empty() || (q - clean.points.back()).norm() > tiny) clean.points.push_back(q);
  clean.points.back() = p.back();
  clean.points.front().y() = 0.0;
  clean.points.back().y() = 0.0;
  return clean;
}

/// A closed (submerged) contour resampled to n panels uniformly in arc length, counter-clockwise,
/// first point kept.
SectionContour closed_panel_contour(const SectionPiece& piece, int panels) {
  const auto& p = piece.points;
  const std::size_t n = p.size();
  std::vector<double> s(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) s[i + 1] = s[i] + (p[(i + 1) % n] - p[i]).norm();
  SectionContour c;
  c.submerged = true;
  std::size_t seg = 0;
  for (int q = 0; q < panels; ++q) {
    const double t = s[n] * q / panels;
    while (seg + 1 < n && s[seg + 1] < t) ++seg;
    const double len = s[seg + 1] - s[seg];
    const double u = len > 0 ? (t - s[seg]) / len : 0.0;
    c.points.push_back(p[seg] + u * (p[(seg + 1) % n] - p[seg]));
  }
  double area2 = 0;
  for (std::size_t i = 0; i < c.points.size(); ++i) {
    const auto& a = c.points[i];
    const auto& b = c.points[(i + 1) % c.points.size()];
    area2 += a.x() * b.y() - b.x() * a.y();
  }
  if (area2 < 0) std::reverse(c.points.begin() + 1, c.points.end());
  return c;
}

SectionGeometry station_geometry(const Station& station, int panels) {
  SectionGeometry g;
  // Panels are shared out by perimeter over all pieces, at least 8 each; submerged pieces are
  // closed contours solved in the same system.
  std::vector<double> len;
  double all = 0;
  for (const auto& piece : station.pieces) {
    double l = 0;
    for (std::size_t i = 1; i < piece.points.size(); ++i) l += (piece.points[i] - piece.points[i - 1]).norm();
    len.push_back(l);
    all += l;
  }
  for (std::size_t k = 0; k < station.pieces.size(); ++k) {
    const int n = std::max(8, static_cast<int>(std::lround(panels * len[k] / all)));
    if (station.pieces[k].submerged) g.pieces.push_back(closed_panel_contour(station.pieces[k], n));
    else g.pieces.push_back(panel_contour(station.pieces[k], n));
  }
  return g;
}

}  // namespace driftstrip
