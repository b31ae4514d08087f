// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the 2D section panel method (solver/section/section_bem.h).
//
// Reference numbers and their sources (every table value below carries its source):
//  * docs/validation.md §3 [C] reference panel method (240 panels, 16 lid points), semicircle table; heave
//    agrees with Ursell (1949, QJMAM 2:218-231) multipoles, sway with the Vugts (1968, Int. Shipb. Progr.
//    15:251-276) analytic curves; exact limits a33* -> 1, a22* -> 4/pi^2 (omega -> inf), a22* -> 1 (omega -> 0),
//    roll about O = 0, a44 = zc^2 a22, a24 = zc a22 (docs/validation.md §3, derived there).
//  * docs/validation.md §3 [C] reference panel method: rectangle B/T = 2 (300 panels, 20 lid points; measured by
//    Vugts 1968) and the asymmetric trapezoid (g = 1, rho = 1).
//  * docs/theory.md §2 [C]: rectangle irregular frequencies K_n = (n pi/B) coth(n pi T/B), K b = 1.7127 for n=1.
//  * docs/theory.md §2: a_kj = rho Re T_kj, b_kj = rho omega Im T_kj; energy identity
//    b_jk = rho g^2/(2 omega^3) Re[A_j^+ conj A_k^+ + A_j^- conj A_k^-], A = K H (Newman 1976 / Kashiwagi NSM
//    ForceAndKochin.m); Haskind |X_j| = (rho g^2/omega^2) Abar_j^- (up-wave side), reciprocity a = a^T, b = b^T.
//  * Frank (1967, NSRDC Rep. 2375) discretisation; Kashiwagi NSM code (VelocityPotential.m) for the interior
//    waterline points.
#include "solver/section/section_bem.h"

