// SPDX-License-Identifier: GPL-3.0-or-later
/// @file motions_test.cpp
/// Mass matrix, restoring matrix, equations of motion.
#include "solver/motions/frames.h"
#include "solver/motions/motions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

namespace driftstrip {
namespace {

/// Relative Frobenius difference. @param[in] a,b matrices
template <class A, class B>
double rel_diff(const A& a, const B& b) {
  return (a - b).norm() / std::max(a.norm(), 1e-300);
}

/// A mass distribution with all products of inertia nonzero and G off every axis.
MassProperties skew_mass() {
  MassProperties m;
  m.mass_kg = 1234.5;
  m.cog_m = Eigen::Vector3d(-0.71, 0.23, -0.37);
  Eigen::Matrix3d i;
  i << 410.0, -12.0, 33.0,  //
      -12.0, 2900.0, -7.5,  //
      33.0, -7.5, 3050.0;
  m.inertia_about_cog_kg_m2 = i;
  return m;
}

/// Rotate mass properties physically by beta about z: r_G -> R r_G, I_G -> R I_G R^T.
MassProperties rotate(const MassProperties& m, double beta) {
  const Eigen::Matrix3d r = rotation_about_z_6dof(beta).topLeftCorner<3, 3>();
  MassProperties o = m;
  o.cog_m = r * m.cog_m;
  o.inertia_about_cog_kg_m2 = r * m.inertia_about_cog_kg_m2 * r.transpose();
  return o;
}

/// Waterplane data of a polygon (x, y vertices, counter-clockwise) by the exact polygon moment
/// formulas, with the other HydrostaticData fields copied from `base`.
HydrostaticData polygon_waterplane(const std::vector<Eigen::Vector2d>& v, HydrostaticData base) {
  double a = 0, sx = 0, sy = 0, ixx = 0, iyy = 0, ixy = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Eigen::Vector2d& p = v[i];
    const Eigen::Vector2d& q = v[(i + 1) % v.size()];
    const double cr = p.x() * q.y() - q.x() * p.y();
    a += cr / 2;
    sx += (p.x() + q.x()) * cr / 6;
    sy += (p.y() + q.y()) * cr / 6;
    ixx += (p.x() * p.x() + p.x() * q.x() + q.x() * q.x()) * cr / 12;  // Int x^2
    iyy += (p.y() * p.y() + p.y() * q.y() + q.y() * q.y()) * cr / 12;  // Int y^2
    ixy += (p.x() * q.y() + 2 * p.x() * p.y() + 2 * q.x() * q.y() + q.x() * p.y()) * cr / 24;
  }
  base.waterplane_area_m2 = a;
  base.int_x_dA_m3 = sx;
  base.int_y_dA_m3 = sy;
  base.int_x2_dA_m4 = ixx;
  base.int_y2_dA_m4 = iyy;
  base.int_xy_dA_m4 = ixy;
  return base;
}

/// An asymmetric waterplane, not centred on the origin.
std::vector<Eigen::Vector2d> skew_waterplane() { return {{-2.0, -0.4}, {1.5, -0.6}, {2.6, 0.1}, {1.2, 0.7}, {-1.8, 0.5}}; }

TEST(MassMatrix, EntriesAboutOrigin) {
  // docs/theory.md §4 entries, extended to y_G and the full tensor (derivation in motions.cpp).
  const MassProperties m = skew_mass();
  const Matrix5d mm = rigid_body_mass_matrix(m);
  const double xg = m.cog_m.x(), yg = m.cog_m.y(), zg = m.cog_m.z(), mass = m.mass_kg;
  const int sw = index(Mode::Sway), hv = index(Mode::Heave), rl = index(Mode::Roll), pt = index(Mode::Pitch),
            yw = index(Mode::Yaw);
  EXPECT_DOUBLE_EQ(mm(sw, sw), mass);
  EXPECT_DOUBLE_EQ(mm(sw, rl), -mass * zg);
  EXPECT_DOUBLE_EQ(mm(sw, yw), mass * xg);
  EXPECT_DOUBLE_EQ(mm(hv, pt), -mass * xg);
  EXPECT_DOUBLE_EQ(mm(hv, rl), mass * yg);
  EXPECT_DOUBLE_EQ(mm(sw, pt), 0.0);
  EXPECT_NEAR(mm(rl, rl), 410.0 + mass * (yg * yg + zg * zg), 1e-9);
  EXPECT_NEAR(mm(pt, pt), 2900.0 + mass * (xg * xg + zg * zg), 1e-9);
  EXPECT_NEAR(mm(yw, yw), 3050.0 + mass * (xg * xg + yg * yg), 1e-9);
  EXPECT_NEAR(mm(rl, yw), 33.0 - mass * xg * zg, 1e-9);  // -I_xz - m x_G z_G (tensor convention)
  EXPECT_NEAR(mm(rl, pt), -12.0 - mass * xg * yg, 1e-9);
  EXPECT_LT(rel_diff(mm, Matrix5d(mm.transpose())), 1e-15);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix5d>(mm).eigenvalues().minCoeff(), 0.0);
}

