// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/wigley.h"

#include <cmath>

namespace driftstrip {

WigleyHull journee_wigley(int model) {
  // Journee (1992) Table 1: L = 3.0 m, T = 0.1875 m; B = 0.3 m (I, III) or 0.6 m (II, IV).
  WigleyHull h;
  if (model < 1 || model > 4) throw InputError("Journee's Wigley models are numbered 1 to 4, not " + std::to_string(model));
  h.beam_m = (model == 2 || model == 4) ? 0.6 : 0.3;
  h.alpha = model <= 2 ? 1.0 : 0.0;
  h.c = 0.2;
  return h;
}

double wigley_half_breadth(const WigleyHull& h, double x, double z) {
  const double xi = 2.0 * x / h.length_m;
  if (std::abs(xi) >= 1.0) return 0.0;
  double zeta = (h.draft_m - z) / h.draft_m;
  if (zeta < 0) zeta = 0;  // wall-sided above the waterline
  if (zeta > 1) return 0.0;
  const double a = 1 - xi * xi;
  const double eta =
      (1 - zeta * zeta) * a * (1 + h.c * xi * xi) + h.alpha * zeta * zeta * (1 - std::pow(zeta, 8)) * std::pow(a, 4);
  return 0.5 * h.beam_m * eta;
}

std::vector<HalfSection> wigley_sections(const WigleyHull& h, int stations, int points) {
  if (stations < 3 || points < 3) throw InputError("a Wigley mesh needs at least 3 stations and 3 points per section");
  std::vector<HalfSection> out;
  for (int s = 0; s < stations; ++s) {
    HalfSection sec;
    sec.x_m = -0.5 * h.length_m + h.length_m * s / (stations - 1);
    sec.points.emplace_back(wigley_half_breadth(h, sec.x_m, h.draft_m), h.depth_m);  // deck edge
    for (int j = 0; j < points - 1; ++j) {
      const double zeta = double(j) / (points - 2);
      const double z = h.draft_m * (1 - zeta);
      sec.points.emplace_back(wigley_half_breadth(h, sec.x_m, z), z);
    }
    sec.points.back().x() = 0.0;  // keel on the centreline exactly
    out.push_back(std::move(sec));
  }
  return out;
}

TriangleMesh wigley_mesh(const WigleyHull& h, int stations, int points) {
  return loft_half_sections(wigley_sections(h, stations, points));
}

}  // namespace driftstrip