#include <Eigen/Eigenvalues>
#include "tests/solver/hull_fixtures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace driftstrip {
namespace {

using Eigen::Vector2d;
using cd = std::complex<double>;
constexpr double kPi = 3.14159265358979323846;

// ---------------------------------------------------------------------------------------------------------
// Geometry helpers

/// Semicircle of radius R, n panels with uniform angular spacing (no cosine clustering), starboard -> keel -> port.
SectionGeometry semicircle(double R, int n) { return test::uniform_semicircle(R, n); }

/// Polygon through `corners` with n[e] panels on edge e, clustered towards both corners of the edge by a
/// cosine law (corner refinement for the corner singularities).
SectionContour polygon(const std::vector<Vector2d>& corners, const std::vector<int>& n) {
  SectionContour s;
  s.points.push_back(corners[0]);
  for (std::size_t e = 0; e + 1 < corners.size(); ++e) {
    for (int i = 1; i <= n[e]; ++i) {
      const double u = 0.5 * (1.0 - std::cos(kPi * i / n[e]));
      s.points.push_back(corners[e] + (corners[e + 1] - corners[e]) * u);
    }
  }
  return s;
}

/// Mirror image y -> -y, with the point order reversed so that it still runs starboard -> port.
SectionGeometry mirrored(const SectionGeometry& g) {
  SectionGeometry m;
  for (auto it = g.pieces.rbegin(); it != g.pieces.rend(); ++it) {
    SectionContour c;
    for (auto p = it->points.rbegin(); p != it->points.rend(); ++p) c.points.emplace_back(-p->x(), p->y());
    m.pieces.push_back(c);
  }
  return m;
}

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

/// Energy identity matrix rho g^2/(2 omega^3) Re[A_j^+ conj A_k^+ + A_j^- conj A_k^-], A = K H (docs/theory.md §2).
Eigen::Matrix3d damping_from_far_field(const RadiationSolution& r, const BemOptions& o) {
  const double w = r.omega_rad_s, K = r.wave_number_1_m;
  Eigen::Matrix3d b;
  for (int j = 0; j < 3; ++j) {
    for (int k = 0; k < 3; ++k) {
      const cd v =
          (K * r.kochin_plus(j)) * std::conj(K * r.kochin_plus(k)) + (K * r.kochin_minus(j)) * std::conj(K * r.kochin_minus(k));
      b(j, k) = o.rho_kg_m3 * o.g_m_s2 * o.g_m_s2 / (2.0 * w * w * w) * v.real();
    }
  }
  return b;
}

// ---------------------------------------------------------------------------------------------------------
// Semicircle, R = 1, g = 9.81, rho = 1025, roll axis at O

struct SemicircleRow {
  double omega_star, KR, a33, b33, abar3, x3, a22, b22, abar2, x2;
};
// docs/validation.md §3 [C] reference panel method (240 panels, 16 lid points). a* = a/(rho A), A = pi R^2/2;
// b* = b/(rho A) sqrt(R/g); x3 = |X3|/(rho g zeta_a B), B = 2R; x2 = |X2|/(rho g zeta_a K A).
const SemicircleRow kSemicircle[] = {
    {0.1, 0.01, 3.2619, 0.2380, 0.0193, 0.9667, 1.0135, 0.0001, 0.0003, 2.0007},
    {0.2, 0.04, 2.0995, 0.4176, 0.0724, 0.9055, 1.0591, 0.0020, 0.0050, 2.0063},
    {0.3, 0.09, 1.4826, 0.5349, 0.1506, 0.8368, 1.1408, 0.0155, 0.0257, 2.0168},
    {0.4, 0.16, 1.1109, 0.5996, 0.2455, 0.7673, 1.2424, 0.0652, 0.0810, 2.0136},
    {0.5, 0.25, 0.8780, 0.6224, 0.3496, 0.6992, 1.3040, 0.1869, 0.1916, 1.9515},
    {0.6, 0.36, 0.7333, 0.6122, 0.4557, 0.6330, 1.2329, 0.3857, 0.3618, 1.7771},
    {0.7, 0.49, 0.6488, 0.5771, 0.5576, 0.5690, 1.0122, 0.5897, 0.5637, 1.4946},
    {0.8, 0.64, 0.6071, 0.5247, 0.6496, 0.5075, 0.7463, 0.7174, 0.7596, 1.1806},
    {0.9, 0.81, 0.5957, 0.4623, 0.7276, 0.4491, 0.5292, 0.7595, 0.9326, 0.9049},
    {1.0, 1.00, 0.6050, 0.3964, 0.7890, 0.3945, 0.3818, 0.7472, 1.0834, 0.6897},
    {1.1, 1.21, 0.6274, 0.3320, 0.8331, 0.3443, 0.2897, 0.7082, 1.2168, 0.5291},
    {1.2, 1.44, 0.6570, 0.2728, 0.8605, 0.2988, 0.2351, 0.6579, 1.3363, 0.4103},
    {1.3, 1.69, 0.6895, 0.2207, 0.8728, 0.2582, 0.2046, 0.6042, 1.4440, 0.3219},
    {1.4, 1.96, 0.7221, 0.1765, 0.8721, 0.2225, 0.1898, 0.5508, 1.5408, 0.2553},
    {1.5, 2.25, 0.7529, 0.1398, 0.8610, 0.1913, 0.1849, 0.4996, 1.6273, 0.2046},
    {1.6, 2.56, 0.7810, 0.1101, 0.8417, 0.1644, 0.1866, 0.4514, 1.7041, 0.1655},
};
constexpr double kMaxB22Star = 0.7595;  // largest b22* of the table (omega* = 0.9)
constexpr double kMaxAbar2 = 1.7041;    // largest Abar2 of the table range (omega* = 1.6)

/// Tolerance for the small sway damping and sway wave amplitude: 1 % relative, but where the table value is
/// below a tenth of the column maximum, 1 % of the column maximum absolutely. Reason: b22* ~ 2 pi omega*^5 and
/// Abar2 ~ pi (KR)^2 (docs/validation.md §3) are tiny at low omega* (b22* = 0.0001, 0.0020, 0.0155) and the table
/// gives 4 decimals, so the table itself is only +/-50 % (0.0001; the asymptote 2 pi 0.1^5 = 6.3e-5, which
/// this solver reproduces, rounds to it) or +/-2.5 % (0.0020) accurate there; a relative test would measure
/// the rounding of the table, not the solver.
double small_value_tol(double ref, double col_max) {
  return std::abs(ref) >= 0.1 * col_max ? 0.01 * std::abs(ref) : 0.01 * col_max;
}

class SemicircleTable : public ::testing::TestWithParam<int> {};

TEST_P(SemicircleTable, RadiationAndExcitationWithinOnePercent) {
  const int n = GetParam();
  const BemOptions o;  // R = 1, g = 9.81, rho = 1025, roll axis (0, 0)
  const SectionGeometry g = semicircle(1.0, n);
  const double A = kPi / 2.0, R = 1.0, B = 2.0;
  const double bscale = o.rho_kg_m3 * A * std::sqrt(o.g_m_s2 / R);  // b* = b/(rho A) sqrt(R/g)
  double worst[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  for (const SemicircleRow& t : kSemicircle) {
    const double omega = t.omega_star * std::sqrt(o.g_m_s2 / R);
    const RadiationSolution r = solve_radiation(g, omega, o);
    const double K = r.wave_number_1_m;
    const double a33 = r.added_mass(1, 1) / (o.rho_kg_m3 * A), b33 = r.damping(1, 1) / bscale;
    const double a22 = r.added_mass(0, 0) / (o.rho_kg_m3 * A), b22 = r.damping(0, 0) / bscale;
    // Incident wave towards +y: up-wave side is -y (Abar^-); the section is symmetric, so both sides agree.
    const double abar3 = r.wave_amplitude_minus(1), abar2 = r.wave_amplitude_minus(0);
    const SectionExcitation ex = solve_beam_diffraction(g, omega, 1, o);
    const double x3 = std::abs(ex.total(1)) / (o.rho_kg_m3 * o.g_m_s2 * B);
    const double x2 = std::abs(ex.total(0)) / (o.rho_kg_m3 * o.g_m_s2 * K * A);
    const char* w = "omega*";
    EXPECT_NEAR(a33, t.a33, 0.01 * t.a33) << w << " = " << t.omega_star << " a33*";
    EXPECT_NEAR(b33, t.b33, 0.01 * t.b33) << w << " = " << t.omega_star << " b33*";
    EXPECT_NEAR(a22, t.a22, 0.01 * t.a22) << w << " = " << t.omega_star << " a22*";
    EXPECT_NEAR(b22, t.b22, small_value_tol(t.b22, kMaxB22Star)) << w << " = " << t.omega_star << " b22*";
    EXPECT_NEAR(abar3, t.abar3, 0.01 * t.abar3) << w << " = " << t.omega_star << " Abar3";
    EXPECT_NEAR(abar2, t.abar2, small_value_tol(t.abar2, kMaxAbar2)) << w << " = " << t.omega_star << " Abar2";
    EXPECT_NEAR(x3, t.x3, 0.01 * t.x3) << w << " = " << t.omega_star << " |X3|";
    EXPECT_NEAR(x2, t.x2, 0.01 * t.x2) << w << " = " << t.omega_star << " |X2|";
    const double e[8] = {rel(a33, t.a33),     rel(b33, t.b33),
                         rel(a22, t.a22),     t.b22 >= 0.1 * kMaxB22Star ? rel(b22, t.b22) : 0,
                         rel(abar3, t.abar3), t.abar2 >= 0.1 * kMaxAbar2 ? rel(abar2, t.abar2) : 0,
                         rel(x3, t.x3),       rel(x2, t.x2)};
    for (int k = 0; k < 8; ++k) worst[k] = std::max(worst[k], e[k]);
  }
  std::printf("[ worst ] %d panels: a33* %.2e b33* %.2e a22* %.2e b22* %.2e Abar3 %.2e Abar2 %.2e |X3| %.2e |X2| %.2e\n", n,
              worst[0], worst[1], worst[2], worst[3], worst[4], worst[5], worst[6], worst[7]);
}

INSTANTIATE_TEST_SUITE_P(Panels, SemicircleTable, ::testing::Values(40, 80));

TEST(SemicircleIdentities, HaskindAndEnergy) {
  // Haskind (docs/theory.md §2): |X_j| = (rho g^2/omega^2) Abar_j^- for the wave towards +y, and in complex
  // form X_j = -rho g H_j^- (API convention); energy identity for the damping matrix. Both are exact for the
  // polygon and hold to the O(h^2) discretisation error: 1e-3 with 80 panels over omega* = 0.1..1.6 and with
  // 40 panels up to omega* = 1.0 (K L <= 0.08). At 40 panels and omega* = 1.6 (K L = 0.2) the Haskind
  // discrepancy is 2.0e-3 (heave), which is the expected h^2 scaling (4.3e-4 at 80 panels), not a defect.
  const BemOptions o;
  double worst_h = 0.0, worst_e = 0.0;
  for (int n : {40, 80}) {
    const SectionGeometry g = semicircle(1.0, n);
    for (const SemicircleRow& t : kSemicircle) {
      if (n == 40 && t.omega_star > 1.0 + 1e-9) continue;
      const double omega = t.omega_star * std::sqrt(o.g_m_s2);
      const SectionHydrodynamics h = solve_section(g, omega, o);
      const RadiationSolution& r = h.radiation;
      for (int j = 0; j < 2; ++j) {  // sway, heave (roll about O is identically zero)
        const double haskind = o.rho_kg_m3 * o.g_m_s2 * o.g_m_s2 / (omega * omega) * r.wave_amplitude_minus(j);
        const double e = rel(std::abs(h.excitation_plus.total(j)), haskind);
        EXPECT_LT(e, 1e-3) << n << " panels, omega* " << t.omega_star << " mode " << j;
        const cd xc = -o.rho_kg_m3 * o.g_m_s2 * r.kochin_minus(j);
        EXPECT_LT(std::abs(h.excitation_plus.total(j) - xc) / std::abs(xc), 1e-3) << "complex Haskind, mode " << j;
        // Other direction: up-wave side is +y.
        const double haskind_m = o.rho_kg_m3 * o.g_m_s2 * o.g_m_s2 / (omega * omega) * r.wave_amplitude_plus(j);
        EXPECT_LT(rel(std::abs(h.excitation_minus.total(j)), haskind_m), 1e-3);
        worst_h = std::max(worst_h, e);
      }
      const Eigen::Matrix3d bf = damping_from_far_field(r, o);
      const double e = (bf - r.damping).cwiseAbs().maxCoeff() / r.damping.cwiseAbs().maxCoeff();
      EXPECT_LT(e, 1e-3) << n << " panels, omega* " << t.omega_star;
      worst_e = std::max(worst_e, e);
    }
  }
  std::printf("[ worst ] semicircle Haskind %.2e, energy identity %.2e\n", worst_h, worst_e);
}

TEST(SemicircleLimits, HighFrequency) {
  // docs/validation.md §3: a33* -> 1 and a22* -> 4/pi^2 as omega -> inf, approached from below and slowly; the
  // reference BEM gives 0.9777 / 0.3629 at KR = 20 and 0.9913 / 0.3893 at KR = 50 (4 digits). 320 panels keep
  // 25 panels per wavelength at KR = 50.
  const BemOptions o;
  const SectionGeometry g = semicircle(1.0, 320);
  const double A = kPi / 2.0;
  const RadiationSolution r20 = solve_radiation(g, std::sqrt(20.0 * o.g_m_s2), o);
  const RadiationSolution r50 = solve_radiation(g, std::sqrt(50.0 * o.g_m_s2), o);
  const double a33_20 = r20.added_mass(1, 1) / (o.rho_kg_m3 * A), a22_20 = r20.added_mass(0, 0) / (o.rho_kg_m3 * A);
  const double a33_50 = r50.added_mass(1, 1) / (o.rho_kg_m3 * A), a22_50 = r50.added_mass(0, 0) / (o.rho_kg_m3 * A);
  EXPECT_NEAR(a33_20, 0.9777, 2e-4);
  EXPECT_NEAR(a22_20, 0.3629, 2e-4);
  EXPECT_NEAR(a33_50, 0.9913, 2e-4);
  EXPECT_NEAR(a22_50, 0.3893, 3e-4);
  const double lim22 = 4.0 / (kPi * kPi);
  EXPECT_LT(a33_50, 1.0);
  EXPECT_LT(a22_50, lim22);
  EXPECT_LT(1.0 - a33_50, 1.0 - a33_20);  // monotone approach to the limits
  EXPECT_LT(lim22 - a22_50, lim22 - a22_20);
}

TEST(SemicircleLimits, LowFrequencySway) {
  // docs/validation.md §3: a22* -> 1 as omega -> 0 (rigid-wall image: a full circle). a22* - 1 ~ 1.3 KR, so
  // at omega* = 0.01 (KR = 1e-4) it must be 1 within 1e-3.
  const BemOptions o;
  const RadiationSolution r = solve_radiation(semicircle(1.0, 80), 0.01 * std::sqrt(o.g_m_s2), o);
  EXPECT_NEAR(r.added_mass(0, 0) / (o.rho_kg_m3 * kPi / 2.0), 1.0, 1e-3);
}

TEST(SemicircleLimits, RollAxisBookkeeping) {
  // docs/validation.md §3: about O every normal passes through the axis (n4 = 0 at the chord midpoints too), so
  // a44 = b44 = a24 = b24 = 0; about (0, zc), n4 = zc n_y, so a44 = zc^2 a22 and a24 = zc a22 (same for b).
  BemOptions o;
  const SectionGeometry g = semicircle(1.0, 40);
  const double omega = std::sqrt(o.g_m_s2);  // KR = 1
  const RadiationSolution r0 = solve_radiation(g, omega, o);
  const double a22 = r0.added_mass(0, 0), b22 = r0.damping(0, 0);
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT(std::abs(r0.added_mass(2, k)), 1e-10 * a22) << k;
    EXPECT_LT(std::abs(r0.added_mass(k, 2)), 1e-10 * a22) << k;
    EXPECT_LT(std::abs(r0.damping(2, k)), 1e-10 * b22) << k;
    EXPECT_LT(std::abs(r0.damping(k, 2)), 1e-10 * b22) << k;
  }
  const double zc = -0.3;
  o.roll_axis_m = Vector2d(0.0, zc);
  const RadiationSolution r = solve_radiation(g, omega, o);
  EXPECT_NEAR(r.added_mass(2, 2), zc * zc * r.added_mass(0, 0), 1e-10 * std::abs(zc * zc * r.added_mass(0, 0)));
  EXPECT_NEAR(r.added_mass(0, 2), zc * r.added_mass(0, 0), 1e-10 * std::abs(zc * r.added_mass(0, 0)));
  EXPECT_NEAR(r.added_mass(2, 0), zc * r.added_mass(0, 0), 1e-10 * std::abs(zc * r.added_mass(0, 0)));
  EXPECT_NEAR(r.damping(2, 2), zc * zc * r.damping(0, 0), 1e-10 * std::abs(zc * zc * r.damping(0, 0)));
  EXPECT_NEAR(r.damping(0, 2), zc * r.damping(0, 0), 1e-10 * std::abs(zc * r.damping(0, 0)));
  // The sway/heave block does not depend on the roll axis.
  EXPECT_NEAR(r.added_mass(0, 0), a22, 1e-12 * a22);
}

TEST(SemicircleConventions, StaticLimitsAndTimeFactor) {
  // Long waves: the heave force tends to the hydrostatic rho g B zeta_a with the phase of the crest
  // (real and positive in Re(X e^{+i omega t}), crest at y = 0, t = 0). The API potential is the conjugate
  // of the internal e^{-i omega t} one, so the damping is positive and the far field is outgoing:
  // Abar from the Kochin function equals K |H|.
  const BemOptions o;
  const SectionGeometry g = semicircle(1.0, 40);
  const double omega = 0.02 * std::sqrt(o.g_m_s2);
  const SectionExcitation e = solve_beam_diffraction(g, omega, 1, o);
  const double rgB = o.rho_kg_m3 * o.g_m_s2 * 2.0;
  EXPECT_NEAR(e.total(1).real(), rgB, 0.01 * rgB);
  EXPECT_LT(std::abs(e.total(1).imag()), 0.05 * rgB);
  EXPECT_NEAR(e.froude_krylov(1).real(), rgB, 1e-3 * rgB);
  const RadiationSolution r = solve_radiation(g, std::sqrt(o.g_m_s2), o);
  EXPECT_GT(r.damping(0, 0), 0.0);
  EXPECT_GT(r.damping(1, 1), 0.0);
  for (int j = 0; j < 2; ++j) {
    EXPECT_NEAR(r.wave_amplitude_plus(j), r.wave_number_1_m * std::abs(r.kochin_plus(j)), 1e-14);
  }
  // Symmetric section: heave does not couple with sway (a23 = 0) and radiates equally to both sides.
  EXPECT_LT(std::abs(r.added_mass(0, 1)), 1e-10 * r.added_mass(1, 1));
  EXPECT_NEAR(r.wave_amplitude_plus(1), r.wave_amplitude_minus(1), 1e-10);
  // Solving radiation alone, diffraction alone or both together gives the same numbers.
  const SectionHydrodynamics h = solve_section(g, std::sqrt(o.g_m_s2), o);
  EXPECT_LT((h.radiation.added_mass - r.added_mass).cwiseAbs().maxCoeff(), 1e-12 * r.added_mass.cwiseAbs().maxCoeff());
  const SectionExcitation ep = solve_beam_diffraction(g, std::sqrt(o.g_m_s2), 1, o);
  EXPECT_LT((ep.total - h.excitation_plus.total).norm(), 1e-12 * ep.total.norm());
}

// ---------------------------------------------------------------------------------------------------------
// Asymmetric trapezoid (docs/validation.md §3): (-1,0) -> (-0.4,-1) -> (1,-1) -> (1,0), g = 1, rho = 1, axis (0,0)

SectionGeometry trapezoid() {
  // 120 panels, cosine-clustered towards every corner (36 on the slanted side, 48 on the bottom, 36 on the wall).
  return {{polygon({{-1.0, 0.0}, {-0.4, -1.0}, {1.0, -1.0}, {1.0, 0.0}}, {36, 48, 36})}};
}

struct TrapezoidCase {
  double K;
  double a[3][3], b[3][3];
  double x_plus[3], x_minus[3];
};
// docs/validation.md §3 [C] reference panel method; modes sway, heave, roll; |X| with rho g zeta_a = 1.
const TrapezoidCase kTrapezoid[] = {
    {0.3,
     {{2.662, 0.7458, 0.4942}, {0.7458, 1.476, 0.3349}, {0.4943, 0.3349, 0.3117}},
     {{0.670, 0.0316, 0.1075}, {0.0316, 0.9106, -0.0542}, {0.1075, -0.0542, 0.0211}},
     {1.058, 1.3733, 0.1343},
     {1.1519, 1.1996, 0.2429}},
    {1.0,
     {{0.6074, 0.446, 0.1473}, {0.446, 1.2641, 0.3846}, {0.1473, 0.3847, 0.2447}},
     {{1.4305, 0.3454, 0.2227}, {0.3454, 0.6113, -0.0536}, {0.2227, -0.0536, 0.0565}},
     {1.1217, 1.0385, 0.0263},
     {1.2659, 0.3794, 0.3352}},
    {2.0,
     {{0.3612, 0.2854, 0.1148}, {0.2854, 1.4131, 0.3903}, {0.1148, 0.3904, 0.2274}},
     {{0.963, 0.3317, 0.1103}, {0.3317, 0.3544, -0.0446}, {0.1103, -0.0446, 0.041}},
     {0.7969, 0.7002, 0.0551},
     {0.8523, 0.1045, 0.2345}},
};

BemOptions unit_fluid() {
  BemOptions o;
  o.g_m_s2 = 1.0;
  o.rho_kg_m3 = 1.0;
  return o;
}

TEST(Trapezoid, CoefficientsWithinTwoPercent) {
  const BemOptions o = unit_fluid();
  const SectionGeometry g = trapezoid();
  double worst_ab = 0.0, worst_x = 0.0, worst_sym = 0.0, worst_energy = 0.0;
  for (const TrapezoidCase& c : kTrapezoid) {
    const double omega = std::sqrt(c.K * o.g_m_s2);
    const SectionHydrodynamics h = solve_section(g, omega, o);
    const RadiationSolution& r = h.radiation;
    for (int j = 0; j < 3; ++j) {
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(r.added_mass(j, k), c.a[j][k], 0.02 * std::abs(c.a[j][k])) << "K " << c.K << " a" << j << k;
        EXPECT_NEAR(r.damping(j, k), c.b[j][k], 0.02 * std::abs(c.b[j][k])) << "K " << c.K << " b" << j << k;
        worst_ab = std::max({worst_ab, rel(r.added_mass(j, k), c.a[j][k]), rel(r.damping(j, k), c.b[j][k])});
      }
      const double xp = std::abs(h.excitation_plus.total(j)), xm = std::abs(h.excitation_minus.total(j));
      EXPECT_NEAR(xp, c.x_plus[j], 0.02 * c.x_plus[j]) << "K " << c.K << " |X+| " << j;
      EXPECT_NEAR(xm, c.x_minus[j], 0.02 * c.x_minus[j]) << "K " << c.K << " |X-| " << j;
      worst_x = std::max({worst_x, rel(xp, c.x_plus[j]), rel(xm, c.x_minus[j])});
    }
    // Reciprocity a = a^T, b = b^T (docs/theory.md §2), relative to the largest entry.
    const double sa = (r.added_mass - r.added_mass.transpose()).cwiseAbs().maxCoeff() / r.added_mass.cwiseAbs().maxCoeff();
    const double sb = (r.damping - r.damping.transpose()).cwiseAbs().maxCoeff() / r.damping.cwiseAbs().maxCoeff();
    EXPECT_LT(sa, 1e-3) << "K " << c.K;
    EXPECT_LT(sb, 1e-3) << "K " << c.K;
    // Energy identity with the complex far-field amplitudes (all couplings of the asymmetric section).
    const double se = (damping_from_far_field(r, o) - r.damping).cwiseAbs().maxCoeff() / r.damping.cwiseAbs().maxCoeff();
    EXPECT_LT(se, 1e-3) << "K " << c.K;
    worst_sym = std::max({worst_sym, sa, sb});
    worst_energy = std::max(worst_energy, se);
    // Damping matrix positive semidefinite (radiated power >= 0).
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(0.5 * (r.damping + r.damping.transpose())).eigenvalues().minCoeff(),
              -1e-6);
  }
  std::printf("[ worst ] trapezoid: a,b %.2e  |X| %.2e  symmetry %.2e  energy %.2e\n", worst_ab, worst_x, worst_sym,
              worst_energy);
}

