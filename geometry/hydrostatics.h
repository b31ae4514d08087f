// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file hydrostatics.h
/// Hydrostatics of a hull mesh floating upright with a horizontal waterline.
/// All integrals are exact for the polyhedral mesh: the divergence theorem turns the volume and
/// its moments into integrals over the wetted faces only (fields chosen to vanish on the
/// waterplane), and the waterplane moments into integrals of n_z over the same faces.
#include "geometry/triangle_mesh.h"

#include <optional>

namespace driftstrip {

/// Hydrostatic particulars. Positions are in the mesh (design) frame.
struct Hydrostatics {
  double waterline_z_m = 0;   ///< z of the waterplane in the mesh frame
  double draft_m = 0;         ///< waterline_z: the draft above the baseline z = 0 of the design frame
  double keel_z_m = 0;        ///< z of the lowest point of the hull (0 for a hull on the baseline; < 0 with a dome or skeg)
  Eigen::Vector3d lowest_point_m{0, 0, 0};  ///< where the hull is lowest
  double rho_kg_m3 = 1025;    ///< water density used for the displacement
  double volume_m3 = 0;       ///< underwater volume
  double displacement_t = 0;  ///< rho * volume / 1000
  Eigen::Vector3d center_of_buoyancy_m{0, 0, 0};
  double waterplane_area_m2 = 0;
  Eigen::Vector2d center_of_flotation_m{0, 0};  ///< (x, y)
  double waterplane_ixx_m4 = 0;                 ///< int (y - y_F)^2 dA, transverse second moment about the flotation centre
  double waterplane_iyy_m4 = 0;                 ///< int (x - x_F)^2 dA, longitudinal
  double waterplane_ixy_m4 = 0;                 ///< int (x - x_F)(y - y_F) dA, product (0 for a symmetric upright hull)
  double bm_transverse_m = 0, bm_longitudinal_m = 0;
  double kb_m = 0;                                    ///< centre of buoyancy above the baseline z = 0
  double km_transverse_m = 0, km_longitudinal_m = 0;  ///< above the baseline z = 0
  double waterline_length_m = 0, waterline_breadth_m = 0;
  double waterline_x_min_m = 0, waterline_x_max_m = 0;
  double wetted_surface_m2 = 0;
  double midship_x_m = 0;  ///< where the midship section area was taken
  double midship_area_m2 = 0;
  double reference_length_m = 0;  ///< Lpp if given, else the waterline length
  double block_coefficient = 0, midship_coefficient = 0, waterplane_coefficient = 0, prismatic_coefficient = 0;
};

/// Options of compute_hydrostatics.
struct HydrostaticsOptions {
  double rho_kg_m3 = 1025.0;
  std::optional<double> lpp_m;  ///< with Lpp: Cb, Cw use Lpp and the midship section is x = 0;
                                ///< without: the waterline length and its middle
};

/// Compute the hydrostatics at a horizontal waterline z = waterline_z. Draft, KB, KM and the form
/// coefficients are measured from the baseline z = 0 of the design frame (docs/conventions.md), as in
/// every hydrostatics table: a sonar dome or a skeg below the baseline adds volume, not draft.
/// @param[in] mesh hull in the design frame, faces oriented outward, closed below the waterline
/// @param[in] waterline_z_m z of the waterplane in the mesh frame (= the draft above the baseline)
/// @param[in] opt density and reference length
/// @throws InputError when the waterline is below the keel, at or below the baseline z = 0, or above
///         the top of the hull, or when the hull has an opening (border edge) below the waterline
Hydrostatics compute_hydrostatics(const TriangleMesh& mesh, double waterline_z_m, const HydrostaticsOptions& opt = {});

/// Area of the transverse section x = x0 below z = waterline_z (Green's theorem over the oriented
/// cut segments, so the segments need not be ordered). @return area in m^2
double section_area(const TriangleMesh& mesh, double x0, double waterline_z_m);

}  // namespace driftstrip
