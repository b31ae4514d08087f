// SPDX-License-Identifier: GPL-3.0-or-later
/// @file strip_test.cpp
/// Strip summation (STF 1970) and motions: bookkeeping tests with fake section data, physics
/// tests with the real 2D section BEM (/tmp/bem_proto).
#include "solver/motions/motions.h"
#include "solver/motions/roll_damping.h"
#include "solver/strip/station_hydrostatics.h"
#include "solver/strip/strip.h"
#include "tests/solver/hull_fixtures.h"

#include <gtest/gtest.h>

#include <array>
#include <tuple>
#include <cmath>
#include <cstdio>
#include <random>

namespace driftstrip {
namespace {

using test::fake_solution;
using test::random_matrix;

constexpr double kDeg = M_PI / 180.0;

/// Relative Frobenius difference. @param[in] a,b matrices
template <class A, class B>
double rel_diff(const A& a, const B& b) {
  return (a - b).norm() / std::max(a.norm(), 1e-300);
}

// ----------------------------------------------------------------------------------------------
// Bookkeeping with fake section coefficients
// ----------------------------------------------------------------------------------------------

/// A hull of random sectional coefficients on non-uniform stations (aft station nonzero: transom).
struct FakeHull {
  std::vector<StripStation> stations;
  std::vector<RadiationSolution> sections;
};

FakeHull fake_hull(double omega, bool symmetric, unsigned seed, bool pointed_stern = false) {
  std::mt19937 rng(seed);
  FakeHull h;
  const std::vector<double> xs{-1.3, -1.1, -0.6, -0.2, 0.35, 0.8, 1.05, 1.4};
  for (double x : xs) {
    StripStation st{x, test::trapezoid_section(0.2, 3)};
    const bool empty = (x == xs.back()) || (pointed_stern && x == xs.front());
    if (empty) st.geometry = {};
    h.stations.push_back(st);
    Eigen::Matrix3d a = random_matrix(rng, symmetric), b = random_matrix(rng, symmetric);
    h.sections.push_back(fake_solution(st.geometry, omega, a, b, rng));
  }
  return h;
}

TEST(StripBookkeeping, TrapezoidWeights) {
  const std::vector<double> x{-1.0, -0.7, 0.1, 0.5, 2.0};
  const auto w = trapezoid_weights(x);
  double s0 = 0, s1 = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    s0 += w[i];
    s1 += w[i] * x[i];
  }
  EXPECT_NEAR(s0, 3.0, 1e-15);                // Int_{-1}^{2} dx
  EXPECT_NEAR(s1, (4.0 - 1.0) / 2.0, 1e-15);  // Int x dx (trapezoid is exact for linear f)
}

TEST(StripBookkeeping, GenericRecipeReproducesStfTable1) {
  // Salvesen, Tuck & Faltinsen (1970) Table 1 as restated in docs/theory.md §3 (with transom terms
  // at x_A), against the generic recipe in strip.cpp. Sectional a, b random (symmetric).
  const double w = 1.7, u = 0.9;
  const FakeHull h = fake_hull(w, true, 7u);
  const StripCoefficients c = strip_coefficients(h.stations, h.sections, u);
  ASSERT_TRUE(c.transom_applied);
  std::vector<double> xs;
  for (const auto& s : h.stations) xs.push_back(s.x_m);
  const auto wt = trapezoid_weights(xs);
  // integrals Int x^p a_bc dx over the stations
  auto ia = [&](int p, int b, int cc) {
    double s = 0;
    for (std::size_t i = 0; i < xs.size(); ++i)
      if (!h.stations[i].geometry.pieces.empty()) s += wt[i] * std::pow(xs[i], p) * h.sections[i].added_mass(b, cc);
    return s;
  };
  auto ib = [&](int p, int b, int cc) {
    double s = 0;
    for (std::size_t i = 0; i < xs.size(); ++i)
      if (!h.stations[i].geometry.pieces.empty()) s += wt[i] * std::pow(xs[i], p) * h.sections[i].damping(b, cc);
    return s;
  };
  const double xa = xs.front();
  auto aA = [&](int b, int cc) { return h.sections.front().added_mass(b, cc); };
  auto bA = [&](int b, int cc) { return h.sections.front().damping(b, cc); };
  const double uw2 = u / (w * w), u2w2 = u * u / (w * w);
  const int SW = 0, HV = 1, RL = 2;  // 2D base modes
  const auto& A = c.added_mass;
  const auto& B = c.damping;
  const int s2 = index(Mode::Sway), s3 = index(Mode::Heave), s4 = index(Mode::Roll), s5 = index(Mode::Pitch),
            s6 = index(Mode::Yaw);
  const double tol = 1e-12;
  // vertical
  EXPECT_NEAR(A(s3, s3), ia(0, HV, HV) - uw2 * bA(HV, HV), tol);
  EXPECT_NEAR(B(s3, s3), ib(0, HV, HV) + u * aA(HV, HV), tol);
  EXPECT_NEAR(A(s3, s5), -ia(1, HV, HV) - uw2 * ib(0, HV, HV) + uw2 * xa * bA(HV, HV) - u2w2 * aA(HV, HV), tol);
  EXPECT_NEAR(B(s3, s5), -ib(1, HV, HV) + u * ia(0, HV, HV) - u * xa * aA(HV, HV) - u2w2 * bA(HV, HV), tol);
  EXPECT_NEAR(A(s5, s3), -ia(1, HV, HV) + uw2 * ib(0, HV, HV) + uw2 * xa * bA(HV, HV), tol);
  EXPECT_NEAR(B(s5, s3), -ib(1, HV, HV) - u * ia(0, HV, HV) - u * xa * aA(HV, HV), tol);
  EXPECT_NEAR(A(s5, s5), ia(2, HV, HV) + u2w2 * ia(0, HV, HV) - uw2 * xa * xa * bA(HV, HV) + u2w2 * xa * aA(HV, HV), tol);
  EXPECT_NEAR(B(s5, s5), ib(2, HV, HV) + u2w2 * ib(0, HV, HV) + u * xa * xa * aA(HV, HV) + u2w2 * xa * bA(HV, HV), tol);
  // lateral
  EXPECT_NEAR(A(s2, s2), ia(0, SW, SW) - uw2 * bA(SW, SW), tol);
  EXPECT_NEAR(B(s2, s2), ib(0, SW, SW) + u * aA(SW, SW), tol);
  EXPECT_NEAR(A(s2, s4), ia(0, SW, RL) - uw2 * bA(SW, RL), tol);
  EXPECT_NEAR(A(s4, s2), ia(0, SW, RL) - uw2 * bA(SW, RL), tol);
  EXPECT_NEAR(B(s2, s4), ib(0, SW, RL) + u * aA(SW, RL), tol);
  EXPECT_NEAR(A(s4, s4), ia(0, RL, RL) - uw2 * bA(RL, RL), tol);
  EXPECT_NEAR(B(s4, s4), ib(0, RL, RL) + u * aA(RL, RL), tol);
  EXPECT_NEAR(A(s2, s6), ia(1, SW, SW) + uw2 * ib(0, SW, SW) - uw2 * xa * bA(SW, SW) + u2w2 * aA(SW, SW), tol);
  EXPECT_NEAR(B(s2, s6), ib(1, SW, SW) - u * ia(0, SW, SW) + u * xa * aA(SW, SW) + u2w2 * bA(SW, SW), tol);
  EXPECT_NEAR(A(s6, s2), ia(1, SW, SW) - uw2 * ib(0, SW, SW) - uw2 * xa * bA(SW, SW), tol);
  EXPECT_NEAR(B(s6, s2), ib(1, SW, SW) + u * ia(0, SW, SW) + u * xa * aA(SW, SW), tol);
  EXPECT_NEAR(A(s4, s6), ia(1, SW, RL) + uw2 * ib(0, SW, RL) - uw2 * xa * bA(SW, RL) + u2w2 * aA(SW, RL), tol);
  EXPECT_NEAR(B(s4, s6), ib(1, SW, RL) - u * ia(0, SW, RL) + u * xa * aA(SW, RL) + u2w2 * bA(SW, RL), tol);
  EXPECT_NEAR(A(s6, s4), ia(1, SW, RL) - uw2 * ib(0, SW, RL) - uw2 * xa * bA(SW, RL), tol);
  EXPECT_NEAR(B(s6, s4), ib(1, SW, RL) + u * ia(0, SW, RL) + u * xa * aA(SW, RL), tol);
  EXPECT_NEAR(A(s6, s6), ia(2, SW, SW) + u2w2 * ia(0, SW, SW) - uw2 * xa * xa * bA(SW, SW) + u2w2 * xa * aA(SW, SW), tol);
  EXPECT_NEAR(B(s6, s6), ib(2, SW, SW) + u2w2 * ib(0, SW, SW) + u * xa * xa * aA(SW, SW) + u2w2 * xa * bA(SW, SW), tol);
  // asymmetric-section couplings follow the same patterns with the 2D cross terms, e.g.
  // A25 like A35 with a23, A63 like A62 with a23, A45 like A35 with a34:
  EXPECT_NEAR(A(s2, s5), -ia(1, SW, HV) - uw2 * ib(0, SW, HV) + uw2 * xa * bA(SW, HV) - u2w2 * aA(SW, HV), tol);
  EXPECT_NEAR(A(s6, s3), ia(1, SW, HV) - uw2 * ib(0, SW, HV) - uw2 * xa * bA(SW, HV), tol);
  EXPECT_NEAR(A(s4, s5), -ia(1, RL, HV) - uw2 * ib(0, RL, HV) + uw2 * xa * bA(RL, HV) - u2w2 * aA(RL, HV), tol);
  EXPECT_NEAR(B(s5, s6), -ib(2, HV, SW) - u2w2 * ib(0, HV, SW) - u * xa * xa * aA(HV, SW) - u2w2 * xa * bA(HV, SW), tol);
}

TEST(StripBookkeeping, TimmanNewmanWithoutTransomRandomSections) {
  // Timman & Newman (1962): A_jk(U) = A_kj(-U), B_jk(U) = B_kj(-U) without transom terms, for
  // every pair, when the sectional matrices are symmetric (2D reciprocity, docs/theory.md §2).
  const double w = 2.3, u = 1.3;
  const FakeHull h = fake_hull(w, false, 11u);  // unsymmetric input; the option symmetrizes
  StripOptions opt;
  opt.transom_terms = false;
  const StripCoefficients p = strip_coefficients(h.stations, h.sections, u, opt);
  const StripCoefficients m = strip_coefficients(h.stations, h.sections, -u, opt);
  EXPECT_FALSE(p.transom_applied);
  EXPECT_LT(rel_diff(p.added_mass, Matrix5d(m.added_mass.transpose())), 1e-12);
  EXPECT_LT(rel_diff(p.damping, Matrix5d(m.damping.transpose())), 1e-12);
  // with the transom terms the relation is broken, as expected (docs/theory.md §3)
  const StripCoefficients pt = strip_coefficients(h.stations, h.sections, u);
  const StripCoefficients mt = strip_coefficients(h.stations, h.sections, -u);
  EXPECT_GT(rel_diff(pt.added_mass, Matrix5d(mt.added_mass.transpose())), 1e-3);
}

TEST(StripBookkeeping, PointedSternHasNoTransom) {
  const FakeHull h = fake_hull(1.1, true, 5u, true);
  const StripCoefficients c = strip_coefficients(h.stations, h.sections, 1.0);
  EXPECT_FALSE(c.transom_applied);
  const StripCoefficients p = strip_coefficients(h.stations, h.sections, 1.0);
  const StripCoefficients m = strip_coefficients(h.stations, h.sections, -1.0);
  EXPECT_LT(rel_diff(p.added_mass, Matrix5d(m.added_mass.transpose())), 1e-12);
}

TEST(StripBookkeeping, StationOrderDoesNotMatter) {
  FakeHull h = fake_hull(1.4, true, 3u);
  const StripCoefficients c = strip_coefficients(h.stations, h.sections, 0.7);
  std::reverse(h.stations.begin(), h.stations.end());
  std::reverse(h.sections.begin(), h.sections.end());
  const StripCoefficients r = strip_coefficients(h.stations, h.sections, 0.7);
  EXPECT_LT(rel_diff(c.added_mass, r.added_mass), 1e-14);
  EXPECT_LT(rel_diff(c.damping, r.damping), 1e-14);
}

TEST(StripBookkeeping, RollAxisIsMovedToTheOrigin) {
  // The same physical section data given with the roll axis at (y_c, z_c): n4' = n4 - y_c n3 + z_c n2,
  // so a' = P^{-1} a P^{-T} with P from strip.cpp. The strip result must not change.
  std::mt19937 rng(21);
  const Eigen::Vector2d axis(0.03, -0.07);
  Eigen::Matrix3d p = Eigen::Matrix3d::Identity();
  p(2, 0) = -axis.y();
  p(2, 1) = axis.x();
  const Eigen::Matrix3d pinv = p.inverse();
  FakeHull h = fake_hull(1.9, true, 9u), g = h;
  for (std::size_t i = 0; i < g.sections.size(); ++i) {
    if (h.stations[i].geometry.pieces.empty()) continue;
    g.sections[i] = fake_solution(h.stations[i].geometry, 1.9, pinv * h.sections[i].added_mass * pinv.transpose(),
                                  pinv * h.sections[i].damping * pinv.transpose(), rng, axis);
    EXPECT_LT((roll_axis_of(g.sections[i]) - axis).norm(), 1e-12);
  }
  const StripCoefficients a = strip_coefficients(h.stations, h.sections, 0.5);
  const StripCoefficients b = strip_coefficients(g.stations, g.sections, 0.5);
  EXPECT_LT(rel_diff(a.added_mass, b.added_mass), 1e-12);
  EXPECT_LT(rel_diff(a.damping, b.damping), 1e-12);
}

TEST(StripBookkeeping, RejectsInconsistentInput) {
  FakeHull h = fake_hull(1.0, true, 1u);
  h.sections[2].omega_rad_s = 1.1;
  EXPECT_THROW(strip_coefficients(h.stations, h.sections, 0.0), std::invalid_argument);
  FakeHull k = fake_hull(1.0, true, 1u);
  k.sections.pop_back();
  EXPECT_THROW(strip_coefficients(k.stations, k.sections, 0.0), std::invalid_argument);
  FakeHull e = fake_hull(1.0, true, 1u);
  const WaveCondition wave = make_wave_condition(0.8, 1.0, M_PI, 9.81);  // omega_e != 1.0
  EXPECT_THROW(strip_excitation(e.stations, e.sections, wave), std::invalid_argument);
}

TEST(StripBookkeeping, RejectsDensityMismatch) {
  // The fake sections are consistent with rho = 1025; a strip run with fresh water must refuse.
  const FakeHull h = fake_hull(1.0, true, 1u);
  StripOptions fresh;
  fresh.rho_kg_m3 = 1000.0;
  EXPECT_NO_THROW(strip_coefficients(h.stations, h.sections, 0.0));
  EXPECT_THROW(strip_coefficients(h.stations, h.sections, 0.0, fresh), std::invalid_argument);
}

TEST(StripBookkeeping, DiffractionTransomTerm) {
  // strip.cpp derivation (6): the transom adds rho U w_j(x_A) D_b(x_A) with
  // D_b = -omega e^{-i k x cos chi} Int psi_b (i n_z + n_y sin chi) e^{k z - i k y sin chi} dl,
  // evaluated here independently from the aftmost section's potentials.
  const double rho = 1025, g = 9.81, omega = 1.3, u = 0.8, chi = 140 * kDeg;
  const WaveCondition w = make_wave_condition(omega, u, chi, g);
  const FakeHull h = fake_hull(w.omega_e_rad_s, true, 17u);
  StripOptions off;
  off.transom_terms = false;
  const WaveExcitation with = strip_excitation(h.stations, h.sections, w);
  const WaveExcitation without = strip_excitation(h.stations, h.sections, w, off);
  ASSERT_TRUE(with.transom_applied);
  const RadiationSolution& aft = h.sections.front();
  const double xa = h.stations.front().x_m, k = w.wave_number_1_m;
  Eigen::Vector3cd d = Eigen::Vector3cd::Zero();
  for (std::size_t p = 0; p < aft.panels.size(); ++p) {
    const Panel& pn = aft.panels[p];
    const Complex e = std::exp(Complex(k * pn.midpoint.y(), -k * pn.midpoint.x() * std::sin(chi)));
    for (int b = 0; b < 3; ++b)
      d(b) += aft.potential(static_cast<Eigen::Index>(p), b) * (Complex(0, pn.normal.y()) + pn.normal.x() * std::sin(chi)) * e *
              pn.length;
  }
  d *= -omega * std::exp(Complex(0, -k * xa * std::cos(chi)));
  Vector5cd expected;
  expected << rho * u * d(0), rho * u * d(1), rho * u * d(2), rho * u * (-xa) * d(1), rho * u * xa * d(0);
  EXPECT_LT((with.diffraction - without.diffraction - expected).norm(), 1e-12 * expected.norm());
  EXPECT_LT((with.froude_krylov - without.froude_krylov).norm(), 1e-15 * with.froude_krylov.norm());  // no FK transom term
}

TEST(StripBookkeeping, EncounterFrequency) {
  // omega_e = omega - k U cos chi, k = omega^2/g (project convention; docs/theory.md §1, beta = 0)
  const WaveCondition w = make_wave_condition(2.0, 1.5, 150 * kDeg, 9.81);
  EXPECT_NEAR(w.wave_number_1_m, 4.0 / 9.81, 1e-15);
  EXPECT_NEAR(w.omega_e_rad_s, 2.0 - 4.0 / 9.81 * 1.5 * std::cos(150 * kDeg), 1e-15);
}

TEST(StripBookkeeping, FroudeKrylovLongWaveLimitIsHydrostatic) {
  // k -> 0: FK3 -> rho g Int B dx = C33, FK5 -> -rho g Int x B dx = -C35... per unit A, and
  // FK4 -> rho g Int (Int_wl y dy) dx: the incident pressure rho g A over the waterplane.
  std::mt19937 rng(2);
  FakeHull h = fake_hull(1e-4, true, 4u);
  const double g = 9.81, rho = 1025;
  WaveCondition w = make_wave_condition(1e-4, 0.0, 130 * kDeg, g);
  const WaveExcitation f = strip_excitation(h.stations, h.sections, w);
  const HydrostaticData hd = hydrostatics_from_stations(h.stations, rho, g);
  EXPECT_NEAR(f.froude_krylov(index(Mode::Heave)).real(), rho * g * hd.waterplane_area_m2,
              1e-6 * rho * g * hd.waterplane_area_m2);
  EXPECT_NEAR(f.froude_krylov(index(Mode::Pitch)).real(), -rho * g * hd.int_x_dA_m3, 1e-6 * rho * g * hd.waterplane_area_m2);
  EXPECT_NEAR(f.froude_krylov(index(Mode::Roll)).real(), rho * g * hd.int_y_dA_m3, 1e-6 * rho * g * hd.waterplane_area_m2);
  EXPECT_NEAR(std::abs(f.froude_krylov(index(Mode::Sway))), 0.0, 1e-6 * rho * g * hd.waterplane_area_m2);
}

// ----------------------------------------------------------------------------------------------
// Physics with the real section BEM
// ----------------------------------------------------------------------------------------------

/// Fresh-water BEM options (Journee's tank) or sea water.
BemOptions bem_options(double rho) {
  BemOptions o;
  o.rho_kg_m3 = rho;
  o.g_m_s2 = 9.81;
  return o;
}

StripOptions strip_options(double rho) {
  StripOptions o;
  o.rho_kg_m3 = rho;
  o.g_m_s2 = 9.81;
  return o;
}

/// Everything needed to solve one hull in one wave.
struct HullCase {
  std::vector<StripStation> stations;
  MassProperties mass;
  HydrostaticData hydro;
  double rho = 1000;
};

/// Free-floating hull: m = rho V, G above B at z_G, radii of gyration kxx, kyy, kzz.
HullCase floating_case(std::vector<StripStation> st, double rho, double z_g, double kxx, double kyy, double kzz) {
  HullCase c;
  c.stations = std::move(st);
  c.rho = rho;
  c.hydro = hydrostatics_from_stations(c.stations, rho, 9.81);
  c.mass.mass_kg = rho * c.hydro.volume_m3;
  c.mass.cog_m = Eigen::Vector3d(c.hydro.centre_of_buoyancy_m.x(), c.hydro.centre_of_buoyancy_m.y(), z_g);
  c.mass.inertia_about_cog_kg_m2 = (c.mass.mass_kg * Eigen::Vector3d(kxx * kxx, kyy * kyy, kzz * kzz)).asDiagonal();
  return c;
}

/// Response of a hull in one wave (sections solved at omega_e).
struct Solved {
  StripCoefficients coef;
  WaveExcitation exc;
  MotionResponse resp;
};

/// @param[in] roll_fraction additional roll damping as a fraction of critical (FractionOfCriticalRollDamping)
Solved solve_case(const HullCase& c, double omega, double speed, double chi, double roll_fraction = 0.0,
                  const StripOptions* sopt_in = nullptr) {
  const WaveCondition w = make_wave_condition(omega, speed, chi, 9.81);
  const auto sections = solve_stations(c.stations, w.omega_e_rad_s, bem_options(c.rho));
  const StripOptions sopt = sopt_in ? *sopt_in : strip_options(c.rho);
  Solved s;
  s.coef = strip_coefficients(c.stations, sections, speed, sopt);
  s.exc = strip_excitation(c.stations, sections, w, sopt);
  const Matrix5d m = rigid_body_mass_matrix(c.mass), k = hydrostatic_restoring(c.hydro, c.mass);
  Matrix5d b = s.coef.damping;
  const int r = index(Mode::Roll);
  RollDampingContext ctx;
  ctx.c44_n_m = k(r, r);
  ctx.m44_kg_m2 = m(r, r);
  ctx.a44_kg_m2 = s.coef.added_mass(r, r);
  b(r, r) += FractionOfCriticalRollDamping(roll_fraction).b44(ctx);
  s.resp = solve_motions(m, s.coef.added_mass, b, k, s.exc.total, w);
  return s;
}

/// Prism of constant section between x = -L/2 and +L/2 (two stations): at zero speed and beam
/// seas the strip quantities are L times the 2D ones.
std::vector<StripStation> prism(const SectionGeometry& g, double length) { return {{-0.5 * length, g}, {0.5 * length, g}}; }

TEST(Strip, SectionalExcitationIsTheStripIntegrandPerUnitLength) {
  // A prism of constant section in beam seas has no phase along x, so its strip exciting force is its length
  // times the sectional force of one section (sway, heave, roll; zero speed): sectional_excitation is the strip
  // sum's integrand, not a second formula. At an oblique heading the two stations add their phases e^{-+ikL cos chi/2}.
  const double rho = 1025, w = 1.3, L = 2.0;
  const SectionGeometry g = test::trapezoid_section(1.0, 12);
  const RadiationSolution s = solve_radiation(g, w, bem_options(rho));
  for (double chi_deg : {90.0, 270.0, 150.0}) {
    const WaveCondition wave = make_wave_condition(w, 0.0, chi_deg * kDeg, 9.81);
    const SectionalExcitation e = sectional_excitation(g, s, wave, strip_options(rho));
    std::vector<StripStation> p = prism(g, L);
    for (auto& st : p) st.weight_m = 0.5 * L;  // the two stations stand for half the length each
    const WaveExcitation f = strip_excitation(p, {s, s}, wave, strip_options(rho));
    // two stations at -+L/2 with half the length each: the mean of e^{-+i k L cos chi / 2} = cos(k L cos chi / 2)
    const double kc = wave.wave_number_1_m * std::cos(wave.heading_rad) * 0.5 * L;
    for (int b = 0; b < 3; ++b)
      EXPECT_NEAR(std::abs(f.total(b) - L * std::cos(kc) * e.total(b)), 0.0, 1e-12 * std::abs(L * e.total(b)) + 1e-9)
          << "chi " << chi_deg << " mode " << b;
  }
}

TEST(SectionBem, PotentialsReproduceCoefficients) {
  // docs/theory.md §2 in the e^{+i w t} convention: a_kj = -rho Re Int psi_j n_k dl,
  // b_kj = rho w Im Int psi_j n_k dl (psi per unit velocity; derivation in strip.cpp (4)).
  // This pins the sign convention of the potentials that the diffraction force relies on.
  const double rho = 1025, w = 2.2;
  const SectionGeometry g = test::trapezoid_section(1.0, 12);
  const RadiationSolution s = solve_radiation(g, w, bem_options(rho));
  Eigen::Matrix3cd integ = Eigen::Matrix3cd::Zero();
  for (std::size_t p = 0; p < s.panels.size(); ++p)
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j)
        integ(k, j) += s.potential(static_cast<Eigen::Index>(p), j) * s.normal_velocity(static_cast<Eigen::Index>(p), k) *
                       s.panels[p].length;
  const Eigen::Matrix3d a = -rho * integ.real(), b = rho * w * integ.imag();
  std::printf("trapezoid K=%.3f: a =\n", w * w / 9.81);
  for (int i = 0; i < 3; ++i)
    std::printf("  %10.5f %10.5f %10.5f | %10.5f %10.5f %10.5f\n", s.added_mass(i, 0), s.added_mass(i, 1), s.added_mass(i, 2),
                a(i, 0), a(i, 1), a(i, 2));
  EXPECT_LT(rel_diff(s.added_mass, a), 1e-6);
  EXPECT_LT(rel_diff(s.damping, b), 1e-6);
  std::printf("section asymmetry |a - a^T|/|a| = %.2e, |b - b^T|/|b| = %.2e\n",
              (s.added_mass - s.added_mass.transpose()).norm() / s.added_mass.norm(),
              (s.damping - s.damping.transpose()).norm() / s.damping.norm());
}