TEST(Trapezoid, MirrorImage) {
  // docs/validation.md §3: y -> -y flips the signs of the (sway,heave) and (heave,roll) couplings, keeps the others,
  // and swaps the exciting-force amplitudes of the two wave directions. The mirrored panelling is the exact
  // mirror image, so this holds to round-off.
  const BemOptions o = unit_fluid();
  const SectionGeometry g = trapezoid(), gm = mirrored(g);
  const double omega = 1.0;  // K = 1
  const SectionHydrodynamics h = solve_section(g, omega, o), hm = solve_section(gm, omega, o);
  const double sign[3][3] = {{1, -1, 1}, {-1, 1, -1}, {1, -1, 1}};
  const double sa = h.radiation.added_mass.cwiseAbs().maxCoeff(), sb = h.radiation.damping.cwiseAbs().maxCoeff();
  for (int j = 0; j < 3; ++j) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(hm.radiation.added_mass(j, k), sign[j][k] * h.radiation.added_mass(j, k), 1e-9 * sa) << j << k;
      EXPECT_NEAR(hm.radiation.damping(j, k), sign[j][k] * h.radiation.damping(j, k), 1e-9 * sb) << j << k;
    }
    EXPECT_NEAR(std::abs(hm.excitation_plus.total(j)), std::abs(h.excitation_minus.total(j)), 1e-9) << j;
    EXPECT_NEAR(std::abs(hm.excitation_minus.total(j)), std::abs(h.excitation_plus.total(j)), 1e-9) << j;
  }
  // The couplings that must flip are really nonzero here.
  EXPECT_GT(std::abs(h.radiation.added_mass(0, 1)), 0.1);
  EXPECT_GT(std::abs(h.radiation.added_mass(1, 2)), 0.1);
}

