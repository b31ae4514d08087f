// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file motions.h
/// Rigid-body mass matrix, hydrostatic restoring matrix and the frequency-domain equations of
/// motion for the 5 strip-theory modes (Sway, Heave, Roll, Pitch, Yaw), all about the origin
/// (midship, calm waterline). Conventions in modes.h; derivations in motions.cpp.
///
/// The 6x6 versions (surge, sway, heave, roll, pitch, yaw) exist because the mass and restoring
/// matrices are tensors only with all six modes: for a rotation beta about z,
/// M' = T M T^T and C' = T C T^T with T = blockdiag(R, R) (docs/theory.md §1). The 5x5 matrices are
/// the 6x6 ones with the surge row and column removed.
#include "solver/motions/modes.h"

namespace driftstrip {

/// Mass and its distribution.
struct MassProperties {
  double mass_kg = 0;
  Eigen::Vector3d cog_m = Eigen::Vector3d::Zero();  ///< (x_G, y_G, z_G) in hull axes
  /// Inertia tensor about G, I_ij = Int (|r|^2 delta_ij - r_i r_j) dm with r measured from G.
  /// Off-diagonal entries are therefore MINUS the products of inertia (I_xy = -Int x y dm).
  Eigen::Matrix3d inertia_about_cog_kg_m2 = Eigen::Matrix3d::Zero();
};

/// Waterplane and displaced-volume data at the calm waterline z = 0 (hull axes).
struct HydrostaticData : Fluid {  // the density and gravity it was integrated with
  double waterplane_area_m2 = 0;  ///< A_w
  double int_x_dA_m3 = 0;         ///< Int_wp x dA
  double int_y_dA_m3 = 0;         ///< Int_wp y dA
  double int_x2_dA_m4 = 0;        ///< Int_wp x^2 dA (about the origin, not the flotation centre)
  double int_y2_dA_m4 = 0;        ///< Int_wp y^2 dA
  double int_xy_dA_m4 = 0;        ///< Int_wp x y dA (product; nonzero e.g. for a hull yawed in the frame)
  double volume_m3 = 0;           ///< displaced volume V
  Eigen::Vector3d centre_of_buoyancy_m = Eigen::Vector3d::Zero();  ///< (x_B, y_B, z_B)
};

/// Mass properties from the mass, the centre of gravity, the radii of gyration about G and the products of
/// inertia Int x y dm, Int x z dm, Int y z dm about G: I = m diag(kxx^2, kyy^2, kzz^2) with the products
/// entered with a minus sign (I_ij = Int (|r|^2 delta_ij - r_i r_j) dm).
/// @param[in] mass_kg m @param[in] cog_m centre of gravity @param[in] radii_m (kxx, kyy, kzz)
/// @param[in] products_kg_m2 (Ixy, Ixz, Iyz) as integrals of x y, x z, y z dm
MassProperties mass_from_gyradii(double mass_kg, const Eigen::Vector3d& cog_m, const Eigen::Vector3d& radii_m,
                                 const Eigen::Vector3d& products_kg_m2);

/// Transverse metacentric height about the centreline, GM_T = (Int y^2 dA - (Int y dA)^2 / A) / V + z_B - z_G
/// (e.g. Lewis 1988, PNA I, ch. 2): C44 / (rho g V) for m = rho V.
/// @param[in] h waterplane and volume data (z from the waterline) @param[in] z_g_m centre of gravity above the waterline
double transverse_metacentric_height(const HydrostaticData& h, double z_g_m);

/// 6x6 rigid-body mass matrix about the origin (surge..yaw).
/// @param[in] m mass properties
Matrix6d rigid_body_mass_matrix_6dof(const MassProperties& m);

/// 5x5 rigid-body mass matrix about the origin (Sway..Yaw): the 6x6 without surge.
/// @param[in] m mass properties
Matrix5d rigid_body_mass_matrix(const MassProperties& m);

/// 6x6 hydrostatic + gravity restoring matrix about the origin (surge..yaw), F = -C xi.
/// @param[in] h waterplane and volume data
/// @param[in] m mass properties (weight m g acting at G)
Matrix6d hydrostatic_restoring_6dof(const HydrostaticData& h, const MassProperties& m);

/// 5x5 restoring matrix (the 6x6 without surge).
/// @param[in] h waterplane and volume data
/// @param[in] m mass properties
Matrix5d hydrostatic_restoring(const HydrostaticData& h, const MassProperties& m);

/// Additional linear roll damping as a fraction of critical:
/// B44_add = 2 zeta sqrt(C44 (M44 + A44)).
/// @param[in] fraction_of_critical zeta (>= 0)
/// @param[in] c44 roll restoring about the origin (> 0)
/// @param[in] m44 rigid-body roll inertia about the origin
/// @param[in] a44 roll added inertia about the origin at the encounter frequency
/// @throws std::invalid_argument when c44 <= 0 or M44 + A44 <= 0 with zeta > 0
double additional_roll_damping(double fraction_of_critical, double c44, double m44, double a44);

/// Complex motion amplitudes at the origin for one wave.
struct MotionResponse {
  WaveCondition wave;
  /// xi_j per unit wave amplitude: translations in m per m, rotations in rad per m
  /// (complex amplitude of Re(xi e^{+i omega_e t}), phase lead on the crest at the origin).
  Vector5cd xi = Vector5cd::Zero();

  /// Motion of one mode per unit wave amplitude. @param[in] m mode
  Complex operator[](Mode m) const { return xi(index(m)); }
  /// RAO: translations per A, rotations per k A (dimensionless).
  Vector5cd rao() const;
};

/// Solve [-omega_e^2 (M + A) + i omega_e B + C] xi = F (time factor e^{+i omega_e t}) with Eigen's
/// complex LU (full pivoting, so a singular system is reported instead of returning garbage).
/// @param[in] mass rigid-body mass matrix about the origin
/// @param[in] added_mass A at omega_e
/// @param[in] damping B at omega_e, the additional (viscous) roll damping included (roll_damping.h)
/// @param[in] restoring C
/// @param[in] force exciting force per unit wave amplitude
/// @param[in] wave wave condition (omega_e is used in the equation, k for the RAO)
/// @throws std::runtime_error when the system matrix is singular
MotionResponse solve_motions(const Matrix5d& mass, const Matrix5d& added_mass, const Matrix5d& damping, const Matrix5d& restoring,
                             const Vector5cd& force, const WaveCondition& wave);

/// Complex translation (surge, sway, heave) of the hull point r: xi_t + xi_r x r, with the surge
/// DOF itself taken as zero (not modelled); its x component is the surge induced by the rotations.
/// @param[in] r response at the origin
/// @param[in] point_m point in hull axes, e.g. the centre of gravity
Eigen::Vector3cd translation_at_point(const MotionResponse& r, const Eigen::Vector3d& point_m);

}  // namespace driftstrip
