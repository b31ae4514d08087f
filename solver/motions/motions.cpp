// SPDX-License-Identifier: GPL-3.0-or-later
/// @file motions.cpp
/// Mass, restoring and the equations of motion (conventions: modes.h).
///
/// Mass matrix (6x6 about the origin O, r_G = (x_G, y_G, z_G), [r]x the cross-product matrix,
/// [r]x v = r x v). Momentum p = m (v + w x r_G) = m v - m [r_G]x w; angular momentum about O
/// h = I_G w + r_G x m (v + w x r_G) = m [r_G]x v + (I_G - m [r_G]x [r_G]x) w. Hence
///   M = [[ m 1, -m [r_G]x ], [ m [r_G]x, I_G - m [r_G]x^2 ]],
/// e.g. M24 = -m z_G, M26 = m x_G, M35 = -m x_G, M34 = m y_G, M44 = I_G,xx + m (y_G^2 + z_G^2)
/// (the entries of docs/theory.md §4, now with y_G and the full tensor).
///
/// Restoring (6x6 about O, F = -C xi, waterplane at z = 0). A hull point r moves by
/// xi_t + alpha x r with alpha = (xi4, xi5, xi6); a waterplane point (x, y, 0) rises by
/// xi3 + y xi4 - x xi5 (roll: port up; pitch: bow down). The lost buoyancy of that strip and the
/// rotation of the buoyancy and weight vectors' lever arms (alpha x r_B, alpha x r_G, forces stay
/// vertical) give
///   C33 = rho g A_w,  C34 = C43 = rho g Int y dA,  C35 = C53 = -rho g Int x dA,
///   C44 = rho g Int y^2 dA + rho g V z_B - m g z_G,  C45 = C54 = -rho g Int x y dA,
///   C55 = rho g Int x^2 dA + rho g V z_B - m g z_G,
///   C46 = -rho g V x_B + m g x_G,  C56 = -rho g V y_B + m g y_G  (C64 = C65 = 0),
/// which is the standard matrix of linear hydrostatics (e.g. the WAMIT User Manual's hydrostatic
/// coefficients). C46, C56 vanish in free-floating equilibrium (m = rho V, x_G = x_B, y_G = y_B).
/// For an upright hull C44 = rho g V GM_T (docs/theory.md §4). Every block is a tensor under
/// rotation about z: (Int y dA, -Int x dA) is the first-moment vector turned by -90 deg, the
/// (roll, pitch) block is the waterplane inertia tensor Int (|r|^2 1 - r r^T) dA plus an isotropic
/// part, and (C46, C56) is a vector, so C' = T C T^T with T = blockdiag(R, R).
///
/// Equation of motion, time factor e^{+i omega_e t} (xi' = i omega_e xi, xi'' = -omega_e^2 xi):
///   (M + A) xi'' + B xi' + C xi = F   =>   [-omega_e^2 (M + A) + i omega_e B + C] xi = F
/// (docs/theory.md §4 writes -i omega_e B for e^{-i omega t}; the sign flips with the time factor).
#include "solver/motions/motions.h"

#include <cmath>
#include <stdexcept>

namespace driftstrip {

namespace {

/// Cross-product matrix [r]x with [r]x v = r x v. @param[in] r vector
Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& r) {
  Eigen::Matrix3d c;
  c << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return c;
}

/// Drop surge (row and column 0) from a 6x6 matrix. @param[in] m 6x6 matrix
Matrix5d drop_surge(const Matrix6d& m) { return m.bottomRightCorner<5, 5>(); }

}  // namespace

Matrix6d rigid_body_mass_matrix_6dof(const MassProperties& m) {
  const Eigen::Matrix3d rx = cross_matrix(m.cog_m);
  Matrix6d out;
  out.topLeftCorner<3, 3>() = m.mass_kg * Eigen::Matrix3d::Identity();
  out.topRightCorner<3, 3>() = -m.mass_kg * rx;
  out.bottomLeftCorner<3, 3>() = m.mass_kg * rx;
  out.bottomRightCorner<3, 3>() = m.inertia_about_cog_kg_m2 - m.mass_kg * rx * rx;
  return out;
}

Matrix5d rigid_body_mass_matrix(const MassProperties& m) { return drop_surge(rigid_body_mass_matrix_6dof(m)); }