TEST(SectionForces, TrapezoidPrismMatchesReferenceExcitation) {
  // docs/validation.md §3 [C] (independent reference panel method): asymmetric trapezoid
  // (-1,0) -> (-0.4,-1) -> (1,-1) -> (1,0), g = rho = 1, roll about (0,0). |X| per unit length for
  // the wave travelling to +y (our chi = +90 deg) and to -y (chi = -90 deg). A prism of length 1
  // at zero speed reduces the strip sums to the 2D section forces (FK + STF diffraction, which in
  // 2D at U = 0 is the exact Haskind-type diffraction force). This pins the diffraction sign, the
  // heading convention and the port/starboard bookkeeping.
  struct Ref {
    double k;
    std::array<double, 3> plus, minus;
  };
  const std::array<Ref, 3> refs{{{0.3, {1.058, 1.3733, 0.1343}, {1.1519, 1.1996, 0.2429}},
                                 {1.0, {1.1217, 1.0385, 0.0263}, {1.2659, 0.3794, 0.3352}},
                                 {2.0, {0.7969, 0.7002, 0.0551}, {0.8523, 0.1045, 0.2345}}}};
  BemOptions bo;
  bo.rho_kg_m3 = 1.0;
  bo.g_m_s2 = 1.0;
  StripOptions so;
  so.rho_kg_m3 = 1.0;
  so.g_m_s2 = 1.0;
  const auto st = prism(test::trapezoid_section(1.0, 40), 1.0);
  for (const Ref& r : refs) {
    const double w = std::sqrt(r.k);
    const auto sec = solve_stations(st, w, bo);
    for (int side = 0; side < 2; ++side) {
      const double chi = side == 0 ? 90 * kDeg : -90 * kDeg;
      const WaveExcitation f = strip_excitation(st, sec, make_wave_condition(w, 0.0, chi, 1.0), so);
      const auto& ref = side == 0 ? r.plus : r.minus;
      const Mode modes[3] = {Mode::Sway, Mode::Heave, Mode::Roll};
      for (int m = 0; m < 3; ++m) {
        const double got = std::abs(f.total(index(modes[m])));
        std::printf("trapezoid K=%.1f wave to %cy %-5s |X| = %.4f  reference %.4f\n", r.k, side == 0 ? '+' : '-',
                    mode_name(modes[m]), got, ref[m]);
        // 4-digit reference; 1 % of the largest force of that wave plus the reference's rounding
        EXPECT_NEAR(got, ref[m], 0.01 * std::max({ref[0], ref[1], ref[2]}) + 5e-5);
      }
    }
  }
}

