// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file section_panels.h
/// From the cut contours of the offset table to the panel contours the section solver takes.
/// A mesh cut gives many short, irregular segments (one per triangle crossed); the BEM wants a
/// chosen number of panels spread along the contour.
#include "geometry/offset_table.h"
#include "solver/section/section_bem.h"

namespace driftstrip {

/// How panels are spread along a contour.
struct PanelSpacing {
  double end_clustering = 0.5;    ///< c in [0, 1): panels at the waterline ends are (1 - c) times the mean length
  double curvature_weight = 0.3;  ///< alpha: extra panels where the contour turns (bilge); 0: by arc length only
};

/// Resample one wetted piece to about n panels, keeping both waterline ends exactly on z = 0 and
/// every corner whose turning angle exceeds `corner_deg` (a chine, a flat bottom's edge), so that
/// the area is kept. Between them the panel ends are spaced in a curvature-weighted arc length
/// (density 1 + alpha (L / 2 pi) dtheta/ds) by t - c sin(2 pi t)/(2 pi), which clusters them at the
/// waterline ends. Mirror-image contours get mirror-image panels.
/// @param[in] piece contour from the starboard to the port waterline
/// @param[in] panels n >= 4
/// @param[in] corner_deg corners sharper than this are kept as panel ends
/// @param[in] spacing clustering parameters
/// @return about n + 1 points
SectionContour panel_contour(const SectionPiece& piece, int panels, double corner_deg = 30.0, const PanelSpacing& spacing = {});

/// All pieces of a station, the panels shared out by perimeter (at least 8 per piece):
/// waterline-piercing pieces through panel_contour, fully submerged ones (a bulb cut clear of the
/// surface, a dome) as closed counter-clockwise contours uniform in arc length.
/// @param[in] station offset-table station
/// @param[in] panels total panels for the station
SectionGeometry station_geometry(const Station& station, int panels);

}  // namespace driftstrip