TEST(Trapezoid, HaskindBothDirections) {
  // Asymmetric Haskind (docs/theory.md §2): wave towards +y <-> Abar^-, towards -y <-> Abar^+. Roll is left
  // out: |X4(+y)| = 0.026 is a near-cancellation (1/10 of the other direction) and its relative error is
  // correspondingly larger (5.6e-3 at 120 panels, K = 1); it is checked against the reference table above instead.
  const BemOptions o = unit_fluid();
  const SectionGeometry g = trapezoid();
  for (const TrapezoidCase& c : kTrapezoid) {
    const double omega = std::sqrt(c.K);
    const SectionHydrodynamics h = solve_section(g, omega, o);
    for (int j = 0; j < 2; ++j) {
      EXPECT_LT(rel(std::abs(h.excitation_plus.total(j)), h.radiation.wave_amplitude_minus(j) / (omega * omega)), 1e-3)
          << "K " << c.K << " mode " << j;
      EXPECT_LT(rel(std::abs(h.excitation_minus.total(j)), h.radiation.wave_amplitude_plus(j) / (omega * omega)), 1e-3)
          << "K " << c.K << " mode " << j;
    }
  }
}

// ---------------------------------------------------------------------------------------------------------
// Rectangle B/T = 2 (B = 2, T = 1, b = 1, A_s = 2), roll axis at the waterline centre (docs/validation.md §3)