TEST(SectionForces, StfDiffractionEqualsDirectBeamSeaDiffraction) {
  // At U = 0 in beam seas the STF diffraction (Green's identity with the radiation potentials,
  // strip.cpp (6)) must equal the directly solved 2D diffraction force of the BEM
  // (solve_beam_diffraction, an extension beyond the brief's API), complex amplitude including the
  // phase: this checks the incident-potential, pressure and heading conventions independently.
  const double rho = 1025, g = 9.81;
  const SectionGeometry sec = test::trapezoid_section(0.8, 40);
  const auto st = prism(sec, 1.0);
  for (double w : {1.5, 3.0, 4.5}) {
    const auto sols = solve_stations(st, w, bem_options(rho));
    for (int dir : {+1, -1}) {
      const WaveExcitation f = strip_excitation(st, sols, make_wave_condition(w, 0.0, dir * 90 * kDeg, g), strip_options(rho));
      const SectionExcitation d = solve_beam_diffraction(sec, w, dir, bem_options(rho));
      const Eigen::Vector3cd mine(f.total(0), f.total(1), f.total(2));
      const Eigen::Vector3cd mine_fk(f.froude_krylov(0), f.froude_krylov(1), f.froude_krylov(2));
      std::printf("w=%.1f dir %+d: |strip - direct| / |direct| total %.2e, FK %.2e\n", w, dir,
                  (mine - d.total).norm() / d.total.norm(), (mine_fk - d.froude_krylov).norm() / d.froude_krylov.norm());
      EXPECT_LT((mine - d.total).norm(), 2e-3 * d.total.norm());  // BEM identities hold to ~1e-3 (docs/validation.md §3)
      EXPECT_LT((mine_fk - d.froude_krylov).norm(), 2e-3 * d.froude_krylov.norm());
    }
  }
}

