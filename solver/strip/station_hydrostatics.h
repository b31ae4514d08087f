// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file station_hydrostatics.h
/// Waterplane and displaced-volume data of a hull given by strip stations, integrated along x with
/// the same trapezoid rule as strip.h, so that the hydrostatics and the strip forces describe the
/// same discrete hull (this makes the long-wave limits of the motions exact up to the wave-phase
/// variation along the hull, see the tests).
#include "solver/motions/motions.h"
#include "solver/section/section_properties.h"
#include "solver/strip/strip.h"

namespace driftstrip {

/// Waterplane and volume data by the trapezoid rule over the stations.
/// @param[in] stations hull stations (any order)
/// @param[in] rho_kg_m3 density stored in the result
/// @param[in] g_m_s2 gravity stored in the result
HydrostaticData hydrostatics_from_stations(const std::vector<StripStation>& stations, double rho_kg_m3, double g_m_s2);

}  // namespace driftstrip
