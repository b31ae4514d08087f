// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of solver/section/cross_flow_section: the still-water limit against section_bem, the mirror symmetry
// A_jk(-W) = s_j s_k A_jk(W) with s = (-1, +1, -1), the couplings first order in tau allows, and the action identity
// of Green's theorem (the body's term against the radiated waves' flux) that checks the source, the panel system and
// the far field together.
#include "solver/section/cross_flow_section.h"
#include "solver/section/section_panels.h"

#include "tests/solver/hull_fixtures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace driftstrip {
namespace {

using cd = std::complex<double>;
using Eigen::Vector2d;
constexpr double kPi = 3.14159265358979323846;

SectionGeometry semicircle(double R, int n) { return test::uniform_semicircle(R, n); }

/// A ship-like section: half beam b, draught T, bilge radius r, n panels per straight part and per bilge; optionally
/// tilted (asymmetric) by moving the port waterline point out by `flare`.
SectionGeometry ship_section(double b, double T, double r, int n, double flare = 0.0) {
  // starboard half from the waterline down the side, round the bilge, along the bottom to the keel
  std::vector<Vector2d> half;
  for (int i = 0; i < n; ++i) half.emplace_back(-b, -(T - r) * i / n);
  for (int i = 0; i < n; ++i) {
    const double th = 0.5 * kPi * i / n;
    half.emplace_back(-(b - r + r * std::cos(th)), -(T - r) - r * std::sin(th));
  }
  for (int i = 0; i < n; ++i) half.emplace_back(-(b - r) * (1.0 - double(i) / n), -T);
  SectionContour c;
  c.points = half;
  c.points.emplace_back(0.0, -T);
  for (auto it = half.rbegin(); it != half.rend(); ++it) c.points.emplace_back(-it->x(), it->y());
  c.points.back().x() += flare;
  return {{c}};
}

/// A circle of radius R submerged to depth d of its centre, n panels (a closed piece).
SectionGeometry submerged_circle(double R, double d, int n) {
  SectionContour c;
  c.submerged = true;
  for (int i = 0; i < n; ++i) {
    const double th = -0.5 * kPi + 2.0 * kPi * i / n;
    c.points.emplace_back(R * std::cos(th), -d + R * std::sin(th));
  }
  return {{c}};
}

double max_abs(const Eigen::Matrix3d& m) { return m.cwiseAbs().maxCoeff(); }

TEST(CrossFlowSection, StillWaterIsTheDeepWaterProblem) {
  // without the interior points the same panel system as section_bem's, with another Green function code: to 1e-9
  BemOptions o;
  o.roll_axis_m = Vector2d(0.0, -1.0);
  o.remove_irregular_frequencies = false;
  for (const SectionGeometry& g : {semicircle(1.0, 40), ship_section(1.2, 1.0, 0.3, 8, 0.3)})
    for (double omega : {0.8, 2.0, 3.5}) {
      const CrossFlowRadiation c = solve_cross_flow_radiation(g, omega, 0.0, o);
      const RadiationSolution s = solve_radiation(g, omega, o);
      EXPECT_LT(max_abs(c.added_mass - s.added_mass), 1e-9 * max_abs(s.added_mass)) << "omega " << omega;
      EXPECT_LT(max_abs(c.damping - s.damping), 1e-9 * max_abs(s.damping)) << "omega " << omega;
    }
  // with them: section_bem's on z = 0, these 2 % of the beam below (cross_flow_section.cpp); away from an irregular
  // frequency the least-squares solutions differ by the panels' accuracy (measured 1.4e-4 / 1.5e-4 / 3.2e-4 in a and
  // 1.4e-5 / 1.8e-4 / 1.2e-3 in b at these three frequencies, 48 panels)
  o.remove_irregular_frequencies = true;
  for (double omega : {0.8, 2.0, 3.5}) {
    const SectionGeometry g = ship_section(1.2, 1.0, 0.3, 8, 0.3);
    const CrossFlowRadiation c = solve_cross_flow_radiation(g, omega, 0.0, o);
    const RadiationSolution s = solve_radiation(g, omega, o);
    EXPECT_LT(max_abs(c.added_mass - s.added_mass), 2e-3 * max_abs(s.added_mass)) << "omega " << omega;
    EXPECT_LT(max_abs(c.damping - s.damping), 2e-3 * max_abs(s.damping)) << "omega " << omega;
  }
}

TEST(CrossFlowSection, TucksFormGivesTheRollTheStreamsHeaveLikeDamping) {
  // the roll's m-term W n_z drives a heave-like flow (W / omega) n_z per unit roll velocity, whose moment in Tuck's form
  // of the convective pressure is (W / omega)^2 of the heave damping to leading order: on a rectangle (B 20 m, T 8 m,
  // roll about the waterline centre) the increase of b44 over still water is 1.06 (W / omega)^2 b33 (the rest is of
  // the same order in W: W (a43 - a34) of the section in the stream), at W 0.8 and 0.2 m/s; integrated directly the
  // Neumann-Kelvin pressure gives no such increase (b44 even falls)
  BemOptions o;
  SectionPiece box;
  box.points = {{-10.0, 0.0}, {-10.0, -8.0}, {10.0, -8.0}, {10.0, 0.0}};
  SectionGeometry rect;
  rect.pieces.push_back(panel_contour(box, 60, 30.0));  // as driftstrip section --rectangle 20 8
  const double omega = 0.4;
  const CrossFlowRadiation still = solve_cross_flow_radiation(rect, omega, 0.0, o);
  for (double W : {0.8, 0.2}) {
    const double expected = (W / omega) * (W / omega) * still.damping(1, 1);
    const CrossFlowRadiation t = solve_cross_flow_radiation(rect, omega, W, o, {}, ConvectivePressure::Tuck);
    const CrossFlowRadiation d = solve_cross_flow_radiation(rect, omega, W, o, {}, ConvectivePressure::Direct);
    EXPECT_NEAR((t.damping(2, 2) - still.damping(2, 2)) / expected, 1.0, 0.1) << "W " << W;
    EXPECT_LT(d.damping(2, 2) - still.damping(2, 2), 0.0) << "W " << W;
  }
}

TEST(CrossFlowSection, MirrorSymmetryReversesTheStream) {
  // a port/starboard symmetric section in -W is the mirror image of the one in W: A_jk(-W) = s_j s_k A_jk(W)
  BemOptions o;
  o.roll_axis_m = Vector2d(0.0, -0.4);
  const SectionGeometry g = ship_section(1.2, 1.0, 0.3, 8);
  const Eigen::Vector3d s(-1.0, 1.0, -1.0);
  const Eigen::Matrix3d sign = s * s.transpose();
  for (double W : {0.4, 1.5})
    for (double omega : {1.0, 2.6}) {
      const CrossFlowRadiation f = solve_cross_flow_radiation(g, omega, W, o), r = solve_cross_flow_radiation(g, omega, -W, o);
      EXPECT_LT(max_abs(r.added_mass - sign.cwiseProduct(f.added_mass)), 1e-9 * max_abs(f.added_mass)) << "W " << W;
      EXPECT_LT(max_abs(r.damping - sign.cwiseProduct(f.damping)), 1e-9 * max_abs(f.damping)) << "W " << W;
      // and the stream does couple the modes a symmetric section keeps apart in still water
      EXPECT_GT(std::abs(f.added_mass(0, 1)), 1e-3 * max_abs(f.added_mass)) << "sway-heave coupling";
    }
}

TEST(CrossFlowSection, SmallStreamExpandsInTau) {
  // symmetric section: the odd-even pairs (sway-heave, heave-roll) are zero in still water and odd in W (the mirror
  // test), so they start linearly; the even pairs are even in W and move by O(W^2). Checked by doubling W at
  // tau = 2e-4 and 4e-4, and the limit W -> 0 is the still-water problem.
  BemOptions o;
  o.roll_axis_m = Vector2d(0.0, -0.4);
  for (int n : {8, 32}) {
    const SectionGeometry g = ship_section(1.2, 1.0, 0.3, n);
    const double omega = 2.0;
    const CrossFlowRadiation z = solve_cross_flow_radiation(g, omega, 0.0, o);
    const CrossFlowRadiation a = solve_cross_flow_radiation(g, omega, 1e-3, o), b = solve_cross_flow_radiation(g, omega, 2e-3, o);
    for (auto [i, j] : {std::pair{0, 1}, {1, 0}, {1, 2}, {2, 1}}) {
      EXPECT_LT(std::abs(z.added_mass(i, j)), 1e-9 * max_abs(z.added_mass));
      EXPECT_NEAR(b.added_mass(i, j) / a.added_mass(i, j), 2.0, 0.02) << i << j << " panels/part " << n;
      EXPECT_NEAR(b.damping(i, j) / a.damping(i, j), 2.0, 0.02) << i << j << " panels/part " << n;
    }
    for (auto [i, j] : {std::pair{0, 0}, {1, 1}, {2, 2}, {0, 2}}) {
      const double da = a.added_mass(i, j) - z.added_mass(i, j), db = b.added_mass(i, j) - z.added_mass(i, j);
      EXPECT_NEAR(db / da, 4.0, 0.08) << i << j << " panels/part " << n;
      EXPECT_LT(std::abs(da), 1e-5 * max_abs(z.added_mass)) << i << j;
    }
  }
}

TEST(CrossFlowSection, DiffractionInStillWaterIsSectionBems) {
  // beam seas (k = omega^2 / g, sin chi = +-1), no interior points: the same panel system as section_bem's diffraction,
  // whose force is i omega rho D_b (API convention)
  BemOptions o;
  o.remove_irregular_frequencies = false;
  const SectionGeometry g = ship_section(1.2, 1.0, 0.3, 8, 0.3);
  for (double omega : {0.9, 2.2})
    for (int dir : {+1, -1}) {
      const CrossFlowRadiation c = solve_cross_flow_radiation(g, omega, 0.0, o, {{omega * omega / o.g_m_s2, double(dir), omega}});
      const SectionExcitation e = solve_beam_diffraction(g, omega, dir, o);
      const Eigen::Vector3cd force = cd(0.0, omega * o.rho_kg_m3) * c.diffraction.front();
      EXPECT_LT((force - e.diffraction).norm(), 1e-9 * e.diffraction.norm()) << "omega " << omega << " dir " << dir;
    }
}

TEST(CrossFlowSection, DiffractionInAStreamMirrors) {
  // the symmetric section in the stream W and the wave at sin chi is the mirror image of the one in -W at -sin chi: the
  // sway and roll integrals change sign, heave's does not, both for phi_7 and for its convective pressure
  BemOptions o;
  o.roll_axis_m = Vector2d(0.0, -0.4);
  const SectionGeometry g = ship_section(1.2, 1.0, 0.3, 8);
  const double omega_e = 1.7, omega0 = 1.3, k = omega0 * omega0 / o.g_m_s2;
  for (ConvectivePressure form : {ConvectivePressure::Tuck, ConvectivePressure::Direct})
  for (double W : {0.4, 1.3}) {
    const CrossFlowRadiation f = solve_cross_flow_radiation(g, omega_e, W, o, {{k, 0.6, omega0}}, form);
    const CrossFlowRadiation r = solve_cross_flow_radiation(g, omega_e, -W, o, {{k, -0.6, omega0}}, form);
    const Eigen::Vector3cd s(-1.0, 1.0, -1.0);
    EXPECT_LT((r.diffraction.front() - s.cwiseProduct(f.diffraction.front())).norm(), 1e-9 * f.diffraction.front().norm());
    EXPECT_LT((r.convective_diffraction.front() - s.cwiseProduct(f.convective_diffraction.front())).norm(),
              1e-9 * f.convective_diffraction.front().norm());
    EXPECT_GT(f.convective_diffraction.front().norm(), 1e-3 * f.diffraction.front().norm()) << "the stream's pressure counts";
  }
}

TEST(CrossFlowSection, DirectDiffractionTendsToHaskindsForm) {
  // an oblique wave (k != omega_e^2 / g, as in a strip): STF's Haskind form D_b = -omega_0 int psi_b (i n_z + n_y sin chi)
  // e^{k z - i k y sin chi} ds and the direct solve agree as the panels are refined (the same continuous problem);
  // measured 4.9e-4 / 1.4e-4 / 3.6e-5 of |D| at 24 / 48 / 96 panels (second order)
  BemOptions o;
  const double omega_e = 1.6, omega0 = 1.2, k = omega0 * omega0 / o.g_m_s2, sc = std::sin(2.4);
  double previous = 0.0;
  for (int n : {4, 8, 16}) {
    const SectionGeometry g = ship_section(1.2, 1.0, 0.3, n);
    const CrossFlowRadiation c = solve_cross_flow_radiation(g, omega_e, 0.0, o, {{k, sc, omega0}});
    Eigen::Vector3cd haskind = Eigen::Vector3cd::Zero();
    for (std::size_t p = 0; p < c.panels.size(); ++p) {
      const Panel& pn = c.panels[p];
      const cd e = std::exp(cd(k * pn.midpoint.y(), -k * sc * pn.midpoint.x()));
      for (int b = 0; b < 3; ++b)
        haskind(b) += -omega0 * c.potential(static_cast<Eigen::Index>(p), b) * cd(sc * pn.normal.x(), pn.normal.y()) * e * pn.length;
    }
    const double rel = (haskind - c.diffraction.front()).norm() / haskind.norm();
    std::printf("[ measured ] %zu panels: direct against Haskind %.2e\n", c.panels.size(), rel);
    if (previous > 0.0) {
      EXPECT_LT(rel, 0.5 * previous);
    }
    EXPECT_LT(rel, 1e-2);
    previous = rel;
  }
}

/// Green's theorem for phi and its conjugate (internal convention): int_S (phi* V_n - phi V_n*) ds equals the flux of
/// the radiated waves, i sum towards |C|^2 (side + 2 W sigma / g), plus the waterline terms -J(y_s)/g + J(y_p)/g,
/// J = -2 i omega W |phi|^2 + W^2 (phi* phi_y - phi phi_y*). Returns |lhs - rhs| / |lhs|.
double action_identity_residual(const CrossFlowRadiation& r, int mode, const BemOptions& o) {
  const double omega = r.omega_rad_s, W = r.cross_flow_m_s, g = o.g_m_s2;
  cd lhs = 0.0;
  for (std::size_t p = 0; p < r.panels.size(); ++p) {
    const Panel& pn = r.panels[p];
    const double vn = mode == 0 ? pn.normal.x() : pn.normal.y();
    const cd phi = std::conj(r.potential(static_cast<Eigen::Index>(p), mode));  // internal
    lhs += (std::conj(phi) * vn - phi * vn) * pn.length;
  }
  cd rhs = 0.0;
  for (std::size_t n = 0; n < r.waves.size(); ++n) {
    const StreamWave& w = r.waves[n];
    const double sigma = omega - W * w.side * w.k_1_m;
    rhs += cd(0.0, w.towards * std::norm(r.wave_potential(static_cast<Eigen::Index>(n), mode)) * (w.side + 2.0 * W * sigma / g));
  }
  for (Eigen::Index c = 0; c < r.corner_potential.rows(); ++c) {
    const cd phi = std::conj(r.corner_potential(c, mode)), dphi = std::conj(r.corner_slope(c, mode));
    const cd J = -2.0 * cd(0.0, omega * W) * std::norm(phi) + W * W * (std::conj(phi) * dphi - phi * std::conj(dphi));
    rhs += (c % 2 == 0 ? -1.0 : 1.0) * J / g;
  }
  return std::abs(lhs - rhs) / std::abs(lhs);
}

TEST(CrossFlowSection, ActionIdentityOfTheSubmergedCircle) {
  // no waterline: the identity checks the source's far field and the panel solution on their own; tau = 0.06 (four
  // waves) and tau = 0.47 (no upstream wave)
  BemOptions o;
  const SectionGeometry g = submerged_circle(1.0, 2.0, 240);
  for (double W : {0.3, -0.3, 2.3}) {
    const CrossFlowRadiation r = solve_cross_flow_radiation(g, 2.0, W, o);
    EXPECT_EQ(r.waves.size(), std::abs(r.tau) < 0.25 ? 4u : 2u);
    for (int mode : {0, 1}) EXPECT_LT(action_identity_residual(r, mode, o), 1e-4) << "W " << W << " mode " << mode;
  }
}

TEST(CrossFlowSection, ActionIdentityWithTheWaterlineTerms) {
  // surface-piercing: the identity holds with the waterline terms of the corners' continued values, and converges with
  // the panels (measured, sway / heave: 1.3e-4 / 2.6e-5 and 5.4e-4 / 5.1e-3 at 60 panels, 3.1e-6 / 7.2e-7 and
  // 2.7e-5 / 3.9e-4 at 240, tau 0.06 and 0.245)
  BemOptions o;
  for (double W : {0.3, 1.2})
    for (int mode : {0, 1}) {
      const double coarse = action_identity_residual(solve_cross_flow_radiation(semicircle(1.0, 60), 2.0, W, o), mode, o);
      const double fine = action_identity_residual(solve_cross_flow_radiation(semicircle(1.0, 240), 2.0, W, o), mode, o);
      EXPECT_LT(fine, 5e-4) << "W " << W << " mode " << mode;
      EXPECT_LT(fine, 0.2 * coarse) << "W " << W << " mode " << mode;
    }
}

}  // namespace
}  // namespace driftstrip