TEST(SectionForces, EnergyAndHaskindIdentityAsymmetricSection) {
  // docs/theory.md §2: B_jj = w (|X_j(beta=0)|^2 + |X_j(beta=pi)|^2) / (2 rho g^2 zeta_a^2) for an
  // asymmetric 2D body (Haskind 2D, both incidence sides), here chi = +-90 deg on a unit prism.
  const double rho = 1025, g = 9.81;
  const auto st = prism(test::trapezoid_section(0.8, 40), 1.0);
  for (double w : {1.5, 3.0, 4.5}) {
    const auto sec = solve_stations(st, w, bem_options(rho));
    const WaveExcitation fp = strip_excitation(st, sec, make_wave_condition(w, 0.0, 90 * kDeg, g), strip_options(rho));
    const WaveExcitation fm = strip_excitation(st, sec, make_wave_condition(w, 0.0, -90 * kDeg, g), strip_options(rho));
    for (Mode m : {Mode::Sway, Mode::Heave, Mode::Roll}) {
      const int b = index(m);
      const double haskind = w * (std::norm(fp.total(b)) + std::norm(fm.total(b))) / (2 * rho * g * g);
      const double direct = sec[0].damping(b, b);
      std::printf("w=%.1f %-5s b = %.6g  Haskind %.6g  rel %.2e\n", w, mode_name(m), direct, haskind,
                  (haskind - direct) / direct);
      EXPECT_NEAR(haskind, direct, 2e-3 * direct);  // docs/validation.md §3: identities to about 1e-3
    }
  }
}