SectionGeometry rectangle() {
  // 120 panels, cosine clustering towards the corners (30 per side, 60 on the bottom).
  return {{polygon({{-1.0, 0.0}, {-1.0, -1.0}, {1.0, -1.0}, {1.0, 0.0}}, {30, 60, 30})}};
}

/// Heave added mass and damping of the rectangle, nondimensional as in docs/validation.md §3.
std::pair<double, double> rect_heave(const SectionGeometry& g, double Kb, const BemOptions& o) {
  const double b = 1.0, As = 2.0;
  const RadiationSolution r = solve_radiation(g, std::sqrt(Kb * o.g_m_s2 / b), o);
  return {r.added_mass(1, 1) / (o.rho_kg_m3 * As), r.damping(1, 1) / (o.rho_kg_m3 * As) * std::sqrt(b / o.g_m_s2)};
}

TEST(Rectangle, IrregularFrequencyRemoval) {
  // docs/theory.md §2: K_1 b = (pi/2) coth(pi/2) = 1.7127 spoils heave without removal.
  const double K1b = 0.5 * kPi / std::tanh(0.5 * kPi);
  ASSERT_NEAR(K1b, 1.7127, 1e-4);
  const SectionGeometry g = rectangle();
  BemOptions on;
  BemOptions off;
  off.remove_irregular_frequencies = false;
  const auto lo = rect_heave(g, 1.65, on), hi = rect_heave(g, 1.78, on), mid = rect_heave(g, K1b, on);
  const double a_avg = 0.5 * (lo.first + hi.first), b_avg = 0.5 * (lo.second + hi.second);
  // With removal the curves are smooth through K_1: the value equals the mean of the neighbours to within
  // the curvature of the curve (a few %; observed 2e-5 for a33 and 0.6 % for b33).
  EXPECT_NEAR(mid.first, a_avg, 0.02 * a_avg);
  EXPECT_NEAR(mid.second, b_avg, 0.03 * b_avg);
  // Without removal there is a spike at K_1 that dwarfs the smooth variation.
  const auto spoilt = rect_heave(g, K1b, off);
  const double smooth_b = std::abs(hi.second - lo.second);  // whole variation over the bracket 1.65 .. 1.78
  const double smooth_a = std::abs(mid.first - a_avg) + 1e-4 * a_avg;
  EXPECT_GT(std::abs(spoilt.second - mid.second), 10.0 * smooth_b) << "b33 off " << spoilt.second << " on " << mid.second;
  EXPECT_GT(std::abs(spoilt.first - mid.first), 10.0 * smooth_a) << "a33 off " << spoilt.first << " on " << mid.first;
  // Away from K_1 the switch changes little (the lid equations are satisfied by the exact solution).
  const auto off_lo = rect_heave(g, 1.65, off);
  EXPECT_NEAR(off_lo.first, lo.first, 0.005 * lo.first);
  std::printf(
      "[ info  ] rectangle K b = 1.7127: a33 %.5f (removal on) %.5f (off); b33 %.5f (on) %.5f (off); "
      "neighbour mean a33 %.5f b33 %.5f\n",
      mid.first, spoilt.first, mid.second, spoilt.second, a_avg, b_avg);
}

TEST(Rectangle, NormalEquationsMatchQr) {
  // The lid rows are solved in the least-squares sense; the normal equations square the condition number,
  // so check them against ColPivHouseholderQR exactly at the irregular frequency, where the body rows alone
  // are (nearly) singular.
  const SectionGeometry g = rectangle();
  BemOptions ne, qr;
  qr.least_squares_by_qr = true;
  const double omega = std::sqrt(0.5 * kPi / std::tanh(0.5 * kPi) * ne.g_m_s2);
  const SectionHydrodynamics a = solve_section(g, omega, ne), b = solve_section(g, omega, qr);
  EXPECT_LT((a.radiation.added_mass - b.radiation.added_mass).cwiseAbs().maxCoeff(),
            1e-9 * a.radiation.added_mass.cwiseAbs().maxCoeff());
  EXPECT_LT((a.radiation.damping - b.radiation.damping).cwiseAbs().maxCoeff(), 1e-9 * a.radiation.damping.cwiseAbs().maxCoeff());
  EXPECT_LT((a.excitation_plus.total - b.excitation_plus.total).norm(), 1e-9 * a.excitation_plus.total.norm());
}

struct RectRow {
  double omega_star, Kb, a33, b33, a22, b22, a44, b44, a24, b24;
};
// docs/validation.md §3 [C] reference panel method, 300 panels, 20 lid points. Normalisation: omega* = omega
// sqrt(b/g); a33/(rho A_s), b33/(rho A_s) sqrt(b/g), a44/(rho A_s b^2), b44/(rho A_s b^2) sqrt(b/g),
// a24/(rho A_s b), b24/(rho A_s b) sqrt(b/g) (the damping columns carry the same sqrt(b/g) as b33).
const RectRow kRect[] = {
    {0.4, 0.160, 1.0397, 0.4143, 1.5901, 0.1144, 0.2765, 0.0080, 0.4932, 0.0303},
    {0.8, 0.640, 0.8247, 0.2133, 0.5188, 0.9942, 0.1969, 0.0843, 0.2008, 0.2895},
    {1.2, 1.440, 1.0034, 0.0372, 0.0596, 0.6826, 0.1493, 0.0604, 0.0521, 0.2030},
    {2.0, 4.000, 1.1360, 0.0001, 0.1707, 0.2389, 0.1616, 0.0115, 0.0888, 0.0525},
};

TEST(Rectangle, TableWithinTwoPercent) {
  // 2 % relative; for the columns' tiny entries (b33 = 0.0001 at omega* = 2, b44 = 0.0080 at 0.4) the table's
  // 4 decimals limit the comparison, so entries below a tenth of their column maximum get 2 % of that maximum.
  const BemOptions o;
  const SectionGeometry g = rectangle();
  const double b = 1.0, As = 2.0, sb = std::sqrt(b / o.g_m_s2), rho = o.rho_kg_m3;
  const double col_max[8] = {1.1360, 0.4143, 1.5901, 0.9942, 0.2765, 0.0843, 0.4932, 0.2895};
  double worst = 0.0;
  std::string worst_what;
  for (const RectRow& t : kRect) {
    const RadiationSolution r = solve_radiation(g, t.omega_star / sb, o);
    const double v[8] = {r.added_mass(1, 1) / (rho * As),         r.damping(1, 1) / (rho * As) * sb,
                         r.added_mass(0, 0) / (rho * As),         r.damping(0, 0) / (rho * As) * sb,
                         r.added_mass(2, 2) / (rho * As * b * b), r.damping(2, 2) / (rho * As * b * b) * sb,
                         r.added_mass(0, 2) / (rho * As * b),     r.damping(0, 2) / (rho * As * b) * sb};
    const double ref[8] = {t.a33, t.b33, t.a22, t.b22, t.a44, t.b44, t.a24, t.b24};
    const char* names[8] = {"a33", "b33", "a22", "b22", "a44", "b44", "a24", "b24"};
    for (int k = 0; k < 8; ++k) {
      const bool small = std::abs(ref[k]) < 0.1 * col_max[k];
      const double tol = small ? 0.02 * col_max[k] : 0.02 * std::abs(ref[k]);
      EXPECT_NEAR(v[k], ref[k], tol) << "omega* " << t.omega_star << " " << names[k];
      if (!small && rel(v[k], ref[k]) > worst) {
        worst = rel(v[k], ref[k]);
        worst_what = std::string(names[k]) + " at omega* " + std::to_string(t.omega_star);
      }
    }
  }
  std::printf("[ worst ] rectangle table: %.2e (%s)\n", worst, worst_what.c_str());
}

