// SPDX-License-Identifier: GPL-3.0-or-later
#include "solver/section_panels.h"

#include <algorithm>
#include <cmath>

namespace driftstrip {

SectionContour panel_contour(const SectionPiece& piece, int panels, double corner_deg) {
  const auto& p = piece.points;
  const std::size_t n = p.size();
  std::vector<double> s(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) s[i] = s[i - 1] + (p[i] - p[i - 1]).norm();
  // Corner indices (kept exactly), always including both ends.
  std::vector<std::size_t> corners{0};
  const double cmin = std::cos(corner_deg * M_PI / 180.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Eigen::Vector2d a = (p[i] - p[i - 1]).normalized(), b = (p[i + 1] - p[i]).normalized();
    if (a.dot(b) < cmin) corners.push_back(i);
  }
  corners.push_back(n - 1);
  const double total = s.back();
  // Share the panels between the stretches between corners in proportion to their length, at
  // least one each, by plain rounding: mirror-image stretches get the same count, so a symmetric
  // contour stays symmetric (a largest-remainder rule would break ties on one side). The total
  // may differ from `panels` by a few.
  const std::size_t m = corners.size() - 1;
  std::vector<int> count(m);
  for (std::size_t k = 0; k < m; ++k)
    count[k] = std::max(1, static_cast<int>(std::lround((s[corners[k + 1]] - s[corners[k]]) / total * panels)));
  SectionContour c;
  c.points.push_back(p.front());
  std::size_t seg = 0;
  for (std::size_t k = 0; k < m; ++k) {
    const double s0 = s[corners[k]], s1 = s[corners[k + 1]];
    for (int q = 1; q <= count[k]; ++q) {
      if (q == count[k]) {
        c.points.push_back(p[corners[k + 1]]);
        continue;
      }
      const double t = s0 + (s1 - s0) * q / count[k];
      while (seg + 1 < n - 1 && s[seg + 1] < t) ++seg;
      const double len = s[seg + 1] - s[seg];
      const double u = len > 0 ? (t - s[seg]) / len : 0.0;
      c.points.push_back(p[seg] + u * (p[seg + 1] - p[seg]));
    }
  }
  c.points.front().y() = 0.0;
  c.points.back().y() = 0.0;
  return c;
}

SectionGeometry station_geometry(const Station& station, int panels, int* skipped_submerged) {
  SectionGeometry g;
  double perimeter = 0;
  std::vector<double> len;
  int skipped = 0;
  for (const auto& piece : station.pieces) {
    double l = 0;
    for (std::size_t i = 1; i < piece.points.size(); ++i) l += (piece.points[i] - piece.points[i - 1]).norm();
    len.push_back(l);
    if (!piece.submerged) perimeter += l;
  }
  for (std::size_t k = 0; k < station.pieces.size(); ++k) {
    if (station.pieces[k].submerged) {
      ++skipped;
      continue;
    }
    const int n = std::max(8, static_cast<int>(std::lround(panels * len[k] / perimeter)));
    g.pieces.push_back(panel_contour(station.pieces[k], n));
  }
  if (skipped_submerged) *skipped_submerged = skipped;
  return g;
}

}  // namespace driftstrip