TEST(SectionForces, SemicirclePrismMatchesReference) {
  // docs/validation.md §3 [C]: semicircle, |X3|/(rho g zeta_a B) and |X2|/(rho g zeta_a K A),
  // A = pi R^2 / 2, B = 2R, at omega* = omega sqrt(R/g) = 0.5 and 1.0.
  const double rho = 1025, g = 9.81, r = 1.0;
  const auto st = prism(test::semicircle_section(r, 80), 1.0);
  const double area = M_PI * r * r / 2;
  for (auto [ws, x3ref, x2ref] : {std::tuple{0.5, 0.6992, 1.9515}, std::tuple{1.0, 0.3945, 0.6897}}) {
    const double w = ws * std::sqrt(g / r), k = w * w / g;
    const auto sec = solve_stations(st, w, bem_options(rho));
    const WaveExcitation f = strip_excitation(st, sec, make_wave_condition(w, 0.0, 90 * kDeg, g), strip_options(rho));
    const double x3 = std::abs(f.total(index(Mode::Heave))) / (rho * g * 2 * r);
    const double x2 = std::abs(f.total(index(Mode::Sway))) / (rho * g * k * area);
    std::printf("semicircle w*=%.1f |X3|* = %.4f (ref %.4f)  |X2|* = %.4f (ref %.4f)\n", ws, x3, x3ref, x2, x2ref);
    EXPECT_NEAR(x3, x3ref, 0.01 * x3ref);  // 1-2 % suggested for an 80-panel BEM (docs/validation.md §3)
    EXPECT_NEAR(x2, x2ref, 0.01 * x2ref);
    // Roll about the centre O: for the exact semicircle all normals pass through O and the moment
    // vanishes (docs/validation.md §3). On the inscribed polygon the normals pass through O only at the
    // panel midpoints; r x n = s (linear along each panel), so the exactly integrated Froude-Krylov
    // roll moment of the polygon is O(h^2): check that it is small and halves the panel length
    // -> quarter the moment (the diffraction part uses midpoint normals and psi_4 = 0 there).
    const auto st2 = prism(test::semicircle_section(r, 160), 1.0);
    const auto sec2 = solve_stations(st2, w, bem_options(rho));
    const WaveExcitation f2 = strip_excitation(st2, sec2, make_wave_condition(w, 0.0, 90 * kDeg, g), strip_options(rho));
    const double m80 = std::abs(f.total(index(Mode::Roll))), m160 = std::abs(f2.total(index(Mode::Roll)));
    const double ref = std::abs(f.total(index(Mode::Heave))) * r;
    std::printf("   roll moment / (|X3| R): 80 panels %.2e, 160 panels %.2e (ratio %.2f)\n", m80 / ref, m160 / ref, m80 / m160);
    EXPECT_LT(m80, std::pow(M_PI / 80, 2) * ref);  // O(h^2) with h/R = pi/80 the panel angle
    EXPECT_NEAR(m80 / m160, 4.0, 0.2);
  }
}

TEST(StripPhysics, TimmanNewmanBoxAndAsymmetricBarge) {
  // Timman & Newman (1962), J. Ship Res. 5(4): without transom terms A_jk(U) = A_kj(-U) and
  // B_jk(U) = B_kj(-U) (docs/theory.md §3, 4 item 9), for every pair, with real section data.
  const double rho = 1025, u = 1.2, w = 3.1;
  StripOptions so = strip_options(rho);
  so.transom_terms = false;
  for (int shape = 0; shape < 2; ++shape) {
    const SectionGeometry g = shape == 0 ? test::box_section(0.5, 0.2, 8) : test::trapezoid_section(0.25, 10);
    // non-uniform stations and a varying section scale: a hull that is not fore-aft symmetric
    std::vector<StripStation> st;
    for (int i = 0; i < 13; ++i) {
      const double t = double(i) / 12;
      const double x = -1.5 + 3.0 * t * t * (3 - 2 * t) * 0.6 + 1.2 * t;
      SectionGeometry gi = g;
      const double scale = 0.6 + 0.4 * std::sin(M_PI * (0.2 + 0.7 * t));
      for (auto& p : gi.pieces)
        for (auto& q : p.points) q *= scale;
      st.push_back({x, gi});
    }
    const auto sec = solve_stations(st, w, bem_options(rho));
    const StripCoefficients p = strip_coefficients(st, sec, u, so), m = strip_coefficients(st, sec, -u, so);
    const double ea = rel_diff(p.added_mass, Matrix5d(m.added_mass.transpose()));
    const double eb = rel_diff(p.damping, Matrix5d(m.damping.transpose()));
    std::printf("%s barge: Timman-Newman residual A %.2e, B %.2e; A23 = %.3e (A33 = %.3e)\n", shape == 0 ? "box" : "asymmetric",
                ea, eb, p.added_mass(0, 1), p.added_mass(1, 1));
    EXPECT_LT(ea, 1e-12);
    EXPECT_LT(eb, 1e-12);
    // without symmetrizing, the pairs built on one 2D matrix entry (35/53, 26/62, 55, 66) still
    // satisfy it exactly; the others only to the BEM's reciprocity error (reported).
    StripOptions raw = so;
    raw.symmetrize_section_coefficients = false;
    const StripCoefficients pr = strip_coefficients(st, sec, u, raw), mr = strip_coefficients(st, sec, -u, raw);
    const int h = index(Mode::Heave), pt = index(Mode::Pitch), s = index(Mode::Sway), y = index(Mode::Yaw);
    EXPECT_NEAR(pr.added_mass(h, pt), mr.added_mass(pt, h), 1e-12 * std::abs(pr.added_mass(h, pt)));
    EXPECT_NEAR(pr.damping(s, y), mr.damping(y, s), 1e-12 * std::abs(pr.damping(s, y)));
    std::printf("   unsymmetrized sections: Timman-Newman residual A %.2e, B %.2e\n",
                rel_diff(pr.added_mass, Matrix5d(mr.added_mass.transpose())),
                rel_diff(pr.damping, Matrix5d(mr.damping.transpose())));
    if (shape == 1) {
      EXPECT_GT(std::abs(p.added_mass(0, 1)), 1e-3 * p.added_mass(1, 1));  // A23 exists for asymmetric sections
    }
  }
}