// ---------------------------------------------------------------------------------------------------------
// Two pieces solved together (catamaran-like): identities must still hold.

TEST(MultiPiece, CatamaranIdentities) {
  SectionGeometry g;
  for (double yc : {-1.5, 1.5}) {
    SectionContour c;
    const int n = 40;
    for (int i = 0; i <= n; ++i) {
      const double th = kPi + kPi * i / n;
      c.points.emplace_back(yc + 0.5 * std::cos(th), (i == 0 || i == n) ? 0.0 : 0.5 * std::sin(th));
    }
    g.pieces.push_back(c);
  }
  const BemOptions o;
  const double omega = std::sqrt(0.8 * o.g_m_s2);
  const SectionHydrodynamics h = solve_section(g, omega, o);
  const RadiationSolution& r = h.radiation;
  EXPECT_EQ(r.panels.size(), 80u);
  EXPECT_EQ(r.interior_points.size(), 8u);  // 4 per piece (automatic)
  const double se = (damping_from_far_field(r, o) - r.damping).cwiseAbs().maxCoeff() / r.damping.cwiseAbs().maxCoeff();
  EXPECT_LT(se, 1e-3);
  EXPECT_LT((r.added_mass - r.added_mass.transpose()).cwiseAbs().maxCoeff(), 1e-3 * r.added_mass.cwiseAbs().maxCoeff());
  // Symmetric pair: no sway-heave coupling.
  EXPECT_LT(std::abs(r.added_mass(0, 1)), 1e-8 * std::abs(r.added_mass(1, 1)));
  EXPECT_LT(
      rel(std::abs(h.excitation_plus.total(1)), o.rho_kg_m3 * o.g_m_s2 * o.g_m_s2 / (omega * omega) * r.wave_amplitude_minus(1)),
      1e-3);
}

// ---------------------------------------------------------------------------------------------------------
// Input validation

/// Expects validate_section to throw std::invalid_argument whose message contains every fragment.
void expect_invalid(const SectionGeometry& g, const std::vector<std::string>& fragments) {
  try {
    validate_section(g);
    ADD_FAILURE() << "no exception for expected fragments " << fragments.front();
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    for (const auto& f : fragments) EXPECT_NE(m.find(f), std::string::npos) << "message: " << m << "\nmissing: " << f;
  }
}

SectionGeometry box() { return {{{{{-1, 0}, {-1, -1}, {1, -1}, {1, 0}}}}}; }

TEST(Validation, AcceptsValidSections) {
  EXPECT_NO_THROW(validate_section(box()));
  EXPECT_NO_THROW(validate_section(semicircle(1.0, 40)));
  EXPECT_NO_THROW(validate_section(trapezoid()));
  // Waterline ends within 1e-9 of the section size of z = 0 are accepted.
  SectionGeometry g = box();
  g.pieces[0].points[0].y() = -1e-12;
  EXPECT_NO_THROW(validate_section(g));
}

TEST(Validation, RejectsBadGeometry) {
  expect_invalid(SectionGeometry{}, {"no wetted pieces"});
  expect_invalid({{{{{-1, 0}, {0, -1}, {1, 0}}}}}, {"piece 0", "3 points", "at least 4"});
  {
    SectionGeometry g = box();
    g.pieces[0].points.insert(g.pieces[0].points.begin() + 2, Vector2d(-1, -1));
    expect_invalid(g, {"piece 0", "points 1 and 2", "coincide"});
  }
  {
    SectionGeometry g = box();
    g.pieces[0].points[2].x() = std::nan("");
    expect_invalid(g, {"piece 0", "point 2", "non-finite"});
  }
  {
    SectionGeometry g = box();
    g.pieces[0].points[1].y() = std::numeric_limits<double>::infinity();
    expect_invalid(g, {"point 1", "non-finite"});
  }
  {
    SectionGeometry g = box();
    g.pieces[0].points[0].y() = -0.01;
    expect_invalid(g, {"piece 0", "point 0", "first", "waterline z = 0"});
  }
  {
    SectionGeometry g = box();
    g.pieces[0].points[3].y() = -0.01;
    expect_invalid(g, {"point 3", "last", "waterline z = 0"});
  }
  expect_invalid({{{{{-1, 0}, {-1, -1}, {0, 0.5}, {1, -1}, {1, 0}}}}}, {"piece 0", "point 2", "above the waterline"});
  // Figure of eight: (-1,0) -> (1,-1) -> (-1,-1) -> (1,0) crosses itself.
  expect_invalid({{{{{-1, 0}, {1, -1}, {-1, -1}, {1, 0}}}}}, {"piece 0", "self-intersecting"});
  // Touches z = 0 between the waterline ends: must be two pieces.
  expect_invalid({{{{{-1, 0}, {-0.5, -1}, {0, 0}, {0.5, -1}, {1, 0}}}}}, {"self-intersecting", "waterline z = 0"});
  // Port to starboard order (normals would point into the body).
  expect_invalid({{{{{1, 0}, {1, -1}, {-1, -1}, {-1, 0}}}}}, {"piece 0", "port to starboard"});
  // Folds back on itself.
  expect_invalid({{{{{-1, 0}, {-1, -1}, {0, -1}, {-0.5, -1}, {1, -1}, {1, 0}}}}}, {"folds back"});
  // Two pieces that overlap.
  {
    SectionGeometry g = box();
    g.pieces.push_back({{{0.5, 0}, {0.5, -0.5}, {2, -0.5}, {2, 0}}});
    expect_invalid(g, {"pieces 0 and 1", "intersect"});
  }
}

TEST(Validation, RejectsBadFrequencyAndDirection) {
  const SectionGeometry g = box();
  const BemOptions o;
  EXPECT_THROW(solve_radiation(g, 0.0, o), std::invalid_argument);
  EXPECT_THROW(solve_radiation(g, -1.0, o), std::invalid_argument);
  EXPECT_THROW(solve_radiation(g, std::nan(""), o), std::invalid_argument);
  EXPECT_THROW(solve_radiation(g, std::numeric_limits<double>::infinity(), o), std::invalid_argument);
  EXPECT_THROW(solve_beam_diffraction(g, 1.0, 0, o), std::invalid_argument);
  EXPECT_THROW(solve_beam_diffraction(g, 1.0, 2, o), std::invalid_argument);
  EXPECT_THROW(solve_section(SectionGeometry{}, 1.0, o), std::invalid_argument);
}