TEST(MassMatrix, RotatedHullIsRotatedTensor) {
  // docs/theory.md §1: M' = T M T^T, T = blockdiag(R, R), rotation about a point on the z axis.
  const MassProperties m = skew_mass();
  for (double beta : {0.1, -0.35, 1.2, 3.0}) {
    const Matrix6d t = rotation_about_z_6dof(beta);
    const Matrix6d expected = t * rigid_body_mass_matrix_6dof(m) * t.transpose();
    const Matrix6d got = rigid_body_mass_matrix_6dof(rotate(m, beta));
    EXPECT_LT(rel_diff(got, expected), 1e-12) << "beta " << beta;
    EXPECT_LT(rel_diff(rigid_body_mass_matrix(rotate(m, beta)), Matrix5d(expected.bottomRightCorner<5, 5>())), 1e-12);
  }
}

TEST(Restoring, UprightSymmetricHullGivesGM) {
  // docs/theory.md §4: C33 = rho g A_w, C35 = -rho g A_w x_F, C44 = rho g V GM_T, C55 = rho g V GM_L.
  HydrostaticData h;
  h.rho_kg_m3 = 1000;
  h.g_m_s2 = 9.81;
  h.waterplane_area_m2 = 0.6;
  h.int_x_dA_m3 = 0.6 * -0.05;
  h.int_x2_dA_m4 = 0.27;
  h.int_y2_dA_m4 = 0.0031;
  h.volume_m3 = 0.075;
  h.centre_of_buoyancy_m = Eigen::Vector3d(-0.05, 0, -0.07);
  MassProperties m;
  m.mass_kg = 75;
  m.cog_m = Eigen::Vector3d(-0.05, 0, -0.02);
  const Matrix5d c = hydrostatic_restoring(h, m);
  const double gm_t = 0.0031 / 0.075 + (-0.07) - (-0.02);
  const double gm_l_about_o = 0.27 / 0.075 + (-0.07) - (-0.02);
  EXPECT_NEAR(c(index(Mode::Heave), index(Mode::Heave)), 1000 * 9.81 * 0.6, 1e-9);
  EXPECT_NEAR(c(index(Mode::Heave), index(Mode::Pitch)), -1000 * 9.81 * 0.6 * -0.05, 1e-9);
  EXPECT_NEAR(c(index(Mode::Roll), index(Mode::Roll)), 1000 * 9.81 * 0.075 * gm_t, 1e-9);
  EXPECT_NEAR(c(index(Mode::Pitch), index(Mode::Pitch)), 1000 * 9.81 * 0.075 * gm_l_about_o, 1e-9);
  EXPECT_NEAR(c(index(Mode::Roll), index(Mode::Yaw)), 0.0, 1e-12);  // equilibrium: x_G = x_B, m = rho V
  EXPECT_NEAR(c(index(Mode::Heave), index(Mode::Roll)), 0.0, 1e-12);
  EXPECT_EQ(c.row(index(Mode::Sway)).norm(), 0.0);
}

TEST(Restoring, RotatedHullIsRotatedTensor) {
  // docs/theory.md §1: C' = T C T^T. The waterplane moments are recomputed from the rotated polygon
  // (not rotated as tensors), so the test checks the C45/C34 terms against geometry.
  HydrostaticData base;
  base.rho_kg_m3 = 1025;
  base.g_m_s2 = 9.81;
  base.volume_m3 = 1.9;
  base.centre_of_buoyancy_m = Eigen::Vector3d(0.12, -0.03, -0.21);
  for (bool equilibrium : {true, false}) {
    MassProperties m = skew_mass();
    if (equilibrium) {
      m.mass_kg = base.rho_kg_m3 * base.volume_m3;
      m.cog_m = Eigen::Vector3d(0.12, -0.03, 0.15);
    }
    for (double beta : {0.05, -0.4, 1.0, 2.5}) {
      const Eigen::Matrix3d r = rotation_about_z_6dof(beta).topLeftCorner<3, 3>();
      std::vector<Eigen::Vector2d> wp = skew_waterplane();
      for (auto& p : wp) p = r.topLeftCorner<2, 2>() * p;
      HydrostaticData rotated = polygon_waterplane(wp, base);
      rotated.centre_of_buoyancy_m = r * base.centre_of_buoyancy_m;
      const Matrix6d t = rotation_about_z_6dof(beta);
      const Matrix6d expected = t * hydrostatic_restoring_6dof(polygon_waterplane(skew_waterplane(), base), m) * t.transpose();
      const Matrix6d got = hydrostatic_restoring_6dof(rotated, rotate(m, beta));
      EXPECT_LT(rel_diff(got, expected), 1e-12) << "beta " << beta << " equilibrium " << equilibrium;
      EXPECT_GT(std::abs(got(3, 4)), 1e-3 * got.norm());  // C45 nonzero
      EXPECT_GT(std::abs(got(2, 3)), 1e-3 * got.norm());  // C34 nonzero
      EXPECT_LT(rel_diff(hydrostatic_restoring(rotated, rotate(m, beta)), Matrix5d(expected.bottomRightCorner<5, 5>())), 1e-12);
    }
  }
}

