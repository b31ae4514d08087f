// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file loft.h
/// Section offsets of a port/starboard symmetric hull (VERES .mgf or CSV) and lofting them into
/// a closed triangle mesh.
#include "geometry/triangle_mesh.h"

#include <string>
#include <vector>

namespace driftstrip {

/// One half section of a symmetric hull in the design frame.
struct HalfSection {
  double x_m = 0;                       ///< station, forward from midship
  std::vector<Eigen::Vector2d> points;  ///< #P (half-breadth y >= 0, height z above baseline), from the deck down to the keel
};

/// The offsets of a symmetric hull, stations sorted aft to forward.
struct SectionOffsets {
  std::string name;
  double lpp_m = 0;  ///< 0 when the file does not say
  std::vector<HalfSection> sections;
};

/// Read a VERES section geometry file (.mgf): name, three blank lines, Lpp, then blocks to the end of the file, each with its
/// section number, x (from Lpp/2, POSITIVE AFT), point count n and n pairs "y z" from the top down
/// (meshes/README.md). x is turned into the design frame (x forward).
/// @throws InputError naming the file, the line and what was expected
SectionOffsets read_mgf(const std::string& path);

/// Parse the text of a VERES .mgf file. @param[in] text contents @param[in] name file name for messages
SectionOffsets parse_mgf(const std::string& text, const std::string& name);

/// Read section offsets from CSV with header "x_m,y_m,z_m" (design frame; rows grouped by station,
/// each station's points from the deck down to the keel, y >= 0). docs/formats.md.
SectionOffsets parse_offsets_csv(const std::string& text, const std::string& name);

/// Options of loft.
struct LoftOptions {
  int points_per_side = 48;            ///< points of each resampled half section
  double max_station_spacing_m = 1.0;  ///< interpolated stations are added so that none is further apart
};

/// Loft a closed, outward-oriented triangle mesh from half sections. Each section is resampled
/// by arc length to the same number of points; every resampled point is then interpolated along
/// x by a monotone cubic (Fritsch & Carlson 1980, SIAM J. Numer. Anal. 17:238), which is C1 and
/// does not overshoot between stations. Port is the exact mirror of starboard, triangulation
/// included, so drift at +beta and -beta gives mirror results to round-off. The deck, and the
/// end sections (transom, flat bow), are closed with planar caps.
/// @param[in] offsets at least two stations, each with at least two points
/// @param[in] opt resampling
/// @throws InputError if a section has fewer than two points, negative half-breadths, or z that
///         does not decrease from the deck to the keel
TriangleMesh loft(const SectionOffsets& offsets, const LoftOptions& opt = {});

/// Triangulate half sections that all have the same number of points (no resampling).
/// Coincident points (keel, knuckle ends) are welded and collapsed faces dropped.
/// @param[in] sections #S stations, aft to forward, each with #P points from the deck to the keel
TriangleMesh loft_half_sections(const std::vector<HalfSection>& sections);

/// Monotone piecewise-cubic Hermite interpolant (Fritsch & Carlson 1980) of (x, y) at xq.
/// @param[in] x strictly increasing abscissae @param[in] y values @param[in] xq query, inside [x0, xn]
double pchip(const std::vector<double>& x, const std::vector<double>& y, double xq);

}  // namespace driftstrip
