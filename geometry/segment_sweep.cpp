// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/segment_sweep.h"

#include <algorithm>
#include <numeric>

namespace driftstrip {

bool any_segment_pair(const std::vector<Eigen::Vector2d>& points, std::size_t segments, double tol,
                      const std::function<bool(std::size_t, std::size_t)>& test) {
  const std::size_t n = points.size();
  std::vector<double> lo(segments), hi(segments);
  for (std::size_t k = 0; k < segments; ++k) {
    const double a = points[k].x(), b = points[(k + 1) % n].x();
    lo[k] = std::min(a, b) - tol;
    hi[k] = std::max(a, b) + tol;
  }
  std::vector<std::size_t> order(segments);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return lo[a] < lo[b]; });
  for (std::size_t u = 0; u < segments; ++u) {
    const std::size_t i = order[u];
    for (std::size_t v = u + 1; v < segments && lo[order[v]] <= hi[i]; ++v) {
      const std::size_t j = order[v];
      if (test(std::min(i, j), std::max(i, j))) return true;
    }
  }
  return false;
}

}  // namespace driftstrip