TEST(EquationsOfMotion, StaticLimitAndPhaseAtResonance) {
  // docs/validation.md §4 item 12: omega -> 0 gives C xi = F. Single-DOF check of the e^{+i w t} sign:
  // at resonance xi = F / (i w B), i.e. the response lags the force by 90 deg.
  Matrix5d m = Eigen::Matrix<double, 5, 1>(10.0, 10.0, 20.0, 30.0, 40.0).asDiagonal();
  Matrix5d c = Eigen::Matrix<double, 5, 1>(1.0, 50.0, 50.0, 50.0, 50.0).asDiagonal();
  Matrix5d a = Matrix5d::Zero(), b = Matrix5d::Zero();
  b(1, 1) = 2.0;
  Vector5cd f;
  f << 1.0, Complex(0.3, 0.2), 0.5, -0.1, 0.2;
  WaveCondition w;
  w.omega_e_rad_s = 1e-9;  // residual of C xi = F is O(w B xi) = O(1e-9)
  w.wave_number_1_m = 1.0;
  const MotionResponse st = solve_motions(m, a, b, c, f, w);
  EXPECT_LT((c.cast<Complex>() * st.xi - f).norm(), 1e-8 * f.norm());
  w.omega_e_rad_s = std::sqrt(50.0 / 10.0);
  const MotionResponse res = solve_motions(m, a, b, c, f, w);
  const Complex expected = f(1) / (Complex(0, 1) * w.omega_e_rad_s * 2.0);
  EXPECT_LT(std::abs(res.xi(1) - expected), 1e-12);
  EXPECT_NEAR(std::arg(res.xi(1) / f(1)), -M_PI / 2, 1e-12);
}

/// A floating body for the roll tests: mass rho vol with G at (0, 0, zg) and roll radius kxx, B at
/// z = -0.3, waterplane 4 m^2 with int x^2 dA = 8 m^4 and int y^2 dA = int_y2.
std::pair<MassProperties, HydrostaticData> roll_test_body(double rho, double g, double vol, double kxx, double zg, double int_y2) {
  MassProperties mp;
  mp.mass_kg = rho * vol;
  mp.cog_m = Eigen::Vector3d(0, 0, zg);
  mp.inertia_about_cog_kg_m2 = Eigen::Vector3d(mp.mass_kg * kxx * kxx, 5e3, 5e3).asDiagonal();
  HydrostaticData h;
  h.rho_kg_m3 = rho;
  h.g_m_s2 = g;
  h.waterplane_area_m2 = 4.0;
  h.int_x2_dA_m4 = 8.0;
  h.int_y2_dA_m4 = int_y2;
  h.volume_m3 = vol;
  h.centre_of_buoyancy_m = Eigen::Vector3d(0, 0, -0.3);
  return {mp, h};
}