/// Classic Wigley hull, L = 3 m, B = 0.3 m, d = 0.1875 m (the brief's long-wave hull).
std::vector<StripStation> wigley_classic(int n = 41, int panels = 30) {
  return test::wigley_hull(3.0, 0.3, 0.1875, 0.0, n, panels);
}

/// Free-floating classic Wigley with a low G (z_G = -0.10 m: GM = 0.071 m, roll natural frequency
/// about 6.5 rad/s, well above the long-wave frequencies ~1 rad/s), kxx = 0.35 B, kyy = kzz = 0.25 L.
HullCase wigley_long_wave_case() { return floating_case(wigley_classic(), 1025.0, -0.10, 0.105, 0.75, 0.75); }

using Vector5d = Eigen::Matrix<double, 5, 1>;

/// Section area of a station. @param[in] s station
double test_section_area(const StripStation& s) { return section_properties(s.geometry).area_m2; }

/// |RAO| minus its long-wave limit (docs/validation.md §4 item 2) per mode; roll excluded (0).
/// @param[in] rao RAOs @param[in] s |sin chi| @param[in] c |cos chi|
Vector5d motion_deviation(const Vector5cd& rao, double s, double c) {
  Vector5d d;
  d << std::abs(rao(0)) - s, std::abs(rao(1)) - 1.0, 0.0, std::abs(rao(3)) - c, std::abs(rao(4)) - s * c;
  return d;
}

/// Displaced-water radius of gyration about the midship vertical: sqrt(Int x^2 S(x) dx / V).
double displaced_water_gyradius(const std::vector<StripStation>& st) {
  std::vector<double> xs;
  for (const auto& s : st) xs.push_back(s.x_m);
  const auto w = trapezoid_weights(xs);
  double ix = 0, v = 0;
  for (std::size_t i = 0; i < st.size(); ++i) {
    const double a = test_section_area(st[i]);
    ix += w[i] * xs[i] * xs[i] * a;
    v += w[i] * a;
  }
  return std::sqrt(ix / v);
}

TEST(StripPhysics, LongWavesHeadSeas) {
  // docs/validation.md §4 item 1: head seas, any speed, heave -> 1 and pitch/(kA) -> 1; at lambda/L = 20
  // within 2 % (heave) and 3 % (pitch).
  // Sharper, derived for this strip formulation at U = 0 (k -> 0, fore-aft symmetric hull):
  // F5 -> -i k rho g Int x^2 B dx (FK; the diffraction and inertia terms are O(k^2)), so
  // pitch/(kA) -> P_inf = Int x^2 dA / (Int x^2 dA + V (z_B - z_G)) (C55 of motions.cpp; strip
  // theory drops the n1 part of n5 = z n1 - x n3 that would cancel V (z_B - z_G)). With speed the
  // STF terms -w^2 (U^2/w^2) A33^0 and i w (U^2/w^2) B33^0 stay O(1) as w -> 0 (A33^0 even grows
  // like log(1/w)), so the limit is only approached to O(U^2 A33^0 / C55), about 1-2 % at Fn = 0.3.
  const HullCase c = wigley_long_wave_case();
  const double p_inf =
      c.hydro.int_x2_dA_m4 / (c.hydro.int_x2_dA_m4 + c.hydro.volume_m3 * (c.hydro.centre_of_buoyancy_m.z() - c.mass.cog_m.z()));
  for (double fn : {0.0, 0.2, 0.3}) {
    const double u = fn * std::sqrt(9.81 * 3.0);
    for (double lr : {10.0, 20.0, 100.0}) {
      const double omega = std::sqrt(9.81 * 2 * M_PI / (lr * 3.0));
      const Solved s = solve_case(c, omega, u, 180 * kDeg);
      const Vector5cd rao = s.resp.rao();
      const double h = std::abs(rao(index(Mode::Heave))), p = std::abs(rao(index(Mode::Pitch)));
      std::printf("long waves head seas Fn=%.1f lambda/L=%5.1f: heave %.4f pitch/kA %.4f (U=0 strip limit %.4f)\n", fn, lr, h, p,
                  p_inf);
      if (lr == 20.0) {
        EXPECT_NEAR(h, 1.0, 0.02);
        EXPECT_NEAR(p, 1.0, 0.03);
      }
      if (lr == 100.0 && fn == 0.0) {
        EXPECT_NEAR(h, 1.0, 1e-3);
        EXPECT_NEAR(p, p_inf, 2e-3);
      }
    }
  }
}

TEST(StripPhysics, LongWavesZeroSpeedHeadings) {
  // docs/validation.md §4 item 2 (zero speed, heading chi): heave -> 1, sway/A -> |sin chi|,
  // pitch/(kA) -> |cos chi|, yaw/(kA) -> |sin chi cos chi|, at lambda/L = 20 within 2 % (heave,
  // sway) and 3 % (pitch, yaw). Sway and yaw have no restoring, so the hull follows the water
  // particles only with the displaced water's inertia: derived here, yaw/(kA) -> |sin chi cos chi|
  // (rho Int x^2 S dx + A66) / (m kzz^2 + A66); hence kzz (and kyy) = displaced-water gyradius.
  // Roll is far below resonance only for longer waves (LongWavesBeamSeasRoll).
  // Second part: with z_G = z_B as well (P_inf = 1) the deviations are O(k): at lambda/L = 200
  // they must be about 1/10 of those at lambda/L = 20.
  const std::vector<StripStation> st = wigley_classic();
  const double kfl = displaced_water_gyradius(st);
  const HullCase c = floating_case(st, 1025.0, -0.10, 0.105, kfl, kfl);
  for (double chi_deg : {90.0, 120.0, 135.0, 150.0, 180.0}) {
    const double chi = chi_deg * kDeg;
    const double omega = std::sqrt(9.81 * 2 * M_PI / (20.0 * 3.0));
    const Vector5cd rao = solve_case(c, omega, 0.0, chi).resp.rao();
    const double sw = std::abs(rao(index(Mode::Sway))), hv = std::abs(rao(index(Mode::Heave))),
                 rl = std::abs(rao(index(Mode::Roll))), pt = std::abs(rao(index(Mode::Pitch))),
                 yw = std::abs(rao(index(Mode::Yaw)));
    const double s = std::abs(std::sin(chi)), co = std::abs(std::cos(chi));
    std::printf(
        "long waves U=0 chi=%5.1f: sway %.4f (|sin| %.4f) heave %.4f roll/kA %.4f pitch/kA %.4f (|cos| %.4f) yaw/kA %.4f "
        "(%.4f)\n",
        chi_deg, sw, s, hv, rl, pt, co, yw, s * co);
    EXPECT_NEAR(hv, 1.0, 0.02);
    EXPECT_NEAR(sw, s, 0.02);
    EXPECT_NEAR(pt, co, 0.03);
    EXPECT_NEAR(yw, s * co, 0.03);
  }
  const HullCase f = floating_case(st, 1025.0, c.hydro.centre_of_buoyancy_m.z(), 0.105, kfl, kfl);
  for (double chi_deg : {90.0, 135.0, 180.0}) {
    const double chi = chi_deg * kDeg, s = std::abs(std::sin(chi)), co = std::abs(std::cos(chi));
    const Vector5d dev20 = motion_deviation(solve_case(f, std::sqrt(9.81 * 2 * M_PI / 60.0), 0.0, chi).resp.rao(), s, co);
    const Vector5d dev200 = motion_deviation(solve_case(f, std::sqrt(9.81 * 2 * M_PI / 600.0), 0.0, chi).resp.rao(), s, co);
    for (Mode m : {Mode::Sway, Mode::Heave, Mode::Pitch, Mode::Yaw}) {
      const int j = index(m);
      std::printf("  z_G = z_B chi=%5.1f %-5s deviation lambda/L=20: %+.2e  200: %+.2e\n", chi_deg, mode_name(m), dev20(j),
                  dev200(j));
      EXPECT_LT(std::abs(dev200(j)), 0.15 * std::abs(dev20(j)) + 2e-5) << mode_name(m);
    }
  }
}

