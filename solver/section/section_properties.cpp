// SPDX-License-Identifier: GPL-3.0-or-later
#include "solver/section/section_properties.h"

#include <cmath>
#include <stdexcept>

namespace driftstrip {

SectionProperties section_properties(const SectionGeometry& g) {
  SectionProperties s;
  double a2 = 0, cy6 = 0, cz6 = 0;
  for (const auto& piece : g.pieces) {
    const auto& p = piece.points;
    if (p.size() < 2) continue;
    // Area and centroid of the closed polygon (a waterline piece is closed along z = 0).
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Eigen::Vector2d& a = p[i];
      const Eigen::Vector2d& b = p[(i + 1) % p.size()];
      const double cr = a.x() * b.y() - b.x() * a.y();
      a2 += cr;
      cy6 += (a.x() + b.x()) * cr;
      cz6 += (a.y() + b.y()) * cr;
    }
    if (piece.submerged) continue;  // submerged: volume only, no waterplane
    const double yf = p.front().x(), yl = p.back().x();
    const double tol = 1e-9 * std::max(1.0, std::abs(yl - yf));
    if (std::abs(p.front().y()) > tol || std::abs(p.back().y()) > tol)
      throw std::invalid_argument("section_properties: a contour must start and end on the waterline z = 0");
    if (yl < yf) throw std::invalid_argument("section_properties: contour must run starboard -> port");
    s.beam_m += yl - yf;
    s.int_y_dl_m2 += 0.5 * (yl * yl - yf * yf);
    s.int_y2_dl_m3 += (yl * yl * yl - yf * yf * yf) / 3.0;
  }
  s.area_m2 = 0.5 * a2;
  if (s.area_m2 > 0) s.centroid_m = Eigen::Vector2d(cy6, cz6) / (3.0 * a2);
  return s;
}

}  // namespace driftstrip
