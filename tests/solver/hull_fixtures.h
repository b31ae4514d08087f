// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file hull_fixtures.h
/// Analytic hulls and sections for the strip tests (test-only code).
#include "solver/strip/strip.h"

#include <cmath>
#include <random>
#include <vector>

namespace driftstrip::test {

/// Mirror a starboard half contour (starboard waterline -> keel, keel on y = 0) to a full contour
/// whose port half is the exact mirror image (so symmetric hulls stay symmetric to the last bit).
/// @param[in] half points from the starboard waterline down to the keel point (y = 0)
inline SectionGeometry mirror_half(const std::vector<Eigen::Vector2d>& half) {
  SectionContour c;
  c.points = half;
  for (int i = static_cast<int>(half.size()) - 2; i >= 0; --i)
    c.points.emplace_back(-half[static_cast<std::size_t>(i)].x(), half[static_cast<std::size_t>(i)].y());
  SectionGeometry g;
  g.pieces.push_back(c);
  return g;
}

/// Wigley-type section: half breadth y = (B/2)(1 - zeta^2)(1 - xi^2)(1 + c xi^2), zeta = -z/d,
/// xi = 2x/L (Journee 1992, TU Delft report 909: c = 0.2 for models III/IV; c = 0 classic).
/// Points cluster toward the waterline and the keel (cosine spacing in zeta).
/// @param[in] x_m station @param[in] length_m L @param[in] beam_m B @param[in] draft_m d
/// @param[in] c coefficient of (1 + c xi^2) @param[in] panels total panels (even)
/// @return empty geometry at the ends (zero beam)
inline SectionGeometry wigley_section(double x_m, double length_m, double beam_m, double draft_m, double c, int panels) {
  const double xi = 2.0 * x_m / length_m;
  const double fx = (1.0 - xi * xi) * (1.0 + c * xi * xi);
  if (fx <= 1e-12) return {};
  const int n = panels / 2;
  std::vector<Eigen::Vector2d> half;
  for (int i = 0; i <= n; ++i) {
    const double zeta = 0.5 * (1.0 - std::cos(M_PI * i / n));
    const double y = (i == n) ? 0.0 : -0.5 * beam_m * (1.0 - zeta * zeta) * fx;
    half.emplace_back(y, -draft_m * zeta);
  }
  return mirror_half(half);
}

/// StripStation positions x_i = (L/2)(2i - (n-1))/(n-1): exactly antisymmetric about midship.
/// @param[in] length_m L @param[in] n number of stations (>= 2)
inline std::vector<double> symmetric_stations(double length_m, int n) {
  std::vector<double> x;
  for (int i = 0; i < n; ++i) x.push_back(0.5 * length_m * (2.0 * i - (n - 1)) / (n - 1));
  return x;
}

/// Wigley hull stations (ends empty). @param[in] n stations @param[in] panels panels per section
inline std::vector<StripStation> wigley_hull(double length_m, double beam_m, double draft_m, double c, int n, int panels) {
  std::vector<StripStation> st;
  for (double x : symmetric_stations(length_m, n)) st.push_back({x, wigley_section(x, length_m, beam_m, draft_m, c, panels)});
  return st;
}

/// Semicircle of radius R, n panels with uniform angular spacing (no cosine clustering), starboard -> keel -> port, the
/// waterline ends on z = 0 exactly, the points from the angles (semicircle_section below mirrors a half instead).
inline SectionGeometry uniform_semicircle(double R, int n) {
  SectionContour c;
  for (int i = 0; i <= n; ++i) {
    const double th = M_PI + M_PI * i / n;
    c.points.emplace_back(R * std::cos(th), (i == 0 || i == n) ? 0.0 : R * std::sin(th));
  }
  return {{c}};
}

/// Rectangle B x T, uniform panels: `per_side` on each side, 2*per_side on the bottom.
inline SectionGeometry box_section(double beam_m, double draft_m, int per_side) {
  std::vector<Eigen::Vector2d> half;
  for (int i = 0; i <= per_side; ++i) half.emplace_back(-0.5 * beam_m, -draft_m * i / per_side);
  for (int i = 1; i <= per_side; ++i) half.emplace_back(-0.5 * beam_m * (1.0 - double(i) / per_side), -draft_m);
  half.back().x() = 0.0;
  return mirror_half(half);
}

/// Semicircle of radius R with `panels` equal panels.
inline SectionGeometry semicircle_section(double radius_m, int panels) {
  const int n = panels / 2;
  std::vector<Eigen::Vector2d> half;
  for (int i = 0; i <= n; ++i) {
    const double th = M_PI * (1.0 + 0.5 * double(i) / n);  // pi .. 3pi/2
    half.emplace_back(i == n ? 0.0 : radius_m * std::cos(th), i == 0 ? 0.0 : radius_m * std::sin(th));
  }
  return mirror_half(half);
}

/// Asymmetric trapezoid (docs/validation.md §3 shape, scaled): (-s,0) -> (-0.4 s,-s) -> (s,-s) -> (s,0),
/// `per_edge` panels per edge.
inline SectionGeometry trapezoid_section(double s, int per_edge) {
  const std::vector<Eigen::Vector2d> corners{{-s, 0.0}, {-0.4 * s, -s}, {s, -s}, {s, 0.0}};
  SectionContour c;
  for (std::size_t e = 0; e + 1 < corners.size(); ++e)
    for (int i = 0; i < per_edge; ++i) c.points.push_back(corners[e] + (corners[e + 1] - corners[e]) * (double(i) / per_edge));
  c.points.push_back(corners.back());
  SectionGeometry g;
  g.pieces.push_back(c);
  return g;
}

/// Mirror a section port <-> starboard (y -> -y, order reversed so it still runs starboard -> port).
inline SectionGeometry mirrored(const SectionGeometry& g) {
  SectionGeometry m;
  for (const auto& p : g.pieces) {
    SectionContour c;
    for (auto it = p.points.rbegin(); it != p.points.rend(); ++it) c.points.emplace_back(-it->x(), it->y());
    m.pieces.push_back(c);
  }
  return m;
}

/// Fake radiation solution for bookkeeping tests: panels of the geometry, exact normals, the given
/// 3x3 coefficient matrices and random potentials consistent with them for rho = 1025.
inline RadiationSolution fake_solution(const SectionGeometry& g, double omega, const Eigen::Matrix3d& a, const Eigen::Matrix3d& b,
                                       std::mt19937& rng, const Eigen::Vector2d& roll_axis = Eigen::Vector2d::Zero()) {
  RadiationSolution s{};
  s.omega_rad_s = omega;
  s.wave_number_1_m = omega * omega / 9.81;
  for (const auto& piece : g.pieces)
    for (std::size_t i = 0; i + 1 < piece.points.size(); ++i) {
      Panel p;
      p.start = piece.points[i];
      p.end = piece.points[i + 1];
      p.midpoint = 0.5 * (p.start + p.end);
      p.length = (p.end - p.start).norm();
      const Eigen::Vector2d d = (p.end - p.start) / p.length;
      p.normal = Eigen::Vector2d(d.y(), -d.x());
      s.panels.push_back(p);
    }
  const Eigen::Index n = static_cast<Eigen::Index>(s.panels.size());
  s.potential.resize(n, 3);
  s.normal_velocity.resize(n, 3);
  Eigen::Matrix3d gram = Eigen::Matrix3d::Zero();  // Int n_c n_k dl
  for (Eigen::Index i = 0; i < n; ++i) {
    const Panel& p = s.panels[static_cast<std::size_t>(i)];
    s.normal_velocity(i, 0) = p.normal.x();
    s.normal_velocity(i, 1) = p.normal.y();
    s.normal_velocity(i, 2) = (p.midpoint.x() - roll_axis.x()) * p.normal.y() - (p.midpoint.y() - roll_axis.y()) * p.normal.x();
    gram += s.normal_velocity.row(i).transpose() * s.normal_velocity.row(i) * p.length;
  }
  // Potentials psi_j = sum_c alpha_jc n_c (plus a random part orthogonal to n) that reproduce
  // a, b exactly: -rho w^2 Int n_k psi_j dl = w^2 a_kj - i w b_kj (strip.cpp derivation (4)).
  if (n > 0) {
    const double rho = 1025.0;
    const Eigen::Matrix3cd t = (omega * omega) * a.cast<Complex>() - Complex(0, omega) * b.cast<Complex>();
    const Eigen::Matrix3cd integral_target = -t / (rho * omega * omega);                            // (k, j): Int n_k psi_j
    const Eigen::Matrix3cd alpha = (gram.inverse().cast<Complex>() * integral_target).transpose();  // (j, c)
    std::normal_distribution<double> nd;
    Eigen::MatrixXcd noise(n, 3);
    for (Eigen::Index i = 0; i < n; ++i)
      for (int j = 0; j < 3; ++j) noise(i, j) = Complex(nd(rng), nd(rng));
    // remove the part of the noise that is not orthogonal to the normals (length-weighted)
    Eigen::VectorXd len(n);
    for (Eigen::Index i = 0; i < n; ++i) len(i) = s.panels[static_cast<std::size_t>(i)].length;
    const Eigen::MatrixXd nv = s.normal_velocity;
    const Eigen::MatrixXcd proj = (nv.transpose() * len.asDiagonal() * noise);  // 3 x 3
    noise -= nv.cast<Complex>() * (gram.inverse().cast<Complex>() * proj);
    s.potential = nv.cast<Complex>() * alpha.transpose() + noise;
  }
  s.added_mass = a;
  s.damping = b;
  s.kochin_plus.setZero();
  s.kochin_minus.setZero();
  s.wave_amplitude_plus.setZero();
  s.wave_amplitude_minus.setZero();
  return s;
}

/// Random symmetric 3x3 matrix (or general when `symmetric` is false).
inline Eigen::Matrix3d random_matrix(std::mt19937& rng, bool symmetric) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = u(rng);
  if (symmetric) m = (0.5 * (m + m.transpose())).eval();
  return m;
}

}  // namespace driftstrip::test
