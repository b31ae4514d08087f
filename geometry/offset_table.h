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
/// PDStrip geometry input (Soeding & Bertram): "nse sym tg", then per section "x nof ngap" and
/// the y and z lists; asymmetric sections (sym = F), z from the waterline (set zwl = 0 in
/// pdstrip.inp). Only the waterline-piercing piece of largest area is written per station.
std::string offset_table_to_pdstrip(const OffsetTable& t, std::vector<std::string>* warnings = nullptr);
/// The classic table (thesis Table 3.2): per station and waterline, starboard and port half-breadths.
std::string offset_table_to_half_breadth_table(const OffsetTable& t, int waterlines);

/// Parse a contour CSV (header y_m,z_m; one point per row, from the starboard waterline round the
/// keel to the port waterline) and validate it. @throws InputError naming the file and line
SectionPiece parse_contour_csv(const std::string& text, const std::string& name);

/// Check a contour as the solver needs it (ordering, waterline ends, finite values).
/// @throws InputError naming `where` and the point
void validate_piece(const SectionPiece& p, const std::string& where);

}  // namespace driftstrip