// SectionSolver caches the geometry-only rows (body rows once, lid rows per (piece, M)); a sweep in
// non-monotone order, so that the lid point count M changes and cached lid rows are reused, must give results
// identical (bit for bit) to independent solve_section / solve_radiation / solve_beam_diffraction calls.
TEST(SectionSolver, CachedSweepIdenticalToFreeFunctions) {
  BemOptions o;
  o.roll_axis_m = Vector2d(0.1, -0.2);
  const SectionGeometry g{{polygon({{-1.0, 0.0}, {-0.4, -1.0}, {1.0, -1.0}, {1.0, 0.0}}, {10, 12, 8})}};
  SectionSolver solver(g, o);
  EXPECT_EQ(solver.panels().size(), 30u);
  for (double KB : {0.5, 6.0, 1.0, 0.5, 9.0, 6.0}) {  // M = 4, 8, 4, 4, 11, 8 (beam 2)
    const double omega = std::sqrt(KB / 2.0 * o.g_m_s2);
    const SectionHydrodynamics c = solver.solve(omega);
    const SectionHydrodynamics f = solve_section(g, omega, o);
    EXPECT_EQ(c.radiation.interior_points.size(), f.radiation.interior_points.size());
    EXPECT_TRUE((c.radiation.potential.array() == f.radiation.potential.array()).all()) << KB;
    EXPECT_TRUE((c.radiation.added_mass.array() == f.radiation.added_mass.array()).all()) << KB;
    EXPECT_TRUE((c.radiation.damping.array() == f.radiation.damping.array()).all()) << KB;
    EXPECT_TRUE((c.excitation_plus.total.array() == f.excitation_plus.total.array()).all()) << KB;
    EXPECT_TRUE((c.excitation_minus.total.array() == f.excitation_minus.total.array()).all()) << KB;
    const RadiationSolution r = solver.radiation(omega);
    EXPECT_TRUE((r.potential.array() == solve_radiation(g, omega, o).potential.array()).all()) << KB;
    const SectionExcitation e = solver.diffraction(omega, -1);
    EXPECT_TRUE((e.total.array() == solve_beam_diffraction(g, omega, -1, o).total.array()).all()) << KB;
  }
  EXPECT_THROW(solver.solve(-1.0), std::invalid_argument);
  EXPECT_THROW(solver.diffraction(1.0, 2), std::invalid_argument);
  EXPECT_THROW(SectionSolver(SectionGeometry{}, o), std::invalid_argument);
}

// The AVX2 + FMA kernels (green_kernels_avx2.cpp) compute the formulas of the scalar reference code lane by
// lane, so the two must agree to rounding: on an asymmetric trapezoid with a submerged bulb beside it (two
// pieces, a closed contour, panels crossing the vertical of the field points), from K B = 0.02 (series
// only) to K B = 60 (Taylor table and asymptotic E1, M = 20 lid points).
TEST(SectionSolver, Avx2KernelsAgreeWithScalarReference) {
  if (resolve_isa(KernelIsa::kAvx2) != KernelIsa::kAvx2) GTEST_SKIP() << "CPU or build without AVX2 + FMA";
  BemOptions scalar, vec;
  scalar.kernels = KernelIsa::kScalar;
  vec.kernels = KernelIsa::kAvx2;
  SectionGeometry g{{polygon({{-1.0, 0.0}, {-0.4, -1.0}, {1.0, -1.0}, {1.0, 0.0}}, {13, 17, 11})}};
  SectionContour bulb;
  bulb.submerged = true;
  for (int i = 0; i < 15; ++i) {
    const double th = 2.0 * kPi * i / 15;
    bulb.points.emplace_back(2.0 + 0.3 * std::cos(th), -0.8 + 0.3 * std::sin(th));
  }
  g.pieces.push_back(bulb);
  SectionSolver a(g, scalar), b(g, vec);
  double worst = 0.0;
  for (double KB : {0.02, 0.5, 2.0, 8.0, 20.0, 60.0}) {
    const double omega = std::sqrt(KB / 2.0 * scalar.g_m_s2);
    const SectionHydrodynamics x = a.solve(omega), y = b.solve(omega);
    const double am = x.radiation.added_mass.cwiseAbs().maxCoeff(), bm = x.radiation.damping.cwiseAbs().maxCoeff();
    const double ea = (x.radiation.added_mass - y.radiation.added_mass).cwiseAbs().maxCoeff() / am;
    const double eb = (x.radiation.damping - y.radiation.damping).cwiseAbs().maxCoeff() / std::max(bm, 1e-3 * am);
    const double ep = (x.radiation.potential - y.radiation.potential).cwiseAbs().maxCoeff() /
                      x.radiation.potential.cwiseAbs().maxCoeff();
    const double ex = (x.excitation_plus.total - y.excitation_plus.total).norm() / x.excitation_plus.total.norm() +
                      (x.excitation_minus.total - y.excitation_minus.total).norm() / x.excitation_minus.total.norm();
    EXPECT_LT(ea, 1e-11) << KB;
    EXPECT_LT(eb, 1e-11) << KB;
    EXPECT_LT(ep, 1e-11) << KB;
    EXPECT_LT(ex, 1e-11) << KB;
    worst = std::max({worst, ea, eb, ep, ex});
  }
  std::printf("[ worst ] avx2 vs scalar: %.2e\n", worst);
}

}  // namespace
}  // namespace driftstrip

