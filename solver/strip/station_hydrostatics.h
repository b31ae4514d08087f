// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file station_hydrostatics.h
/// Waterplane and displaced-volume data of a hull given by strip stations, integrated along x with
/// the same trapezoid rule as strip.h, so that the hydrostatics and the strip forces describe the
/// same discrete hull (this makes the long-wave limits of the motions exact up to the wave-phase
/// variation along the hull, see the tests).
#include "solver/motions/motions.h"
#include "solver/strip/strip.h"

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

/// Waterplane and volume data by the trapezoid rule over the stations.
/// @param[in] stations hull stations (any order)
/// @param[in] rho_kg_m3 density stored in the result
/// @param[in] g_m_s2 gravity stored in the result
HydrostaticData hydrostatics_from_stations(const std::vector<StripStation>& stations, double rho_kg_m3, double g_m_s2);

}  // namespace driftstrip
