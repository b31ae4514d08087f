// SPDX-License-Identifier: GPL-3.0-or-later
#include "solver/motions/frames.h"

#include <cmath>

namespace driftstrip {

Matrix6d rotation_about_z_6dof(double beta_rad) {
  Eigen::Matrix3d r;
  const double c = std::cos(beta_rad), s = std::sin(beta_rad);
  r << c, -s, 0, s, c, 0, 0, 0, 1;
  Matrix6d t = Matrix6d::Zero();
  t.topLeftCorner<3, 3>() = r;
  t.bottomRightCorner<3, 3>() = r;
  return t;
}

Vector5cd travel_to_hull(const Vector5cd& t, double beta, Complex surge) {
  const double c = std::cos(beta), s = std::sin(beta);
  Vector5cd h = t;
  h(index(Mode::Sway)) = s * surge + c * t(index(Mode::Sway));
  h(index(Mode::Roll)) = c * t(index(Mode::Roll)) - s * t(index(Mode::Pitch));
  h(index(Mode::Pitch)) = s * t(index(Mode::Roll)) + c * t(index(Mode::Pitch));
  return h;
}

Matrix6d hull_to_travel_6dof(double beta) { return rotation_about_z_6dof(-beta); }  // R(-beta), same bits

Matrix5d travel_to_hull_matrix(const Matrix5d& a, double beta) {
  Matrix6d a6 = Matrix6d::Zero();
  a6.bottomRightCorner<5, 5>() = a;
  const Matrix6d t = hull_to_travel_6dof(beta);
  return (t.transpose() * a6 * t).bottomRightCorner<5, 5>();
}

MassProperties rotate_mass_about_z(const MassProperties& m, double psi) {
  const Eigen::Matrix3d r = Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  MassProperties o = m;
  o.cog_m = r * m.cog_m;
  o.inertia_about_cog_kg_m2 = r * m.inertia_about_cog_kg_m2 * r.transpose();
  return o;
}

HydrostaticData rotate_hydrostatic_data(const HydrostaticData& h, double psi) {
  const Eigen::Matrix2d r = Eigen::Rotation2Dd(psi).toRotationMatrix();
  HydrostaticData o = h;
  const Eigen::Vector2d m1 = r * Eigen::Vector2d(h.int_x_dA_m3, h.int_y_dA_m3);
  Eigen::Matrix2d m2;
  m2 << h.int_x2_dA_m4, h.int_xy_dA_m4, h.int_xy_dA_m4, h.int_y2_dA_m4;
  m2 = r * m2 * r.transpose();
  o.int_x_dA_m3 = m1.x();
  o.int_y_dA_m3 = m1.y();
  o.int_x2_dA_m4 = m2(0, 0);
  o.int_xy_dA_m4 = m2(0, 1);
  o.int_y2_dA_m4 = m2(1, 1);
  const Eigen::Vector2d b = r * h.centre_of_buoyancy_m.head<2>();
  o.centre_of_buoyancy_m.head<2>() = b;
  return o;
}

}  // namespace driftstrip