Matrix6d hydrostatic_restoring_6dof(const HydrostaticData& h, const MassProperties& m) {
  const double rg = h.rho_kg_m3 * h.g_m_s2;
  const double buoyancy = rg * h.volume_m3;
  const double weight = m.mass_kg * h.g_m_s2;
  const Eigen::Vector3d& b = h.centre_of_buoyancy_m;
  const Eigen::Vector3d& g = m.cog_m;
  Matrix6d c = Matrix6d::Zero();
  c(2, 2) = rg * h.waterplane_area_m2;
  c(2, 3) = c(3, 2) = rg * h.int_y_dA_m3;
  c(2, 4) = c(4, 2) = -rg * h.int_x_dA_m3;
  c(3, 3) = rg * h.int_y2_dA_m4 + buoyancy * b.z() - weight * g.z();
  c(3, 4) = c(4, 3) = -rg * h.int_xy_dA_m4;
  c(4, 4) = rg * h.int_x2_dA_m4 + buoyancy * b.z() - weight * g.z();
  c(3, 5) = -buoyancy * b.x() + weight * g.x();
  c(4, 5) = -buoyancy * b.y() + weight * g.y();
  return c;
}

Matrix5d hydrostatic_restoring(const HydrostaticData& h, const MassProperties& m) {
  return drop_surge(hydrostatic_restoring_6dof(h, m));
}

MassProperties mass_from_gyradii(double mass, const Eigen::Vector3d& cog, const Eigen::Vector3d& k, const Eigen::Vector3d& p) {
  MassProperties m;
  m.mass_kg = mass;
  m.cog_m = cog;
  m.inertia_about_cog_kg_m2 = mass * k.cwiseProduct(k).asDiagonal().toDenseMatrix();
  m.inertia_about_cog_kg_m2(0, 1) = m.inertia_about_cog_kg_m2(1, 0) = -p.x();
  m.inertia_about_cog_kg_m2(0, 2) = m.inertia_about_cog_kg_m2(2, 0) = -p.y();
  m.inertia_about_cog_kg_m2(1, 2) = m.inertia_about_cog_kg_m2(2, 1) = -p.z();
  return m;
}

double transverse_metacentric_height(const HydrostaticData& h, double z_g) {
  return (h.int_y2_dA_m4 - h.int_y_dA_m3 * h.int_y_dA_m3 / h.waterplane_area_m2) / h.volume_m3 + h.centre_of_buoyancy_m.z() - z_g;
}

double additional_roll_damping(double fraction_of_critical, double c44, double m44, double a44) {
  if (fraction_of_critical == 0.0) return 0.0;
  if (fraction_of_critical < 0.0) throw std::invalid_argument("additional_roll_damping: fraction < 0");
  if (!(c44 > 0.0) || !(m44 + a44 > 0.0)) throw std::invalid_argument("additional_roll_damping: needs C44 > 0 and M44 + A44 > 0");
  return 2.0 * fraction_of_critical * std::sqrt(c44 * (m44 + a44));
}

Vector5cd MotionResponse::rao() const {
  Vector5cd r = xi;
  for (Mode m : {Mode::Roll, Mode::Pitch, Mode::Yaw}) r(index(m)) /= wave.wave_number_1_m;
  return r;
}

MotionResponse solve_motions(const Matrix5d& mass, const Matrix5d& added_mass, const Matrix5d& damping, const Matrix5d& restoring,
                             const Vector5cd& force, const WaveCondition& wave) {
  const double w = wave.omega_e_rad_s;
  const Matrix5cd s =
      (-w * w) * (mass + added_mass).cast<Complex>() + Complex(0.0, w) * damping.cast<Complex>() + restoring.cast<Complex>();
  const Eigen::FullPivLU<Matrix5cd> lu(s);
  if (!lu.isInvertible()) throw std::runtime_error("solve_motions: singular equations of motion");
  MotionResponse out;
  out.wave = wave;
  out.xi = lu.solve(force);
  return out;
}

Eigen::Vector3cd translation_at_point(const MotionResponse& r, const Eigen::Vector3d& point_m) {
  // Written out: Eigen's cross() conjugates complex operands (it is meant for inner-product
  // spaces), which would silently flip the phase of the rotational part.
  const Complex phi = r[Mode::Roll], theta = r[Mode::Pitch], psi = r[Mode::Yaw];
  const double x = point_m.x(), y = point_m.y(), z = point_m.z();
  return Eigen::Vector3cd(theta * z - psi * y, r[Mode::Sway] + psi * x - phi * z, r[Mode::Heave] + phi * y - theta * x);
}

}  // namespace driftstrip
