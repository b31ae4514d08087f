// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file frames.h
/// The hull and travel frames (docs/conventions.md): the travel frame is the hull frame turned by +beta
/// about z. One place for the rotations of vectors, 6x6 matrices and tensors between them.
#include "geometry/offset_table.h"
#include "solver/motions/motions.h"

namespace driftstrip {

/// The drift angle of a cut in radians: the solver's one conversion of OffsetTable::drift_deg.
inline double drift_angle_rad(const OffsetTable& t) { return t.drift_deg * M_PI / 180.0; }

/// 6x6 transformation T = blockdiag(R, R) for a rotation by beta about +z (acts on translation and
/// rotation vectors alike).
/// @param[in] beta_rad rotation angle
Matrix6d rotation_about_z_6dof(double beta_rad);

/// Rotate a 5-vector (sway, heave, roll, pitch, yaw) from the travel frame to the hull frame,
/// v_hull = R(beta) v_travel for (surge, sway) and (roll, pitch), surge taken as zero
/// (docs/theory.md section 1).
/// @param[in] v_travel sway, heave, roll, pitch, yaw in travel axes
/// @param[in] beta_rad drift angle
/// @param[in] surge_travel the travel-frame surge of the same point (the rigid surge DOF is not
///            solved; for a point off the origin the rotations still move it along x)
Vector5cd travel_to_hull(const Vector5cd& v_travel, double beta_rad, Complex surge_travel = 0.0);

/// 6x6 T = blockdiag(R(-beta), R(-beta)): hull components -> travel components.
Matrix6d hull_to_travel_6dof(double beta_rad);

/// A 5x5 matrix of the travel frame (e.g. added mass) in hull axes: embedded in 6x6 with zero
/// surge row and column, T^T A T, surge dropped again.
Matrix5d travel_to_hull_matrix(const Matrix5d& a_travel, double beta_rad);

/// Mass properties of the same body in axes turned by psi about z (travel = hull turned by
/// +beta: psi = -beta): centre of gravity rotated as a vector, inertia as a tensor.
MassProperties rotate_mass_about_z(const MassProperties& m, double psi_rad);

/// Waterplane and volume data turned by psi about z (moments as vectors and tensors; hull -> travel: psi = -beta).
/// @param[in] h data @param[in] psi_rad angle @return the same data in the turned axes
HydrostaticData rotate_hydrostatic_data(const HydrostaticData& h, double psi_rad);

}  // namespace driftstrip
