// SPDX-License-Identifier: GPL-3.0-or-later
// Shared section geometries for the benchmark and the result-dump tool.
#pragma once

#include "solver/section/section_bem.h"

#include <cmath>
#include <vector>

namespace bench {

/// Semicircle of radius 1 with n panels (uniform angular spacing), starboard -> keel -> port.
inline driftstrip::SectionGeometry semicircle(int n) {
  const double pi = 3.14159265358979323846;
  driftstrip::SectionContour c;
  for (int i = 0; i <= n; ++i) {
    const double th = pi + pi * i / n;
    c.points.emplace_back(std::cos(th), i == 0 || i == n ? 0.0 : std::sin(th));
  }
  return {{c}};
}

/// Asymmetric trapezoid (-1,0) -> (-0.4,-1) -> (1,-1) -> (1,0) with n panels in total: the corners are kept
/// and the panels are distributed over the three edges in proportion to their lengths (largest remainder),
/// uniformly along each edge.
inline driftstrip::SectionGeometry trapezoid(int n) {
  const std::vector<Eigen::Vector2d> c = {{-1.0, 0.0}, {-0.4, -1.0}, {1.0, -1.0}, {1.0, 0.0}};
  double len[3], total = 0.0;
  for (int e = 0; e < 3; ++e) total += (len[e] = (c[e + 1] - c[e]).norm());
  int cnt[3], used = 0;
  double rem[3];
  for (int e = 0; e < 3; ++e) {
    const double x = n * len[e] / total;
    cnt[e] = static_cast<int>(std::floor(x));
    rem[e] = x - cnt[e];
    used += cnt[e];
  }
  while (used < n) {
    int best = 0;
    for (int e = 1; e < 3; ++e)
      if (rem[e] > rem[best]) best = e;
    ++cnt[best];
    rem[best] = -1.0;
    ++used;
  }
  driftstrip::SectionContour s;
  s.points.push_back(c[0]);
  for (int e = 0; e < 3; ++e) {
    for (int i = 1; i <= cnt[e]; ++i) s.points.push_back(c[e] + (c[e + 1] - c[e]) * (double(i) / cnt[e]));
  }
  return {{s}};
}

}  // namespace bench
