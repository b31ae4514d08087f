// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file offset_table.h
/// The "New Offset Table" of the Alternative Strip Method: the wetted contours of a hull cut
/// across its direction of travel at a drift angle, and its file formats (docs/formats.md).
#include <Eigen/Dense>
#include <string>
#include <vector>

namespace driftstrip {

/// One wetted piece of a station: a waterline-piercing contour ordered from the starboard
/// waterline point round the keel to the port waterline point, or a fully submerged closed
/// contour (first point not repeated). Travel frame, z = 0 on the calm waterline.
struct SectionPiece {
  std::vector<Eigen::Vector2d> points;  ///< #P (y, z) in metres
  bool submerged = false;               ///< true: closed contour below the waterline
  /// Wetted area (m^2): shoelace over the contour closed along the waterline.
  double area_m2() const;
};

/// One station of the offset table.
struct Station {
  double x_m = 0;   ///< along the track, forward, from midship
  double dx_m = 0;  ///< length of track this station stands for (integration weight)
  std::vector<SectionPiece> pieces;
  double area_m2() const;
};

/// The offset table of one hull at one drift angle and draft.
struct OffsetTable {
  std::string source;       ///< mesh file it was cut from
  std::string source_hash;  ///< mesh_hash of that mesh
  double drift_deg = 0;     ///< beta (docs/conventions.md)
  double draft_m = 0;
  double waterline_z_m = 0;         ///< waterline height in the mesh (design) frame
  std::string spacing = "uniform";  ///< "uniform" or "cosine"
  double x_min_m = 0, x_max_m = 0;  ///< wetted extent along the track
  std::vector<Station> stations;    ///< aft to forward
  std::vector<std::string> notes;   ///< e.g. stations dropped for having no wetted part
  /// Sum of station areas times dx: the underwater volume by the midpoint rule (m^3).
  double volume_m3() const;
};

/// Starboard and port half-breadths at height z (m below the waterline is negative), measured
/// from the track centreline: {starboard (>= 0 when the hull is there), port}. NaN if the
/// station has no width at that height.
std::array<double, 2> half_breadths(const Station& s, double z_m);

/// Native text format, version 1 (docs/formats.md).
std::string offset_table_to_text(const OffsetTable& t);
/// Parse the native format. @throws InputError naming the file, the line and what was expected
OffsetTable parse_offset_table(const std::string& text, const std::string& name);
/// Tidy CSV: station,x_m,piece,point,y_m,z_m (one row per contour point).
std::string offset_table_to_csv(const OffsetTable& t);
/// Options of offset_table_to_pdstrip.
struct PdstripGeometryOptions {
  int points = 60;                      ///< points per waterline-piercing piece, evenly spaced by arc length
  int submerged_points = 16;            ///< points of a fully submerged piece (bulb, dome) joined in by gaps
  double end_half_width_m = 0.01;       ///< half-width of the tiny end sections (PDStrip needs > 1 cm of width)
};

/// PDStrip's limits (pdstrip.f90 of 2014: nsemax = 100, nof <= 100 for sym = F).
inline constexpr int kPdstripMaxSections = 100;
inline constexpr int kPdstripMaxPoints = 100;

/// What offset_table_to_pdstrip wrote.
struct PdstripGeometry {
  std::string text;                   ///< the geometry file
  int sections = 0;                   ///< written, the two tiny end sections included
  double trapezoid_volume_m3 = 0;     ///< PDStrip's trapezoidal sum of the written areas along x
  std::vector<std::string> warnings;  ///< pieces left out, and the like
};

/// PDStrip geometry input (Soeding & Bertram; pdstrip.f90 reads "nse sym tg", then per section "x nof ngap
/// gap(1:ngap)" and the y and z lists): asymmetric sections (sym = F) from the starboard waterline under the keel
/// to the port waterline, z from the waterline (zwl = 0 in pdstrip.inp), aft to forward. Each piercing piece is
/// resampled to `points` points by arc length; one fully submerged piece per station is joined in through two
/// gaps; tiny sections at the two ends of the wetted length close PDStrip's trapezoidal integration along x,
/// which treats its first and last section as the hull's ends (PDStrip manual, section 21.2).
/// @throws InputError when a limit of PDStrip is exceeded (sections, points, panels longer than the draft)
PdstripGeometry offset_table_to_pdstrip(const OffsetTable& t, const PdstripGeometryOptions& opt = {});
/// The classic table (thesis Table 3.2): per station and waterline, starboard and port half-breadths.
std::string offset_table_to_half_breadth_table(const OffsetTable& t, int waterlines);

/// Parse a contour CSV (header y_m,z_m; one point per row, from the starboard waterline round the
/// keel to the port waterline) and validate it. @throws InputError naming the file and line
SectionPiece parse_contour_csv(const std::string& text, const std::string& name);

/// Check a contour as the solver needs it (ordering, waterline ends, finite values).
/// @throws InputError naming `where` and the point
void validate_piece(const SectionPiece& p, const std::string& where);

}  // namespace driftstrip
