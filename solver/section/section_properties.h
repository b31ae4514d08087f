// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file section_properties.h
/// Area, centroid and waterline moments of a wetted section (the strip integration's areas, the
/// hydrostatics of a hull given by stations).
#include "solver/section/section_bem.h"

namespace driftstrip {

/// Section properties below the waterline (polygons closed along z = 0).
struct SectionProperties {
  double area_m2 = 0;
  Eigen::Vector2d centroid_m = Eigen::Vector2d::Zero();  ///< (y, z) of the area centroid
  double beam_m = 0;                                     ///< waterline breadth (sum over pieces)
  double int_y_dl_m2 = 0;                                ///< Int_wl y dy
  double int_y2_dl_m3 = 0;                               ///< Int_wl y^2 dy
};

/// Exact polygon properties of one section (shoelace formulas).
/// @param[in] g section (each piece starts and ends on z = 0)
/// @throws std::invalid_argument when a piece does not start/end at z = 0 or runs port -> starboard
SectionProperties section_properties(const SectionGeometry& g);

}  // namespace driftstrip