TEST(StripPhysics, SymmetricHullHeadSeasHasNoLateralMotion) {
  // Port/starboard symmetric hull in head seas: sway, roll, yaw vanish by symmetry (docs/validation.md §4
  // item 3 with the roles of the planes exchanged); the only asymmetry left is sin(180 deg) = 1.2e-16.
  const HullCase c = wigley_long_wave_case();
  for (double fn : {0.0, 0.3}) {
    const Solved s = solve_case(c, std::sqrt(9.81 * 2 * M_PI / 3.6), fn * std::sqrt(9.81 * 3.0), 180 * kDeg);
    const Vector5cd rao = s.resp.rao();
    const double h = std::abs(rao(index(Mode::Heave)));
    for (Mode m : {Mode::Sway, Mode::Roll, Mode::Yaw}) {
      std::printf("head seas Fn=%.1f %s/heave = %.2e\n", fn, mode_name(m), std::abs(rao(index(m))) / h);
      EXPECT_LT(std::abs(rao(index(m))), 1e-10 * h);
    }
    EXPECT_LT(std::abs(s.coef.added_mass(index(Mode::Sway), index(Mode::Heave))), 1e-10 * s.coef.added_mass(1, 1));
    EXPECT_LT(std::abs(s.coef.added_mass(index(Mode::Roll), index(Mode::Pitch))), 1e-10 * s.coef.added_mass(1, 1));
  }
}

TEST(StripPhysics, BeamSeasForeAftSymmetricHullHasNoPitchOrYaw) {
  // docs/validation.md §4 item 3: beam seas, U = 0, fore-aft symmetric hull: pitch = yaw = 0.
  const HullCase c = wigley_long_wave_case();
  const Solved s = solve_case(c, std::sqrt(9.81 * 2 * M_PI / 3.0), 0.0, 90 * kDeg);
  const Vector5cd rao = s.resp.rao();
  const double h = std::abs(rao(index(Mode::Heave)));
  for (Mode m : {Mode::Pitch, Mode::Yaw}) {
    std::printf("beam seas U=0 %s/heave = %.2e\n", mode_name(m), std::abs(rao(index(m))) / h);
    EXPECT_LT(std::abs(rao(index(m))), 1e-10 * h);
  }
}

TEST(StripPhysics, MirroredAsymmetricHullMirrorsTheResponse) {
  // Port/starboard bookkeeping: mirroring every section (y -> -y) and the heading (chi -> -chi)
  // must leave heave and pitch unchanged and flip the sign of sway, roll and yaw
  // (docs/validation.md §3 mirror test, 4 item 5), with speed and transom terms on.
  std::vector<StripStation> st, mst;
  for (double x : test::symmetric_stations(2.0, 11)) {
    const double sc = 0.5 + 0.5 * std::cos(0.5 * M_PI * x);
    SectionGeometry g = test::trapezoid_section(0.15 * sc, 8);
    if (x == 1.0) g = {};  // pointed bow, transom stern
    st.push_back({x, g});
    mst.push_back({x, test::mirrored(g)});
  }
  HullCase a = floating_case(st, 1025, -0.05, 0.08, 0.5, 0.5);
  HullCase b = floating_case(mst, 1025, -0.05, 0.08, 0.5, 0.5);
  EXPECT_NEAR(a.hydro.centre_of_buoyancy_m.y(), -b.hydro.centre_of_buoyancy_m.y(), 1e-15);
  const double w = 4.0, u = 0.6;
  for (double chi : {150 * kDeg, 100 * kDeg}) {
    const Solved sa = solve_case(a, w, u, chi), sb = solve_case(b, w, u, -chi);
    const Vector5cd ra = sa.resp.rao(), rb = sb.resp.rao();
    const double scale = ra.norm();
    for (Mode m : kAllModes) {
      const double sign = (m == Mode::Heave || m == Mode::Pitch) ? 1.0 : -1.0;
      EXPECT_LT(std::abs(ra(index(m)) - sign * rb(index(m))), 1e-9 * scale) << mode_name(m);
    }
    std::printf("mirror chi=%.0f: |sway| %.4f |roll/kA| %.4f |yaw/kA| %.4f\n", chi / kDeg, std::abs(ra(0)), std::abs(ra(2)),
                std::abs(ra(4)));
    EXPECT_GT(std::abs(ra(index(Mode::Roll))), 1e-3);
  }
}

TEST(StripPhysics, SolverRollAxisDoesNotMatter) {
  // The BEM's roll axis is recovered from normal_velocity and moved to the origin (strip.cpp):
  // a solution with the roll axis at (0.01, -0.05) must give the same 3D results.
  const HullCase c = wigley_long_wave_case();
  const WaveCondition w = make_wave_condition(5.0, 0.5, 135 * kDeg, 9.81);
  BemOptions shifted = bem_options(c.rho);
  shifted.roll_axis_m = Eigen::Vector2d(0.01, -0.05);
  const auto s0 = solve_stations(c.stations, w.omega_e_rad_s, bem_options(c.rho));
  const auto s1 = solve_stations(c.stations, w.omega_e_rad_s, shifted);
  const StripOptions so = strip_options(c.rho);
  const StripCoefficients c0 = strip_coefficients(c.stations, s0, w.speed_m_s, so);
  const StripCoefficients c1 = strip_coefficients(c.stations, s1, w.speed_m_s, so);
  EXPECT_LT(rel_diff(c0.added_mass, c1.added_mass), 1e-9);
  EXPECT_LT(rel_diff(c0.damping, c1.damping), 1e-9);
  const WaveExcitation f0 = strip_excitation(c.stations, s0, w, so), f1 = strip_excitation(c.stations, s1, w, so);
  EXPECT_LT((f0.total - f1.total).norm(), 1e-9 * f0.total.norm());
}

