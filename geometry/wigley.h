// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file wigley.h
/// Wigley hull forms, the standard analytic test hulls of seakeeping.
///   eta = (1 - zeta^2)(1 - xi^2)(1 + c xi^2) + alpha zeta^2 (1 - zeta^8)(1 - xi^2)^4
///   xi = 2x/L, eta = 2y/B, zeta = (T - z)/T (z above the keel, zeta downward from the waterline)
/// Journee (1992), "Experiments and calculations on four Wigley hull forms", TU Delft report 909,
/// section 2: models I/II have alpha = 1, III/IV alpha = 0, all with c = 0.2. The classic Wigley
/// hull is c = 0, alpha = 0. Above the waterline the sides are continued vertically.
#include "geometry/loft.h"

namespace driftstrip {

struct WigleyHull {
  double length_m = 3.0, beam_m = 0.3, draft_m = 0.1875;
  double alpha = 0.0;        ///< Journee's alpha (1: models I, II; 0: III, IV)
  double c = 0.2;            ///< coefficient of the (1 + c xi^2) factor (0: classic Wigley)
  double depth_m = 0.28125;  ///< keel to deck (1.5 T by default)
};

/// Journee's models: 1..4. @throws InputError for other numbers.
WigleyHull journee_wigley(int model);

/// Half breadth y >= 0 at (x, z). @param[in] x_m from midship @param[in] z_m above the keel.
double wigley_half_breadth(const WigleyHull& h, double x_m, double z_m);

/// Half sections at `stations` uniformly spaced x (ends included) with `points` points from the
/// deck to the keel (one on the waterline, the rest uniform in zeta below it).
std::vector<HalfSection> wigley_sections(const WigleyHull& h, int stations, int points);

/// Closed mesh of the hull. @param[in] stations >= 3 @param[in] points >= 3
TriangleMesh wigley_mesh(const WigleyHull& h, int stations, int points);

}  // namespace driftstrip