namespace driftstrip {
namespace {

// Mean drift force of a section in beam waves from its far field (Longuet-Higgins 1977): energy is conserved,
// |R|^2 + |T|^2 = 1, for a fixed section and for one floating freely (no dissipation), and F = (rho g / 2)|R|^2 per A^2.
/// A semicircle and an asymmetric quadrilateral, the far-field tests' sections.
std::vector<std::pair<const char*, SectionGeometry>> drift_test_sections() {
  return {{"semicircle", semicircle(1.0, 160)},
          {"asymmetric", SectionGeometry{{polygon({{-1.0, 0.0}, {-0.6, -1.0}, {1.0, -0.6}, {1.0, 0.0}}, {40, 60, 30})}}}};
}

TEST(BeamSeaDrift, EnergyIsConservedFixedAndFloating) {
  BemOptions o;
  const auto shapes = drift_test_sections();
  double worst = 0;
  for (const auto& [name, g] : shapes)
    for (double kr : {0.2, 0.6, 1.0, 1.8, 3.0}) {
      const double w = std::sqrt(kr * o.g_m_s2);
      const SectionHydrodynamics h = solve_section(g, w, o);
      for (int dir : {1, -1}) {
        const SectionExcitation& e = dir > 0 ? h.excitation_plus : h.excitation_minus;
        const BeamSeaScattering fixed = beam_sea_scattering(h.radiation, e, dir, Eigen::Vector3cd::Zero(), w, o.g_m_s2);
        const double energy = std::norm(fixed.reflected) + std::norm(fixed.transmitted);
        worst = std::max(worst, std::abs(energy - 1));
        EXPECT_NEAR(energy, 1.0, 5e-3) << name << " KR " << kr << " dir " << dir;
        EXPECT_NEAR(beam_sea_drift_force(fixed, dir, o.rho_kg_m3, o.g_m_s2),
                    dir * 0.5 * o.rho_kg_m3 * o.g_m_s2 * std::norm(fixed.reflected), 3e-3 * o.rho_kg_m3 * o.g_m_s2)
            << name;
        // floating freely in sway and heave (roll held): m = rho A, heave restoring rho g B
        double area = 0;
        for (const auto& piece : g.pieces)
          for (std::size_t i = 0; i + 1 < piece.points.size(); ++i)
            area += 0.5 * (piece.points[i].x() * piece.points[i + 1].y() - piece.points[i + 1].x() * piece.points[i].y());
        area = std::abs(area);
        const double beam = g.pieces[0].points.back().x() - g.pieces[0].points.front().x();
        Eigen::Matrix2cd m;
        for (int a = 0; a < 2; ++a)
          for (int b = 0; b < 2; ++b)
            m(a, b) = -w * w * ((a == b ? o.rho_kg_m3 * area : 0.0) + h.radiation.added_mass(a, b)) +
                      std::complex<double>(0, w) * h.radiation.damping(a, b);
        m(1, 1) += o.rho_kg_m3 * o.g_m_s2 * beam;
        const Eigen::Vector2cd xi2 = m.partialPivLu().solve(e.total.head<2>());
        const Eigen::Vector3cd xi(xi2(0), xi2(1), 0.0);
        const BeamSeaScattering free = beam_sea_scattering(h.radiation, e, dir, xi, w, o.g_m_s2);
        if (std::string(name) == "semicircle") {  // roll held: only the semicircle has no roll moment to hold
          const double e2 = std::norm(free.reflected) + std::norm(free.transmitted);
          worst = std::max(worst, std::abs(e2 - 1));
          EXPECT_NEAR(e2, 1.0, 5e-3) << name << " floating, KR " << kr;
        }
      }
    }
  std::printf("[ worst ] |R|^2 + |T|^2 - 1: %.2e\n", worst);
}

TEST(BeamSeaDrift, ObliqueDiffractionByReciprocityMatchesTheSolvedBeamSea) {
  // Haskind's reciprocity (oblique_diffraction_kochin) at s = +-1 gives back the Kochin functions of the solved
  // beam-sea diffraction, for a symmetric and an asymmetric section; a symmetric section mirrors s -> -s
  // (H^+(s) = H^-(-s)); a wave along the section (s = 0) scatters equally to both sides
  BemOptions o;
  const auto shapes = drift_test_sections();
  double worst = 0;
  for (const auto& [name, g] : shapes)
    for (double kr : {0.3, 1.0, 2.0}) {
      const double w = std::sqrt(kr * o.g_m_s2);
      SectionSolver solver(g, o);
      const RadiationSolution r = solver.solve_with_far_field(w);
      for (int c = 0; c < 2; ++c) {
        const double sgn = c == 0 ? 1.0 : -1.0;
        const Eigen::Vector2cd h = oblique_diffraction_kochin(r, sgn, r.wave_number_1_m, w, o.g_m_s2);
        const double scale = std::max(std::abs(r.diffraction_kochin(0, c)), std::abs(r.diffraction_kochin(1, c)));
        const double err = std::max(std::abs(h(0) - r.diffraction_kochin(0, c)), std::abs(h(1) - r.diffraction_kochin(1, c))) / scale;
        worst = std::max(worst, err);
        EXPECT_LT(err, 5e-3) << name << " KR " << kr << " s " << sgn;
      }
      if (std::string(name) == "semicircle") {
        const Eigen::Vector2cd a = oblique_diffraction_kochin(r, 0.6, r.wave_number_1_m, w, o.g_m_s2);
        const Eigen::Vector2cd b = oblique_diffraction_kochin(r, -0.6, r.wave_number_1_m, w, o.g_m_s2);
        EXPECT_LT(std::abs(a(0) - b(1)), 1e-9 * std::abs(a(0))) << kr;
        const Eigen::Vector2cd z = oblique_diffraction_kochin(r, 0.0, r.wave_number_1_m, w, o.g_m_s2);
        EXPECT_LT(std::abs(z(0) - z(1)), 1e-9 * std::abs(z(0))) << kr;
      }
    }
  std::printf("[ worst ] reciprocity against the solved Kochin functions: %.2e\n", worst);
}

TEST(BeamSeaDrift, ADeepWallReflectsShortWaves) {
  // a rectangle 2 m wide and 6 m deep in waves 1 m long: nearly total reflection, F -> rho g A^2 / 2 (the vertical-
  // wall limit); in long waves (KB = 0.05) nearly all is transmitted
  BemOptions o;
  const SectionGeometry wall{{polygon({{-1.0, 0.0}, {-1.0, -6.0}, {1.0, -6.0}, {1.0, 0.0}}, {80, 30, 80})}};
  const double k = 2 * M_PI / 1.0, w = std::sqrt(k * o.g_m_s2);
  const SectionHydrodynamics h = solve_section(wall, w, o);
  const BeamSeaScattering s = beam_sea_scattering(h.radiation, h.excitation_plus, 1, Eigen::Vector3cd::Zero(), w, o.g_m_s2);
  EXPECT_GT(std::abs(s.reflected), 0.99);
  EXPECT_NEAR(beam_sea_drift_force(s, 1, o.rho_kg_m3, o.g_m_s2) / (0.5 * o.rho_kg_m3 * o.g_m_s2), 1.0, 0.02);
  const double wl = std::sqrt(0.025 * o.g_m_s2);
  const SectionHydrodynamics hl = solve_section(semicircle(1.0, 80), wl, o);
  const BeamSeaScattering l = beam_sea_scattering(hl.radiation, hl.excitation_plus, 1, Eigen::Vector3cd::Zero(), wl, o.g_m_s2);
  EXPECT_LT(std::abs(l.reflected), 0.1);
}

}  // namespace
}  // namespace driftstrip

namespace driftstrip {
namespace {

TEST(SectionSolver, MirrorSymmetricSectionsSolvedInHalvesAgreeWithTheFullSystem) {
  // the even / odd split (BemOptions::use_symmetry) against the full system: potentials, coefficients, excitation and
  // the Kochin functions of radiation and diffraction to round-off, with an odd and an even number of lid points
  BemOptions sym, full;
  full.use_symmetry = false;
  const SectionGeometry box{{polygon({{-1.0, 0.0}, {-1.0, -0.8}, {1.0, -0.8}, {1.0, 0.0}}, {20, 40, 20})}};
  for (const SectionGeometry& g : {semicircle(1.0, 60), box})
    for (int m : {5, 6}) {
      sym.interior_points = full.interior_points = m;
      for (double kr : {0.3, 1.1, 2.7}) {
        const double w = std::sqrt(kr * 9.81);
        const SectionHydrodynamics a = solve_section(g, w, sym), b = solve_section(g, w, full);
        const double pscale = b.radiation.potential.cwiseAbs().maxCoeff();
        EXPECT_LT((a.radiation.potential - b.radiation.potential).cwiseAbs().maxCoeff(), 1e-11 * pscale) << "KR " << kr << " M " << m;
        EXPECT_LT((a.radiation.added_mass - b.radiation.added_mass).cwiseAbs().maxCoeff(), 1e-11 * b.radiation.added_mass.cwiseAbs().maxCoeff());
        EXPECT_LT((a.radiation.damping - b.radiation.damping).cwiseAbs().maxCoeff(), 1e-11 * b.radiation.added_mass.cwiseAbs().maxCoeff() * w);
        for (int dir = 0; dir < 2; ++dir) {
          const SectionExcitation &ea = dir ? a.excitation_minus : a.excitation_plus, &eb = dir ? b.excitation_minus : b.excitation_plus;
          EXPECT_LT((ea.total - eb.total).cwiseAbs().maxCoeff(), 1e-11 * eb.total.cwiseAbs().maxCoeff());
          EXPECT_LT(std::abs(ea.kochin_plus - eb.kochin_plus) + std::abs(ea.kochin_minus - eb.kochin_minus),
                    1e-10 * (std::abs(eb.kochin_plus) + std::abs(eb.kochin_minus)));
        }
      }
    }
  // an asymmetric section takes the full path: identical bits either way
  const SectionGeometry asym{{polygon({{-1.0, 0.0}, {-0.6, -1.0}, {1.0, -0.6}, {1.0, 0.0}}, {20, 30, 16})}};
  EXPECT_EQ(solve_radiation(asym, 2.0, sym).potential, solve_radiation(asym, 2.0, full).potential);
}

}  // namespace
}  // namespace driftstrip
