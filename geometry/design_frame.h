// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file design_frame.h
/// Sanity of a hull's placement in the design frame (docs/conventions.md: x forward from midship,
/// y to port, z up from the baseline). A hull exported with the origin at the aft perpendicular, lying
/// on its side, or with its keel off z = 0 gives hydrostatics that look like numbers but are not the
/// ship's; these checks turn each such case into a warning that names the likely fix.
#include <string>
#include <vector>

#include "geometry/hydrostatics.h"

namespace driftstrip {

/// Thresholds of design_frame_warnings (documented in docs/conventions.md#design-frame-checks).
struct DesignFrameLimits {
  double keel_offset_fraction = 0.005;  ///< |lowest z| beyond this fraction of the hull's height: warn
  double lcb_fraction = 0.1;            ///< |LCB - midship|, or |middle of the waterline| (x = 0 is midship), beyond this fraction of L: warn
  double flat_ratio = 10.0;             ///< beam > depth x this: the hull lies on its side
  double model_length_m = 20.0;         ///< a waterline shorter than this with sea-water density: hint
};

/// Warnings about the placement of a hull in the design frame.
/// @param[in] mesh  hull in the design frame
/// @param[in] h     its hydrostatics at the waterline the user gave (compute_hydrostatics)
/// @param[in] lpp_given  true when the user gave Lpp (then midship is x = 0)
/// @param[in] lim   thresholds
/// @return one message per finding, each with the option that likely fixes it
std::vector<std::string> design_frame_warnings(const TriangleMesh& mesh, const Hydrostatics& h, bool lpp_given,
                                               const DesignFrameLimits& lim = {});

}  // namespace driftstrip