TEST(EquationsOfMotion, RollNaturalPeriodClosedForm) {
  // T = 2 pi sqrt((m kxx^2 + A44)/(rho g V GM)): G on the waterline-origin vertical (z_G = 0) so
  // that M24 = 0, A44 given, no sway-roll added-mass coupling. The peak of |roll| for a unit roll
  // moment with 1e-4 of critical damping (peak at w_n sqrt(1 - 2 zeta^2)) must sit at 2 pi / T.
  const double rho = 1025, g = 9.81, vol = 2.0, gm = 0.35, kxx = 0.6, a44 = 90.0;
  // BM = gm + 0.3 so that GM = KB + BM - KG = gm
  const auto [mp, h] = roll_test_body(rho, g, vol, kxx, 0.0, vol * (gm + 0.3));
  const Matrix5d mm = rigid_body_mass_matrix(mp), cc = hydrostatic_restoring(h, mp);
  ASSERT_NEAR(cc(2, 2), rho * g * vol * gm, 1e-9);
  Matrix5d aa = Matrix5d::Zero();
  aa(2, 2) = a44;
  const double t_closed = 2 * M_PI * std::sqrt((mp.mass_kg * kxx * kxx + a44) / (rho * g * vol * gm));
  Vector5cd f = Vector5cd::Zero();
  f(2) = 1.0;
  Matrix5d bb = Matrix5d::Zero();
  bb(2, 2) = additional_roll_damping(1e-4, cc(2, 2), mm(2, 2), a44);
  auto roll_amp = [&](double w) {
    WaveCondition wc;
    wc.omega_e_rad_s = w;
    wc.wave_number_1_m = 1;
    return std::abs(solve_motions(mm, aa, bb, cc, f, wc).xi(2));
  };
  // golden-section search for the peak around the closed-form frequency
  double lo = 0.8 * 2 * M_PI / t_closed, hi = 1.2 * 2 * M_PI / t_closed;
  const double gr = (std::sqrt(5.0) - 1) / 2;
  for (int it = 0; it < 200; ++it) {
    const double m1 = hi - gr * (hi - lo), m2 = lo + gr * (hi - lo);
    if (roll_amp(m1) > roll_amp(m2)) {
      hi = m2;
    } else {
      lo = m1;
    }
  }
  const double w_peak = 0.5 * (lo + hi);
  EXPECT_NEAR(2 * M_PI / w_peak, t_closed, 1e-7 * t_closed);
  // B44_add = 2 zeta sqrt(C44 (M44 + A44)): at w_n the roll is |F| / (w_n B44_add)
  const double b44 = additional_roll_damping(1e-4, cc(2, 2), mm(2, 2), a44);
  EXPECT_NEAR(roll_amp(2 * M_PI / t_closed), 1.0 / (2 * M_PI / t_closed * b44), 1e-9 * roll_amp(2 * M_PI / t_closed));
}

TEST(EquationsOfMotion, RollNaturalPeriodWithOffsetCog) {
  // With z_G != 0 the roll about the origin couples with sway through M24 = -m z_G; the free
  // (sway + roll) oscillation then has w^2 = C44 / (M44 - M24^2/M22) = C44 / (m kxx^2): the same
  // closed form, because the ship rolls about G when sway is free.
  const double rho = 1025, g = 9.81, vol = 2.0, kxx = 0.6, zg = 0.25;
  const auto [mp, h] = roll_test_body(rho, g, vol, kxx, zg, 1.6);
  const Matrix5d mm = rigid_body_mass_matrix(mp), cc = hydrostatic_restoring(h, mp);
  const double gm = 1.6 / vol - 0.3 - zg;
  const double wn = std::sqrt(rho * g * vol * gm / (mp.mass_kg * kxx * kxx));
  // the system matrix is singular at w_n without damping
  const Matrix5d s = -wn * wn * mm + cc;
  Eigen::Matrix2d sub;
  sub << s(0, 0), s(0, 2), s(2, 0), s(2, 2);
  EXPECT_NEAR(sub.determinant() / (std::abs(s(0, 0)) * std::abs(cc(2, 2))), 0.0, 1e-12);
}

TEST(MotionResponse, TranslationAtPointAndRao) {
  MotionResponse r;
  r.wave.wave_number_1_m = 0.5;
  r.xi << Complex(1, 2), Complex(3, -1), Complex(0.2, 0.1), Complex(-0.4, 0.3), Complex(0.05, -0.02);
  const Eigen::Vector3d p(2.0, -1.0, 0.5);
  const Eigen::Vector3cd t = translation_at_point(r, p);
  // xi_t + xi_r x r: surge = th z - psi y, sway = xi2 + psi x - phi z, heave = xi3 + phi y - th x
  EXPECT_LT(std::abs(t(0) - (r.xi(3) * 0.5 - r.xi(4) * -1.0)), 1e-15);
  EXPECT_LT(std::abs(t(1) - (r.xi(0) + r.xi(4) * 2.0 - r.xi(2) * 0.5)), 1e-15);
  EXPECT_LT(std::abs(t(2) - (r.xi(1) + r.xi(2) * -1.0 - r.xi(3) * 2.0)), 1e-15);
  const Vector5cd rao = r.rao();
  EXPECT_EQ(rao(0), r.xi(0));
  EXPECT_EQ(rao(1), r.xi(1));
  EXPECT_LT(std::abs(rao(3) - r.xi(3) / 0.5), 1e-15);
}

}  // namespace
}  // namespace driftstrip
