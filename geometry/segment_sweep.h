// SPDX-License-Identifier: GPL-3.0-or-later
// Candidate pairs of segments of a 2D polyline for intersection tests, by a sweep over their y ranges:
// the self-intersection checks of section contours (validate_piece, validate_section) test only the pairs
// whose y ranges overlap, O(n log n + pairs) instead of all n^2/2.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <functional>
#include <vector>

namespace driftstrip {

/// Calls test(i, j), i < j, for every pair of segments whose y ranges (Eigen x()) overlap within tol, until
/// test returns true. Segment k joins points[k] and points[(k + 1) % points.size()], k < segments.
/// @param[in] points    polyline points.
/// @param[in] segments  number of segments (points.size() - 1 for an open polyline, points.size() closed).
/// @param[in] tol       widening of every y range.
/// @param[in] test      the pair test; return true to stop.
/// @return whether a test returned true.
bool any_segment_pair(const std::vector<Eigen::Vector2d>& points, std::size_t segments, double tol,
                      const std::function<bool(std::size_t, std::size_t)>& test);

}  // namespace driftstrip