TEST(StripPhysics, LongWavesBeamSeasRoll) {
  // docs/validation.md §4 item 2: roll/(kA) -> |sin chi| far below roll resonance. Quasi-statically the
  // roll is amplified by about 1/(1 - (w/w_n)^2); with w_n ~ 6.5 rad/s this is < 1.3 % for
  // lambda/L >= 20. Tolerance 3 %.
  const HullCase c = wigley_long_wave_case();
  for (double lr : {20.0, 40.0}) {
    const double omega = std::sqrt(9.81 * 2 * M_PI / (lr * 3.0));
    const Solved s = solve_case(c, omega, 0.0, 90 * kDeg);
    const double roll = std::abs(s.resp.rao()(index(Mode::Roll)));
    std::printf("long waves beam seas lambda/L=%.0f: roll/kA %.4f sway %.4f heave %.4f\n", lr, roll, std::abs(s.resp.rao()(0)),
                std::abs(s.resp.rao()(1)));
    EXPECT_NEAR(roll, 1.0, 0.03);
  }
}

TEST(StripPhysics, RollNaturalPeriodOfWigley) {
  // Closed form T = 2 pi sqrt((m kxx^2 + A44)/(rho g V GM)) versus the roll resonance of the EOM,
  // beam seas, U = 0, 2 % of critical added. The exact algebraic check (roll decoupled) is
  // motions_test RollNaturalPeriodClosedForm. On a real hull roll about G still couples with sway
  // (A24(G) = A24 + z_G A22 != 0) and sway is heavily wave-damped near the roll frequency
  // (B22 ~ w (m + A22)), so the resonance must lie between the two limits of the sway-roll
  // system: sway held (w^2 = C44 / (M44 + A44), about the origin) and sway free and undamped
  // (w^2 = C44 / (M44 + A44 - (M24 + A24)^2 / (M22 + A22))). The closed form with A44 referred to
  // G lies between them too; the numbers are reported (NOTES.md).
  const HullCase c = wigley_long_wave_case();
  auto roll_rao = [&](double w) { return std::abs(solve_case(c, w, 0.0, 90 * kDeg, 0.02).resp.rao()(index(Mode::Roll))); };
  double lo = 4.0, hi = 9.0;
  const double gr = (std::sqrt(5.0) - 1) / 2;
  double m1 = hi - gr * (hi - lo), m2 = lo + gr * (hi - lo), f1 = roll_rao(m1), f2 = roll_rao(m2);
  for (int it = 0; it < 30; ++it) {
    if (f1 > f2) {
      hi = m2;
      m2 = m1;
      f2 = f1;
      m1 = hi - gr * (hi - lo);
      f1 = roll_rao(m1);
    } else {
      lo = m1;
      m1 = m2;
      f1 = f2;
      m2 = lo + gr * (hi - lo);
      f2 = roll_rao(m2);
    }
  }
  const double w_peak = 0.5 * (lo + hi);
  const Solved s = solve_case(c, w_peak, 0.0, 90 * kDeg, 0.02);
  const Matrix5d mm = rigid_body_mass_matrix(c.mass), cc = hydrostatic_restoring(c.hydro, c.mass);
  const Matrix5d& a = s.coef.added_mass;
  const int sw = index(Mode::Sway), rl = index(Mode::Roll);
  const double zg = c.mass.cog_m.z();
  const double a44_g = a(rl, rl) + 2 * zg * a(sw, rl) + zg * zg * a(sw, sw);  // n4(G) = n4(O) + z_G n_y
  const double kxx2 = c.mass.inertia_about_cog_kg_m2(0, 0) / c.mass.mass_kg;
  const double gm = cc(rl, rl) / (c.rho * 9.81 * c.hydro.volume_m3);
  const double t_closed = 2 * M_PI * std::sqrt((c.mass.mass_kg * kxx2 + a44_g) / (c.rho * 9.81 * c.hydro.volume_m3 * gm));
  const double t_held = 2 * M_PI * std::sqrt((mm(rl, rl) + a(rl, rl)) / cc(rl, rl));
  const double i_free = mm(rl, rl) + a(rl, rl) - std::pow(mm(sw, rl) + a(sw, rl), 2) / (mm(sw, sw) + a(sw, sw));
  const double t_free = 2 * M_PI * std::sqrt(i_free / cc(rl, rl));
  const double t_peak = 2 * M_PI / w_peak;
  std::printf("Wigley roll: GM %.4f m; T peak %.4f s, closed form (A44 about G) %.4f s, sway held %.4f s, sway free %.4f s\n", gm,
              t_peak, t_closed, t_held, t_free);
  EXPECT_GT(t_peak, t_free);
  EXPECT_LT(t_peak, t_held);
  EXPECT_GT(t_closed, t_free);
  EXPECT_LT(t_closed, t_held);
}

TEST(StripPhysics, WigleyIIIAgainstJournee1992) {
  // Journee (1992), TU Delft report 909, as transcribed in docs/validation.md §4: Wigley III,
  // L = 3, B = 0.3, d = 0.1875, eta = (1 - zeta^2)(1 - xi^2)(1 + 0.2 xi^2), KG = 0.170 m,
  // kyy = 0.25 L, fresh water. Zero speed, head waves, heave z'' = z/A and theta'' = theta L/(2 pi A).
  // Assert only a loose band: |computed - measured| <= 0.15 (strip theory versus a model test at
  // zero speed, where the 3D end effects the strips ignore are largest; a 3D panel code reproduces
  // the table within 15 % heave and 25 % pitch, docs/validation.md §4).
  const double rho = 1000, length = 3.0;
  HullCase c = floating_case(test::wigley_hull(length, 0.3, 0.1875, 0.2, 41, 30), rho, 0.170 - 0.1875, 0.35 * 0.3, 0.25 * length,
                             0.25 * length);
  const double gm =
      hydrostatic_restoring(c.hydro, c.mass)(index(Mode::Roll), index(Mode::Roll)) / (rho * 9.81 * c.hydro.volume_m3);
  std::printf("Wigley III: V = %.5f m^3 (Journee 0.0780), Aw = %.4f m^2 (0.6240), z_B = %.4f m, GM_T = %.4f m\n",
              c.hydro.volume_m3, c.hydro.waterplane_area_m2, c.hydro.centre_of_buoyancy_m.z(), gm);
  const std::array<std::tuple<double, double, double>, 11> journee{{{0.417, 0.05, 0.12},
                                                                    {0.500, 0.07, 0.51},
                                                                    {0.550, 0.11, 0.14},
                                                                    {0.640, 0.22, 0.21},
                                                                    {0.750, 0.04, 0.33},
                                                                    {0.857, 0.19, 0.49},
                                                                    {1.000, 0.29, 0.57},
                                                                    {1.250, 0.45, 0.63},
                                                                    {1.500, 0.57, 0.57},
                                                                    {1.750, 0.67, 0.54},
                                                                    {2.000, 0.74, 0.50}}};
  std::printf(" lambda/L | z'' calc  Journee | theta'' calc  Journee\n");
  for (const auto& [lr, z_ref, th_ref] : journee) {
    const double omega = std::sqrt(9.81 * 2 * M_PI / (lr * length));
    const Solved s = solve_case(c, omega, 0.0, 180 * kDeg);
    const double z = std::abs(s.resp[Mode::Heave]);
    const double th = std::abs(s.resp[Mode::Pitch]) * length / (2 * M_PI);
    std::printf("  %6.3f  |  %6.3f   %5.2f   |  %6.3f      %5.2f\n", lr, z, z_ref, th, th_ref);
    if (lr >= 1.0) {
      EXPECT_NEAR(z, z_ref, 0.15) << "lambda/L " << lr;
      EXPECT_NEAR(th, th_ref, 0.15) << "lambda/L " << lr;
    }
  }
}

}  // namespace
}  // namespace driftstrip
