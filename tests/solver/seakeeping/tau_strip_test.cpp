// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of solver/seakeeping/tau_strip: the second drift method on SR108.
#include "solver/seakeeping/tau_strip.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "solver/pipeline/seakeeping_case.h"
#include "tests/solver/pipeline/sr108_test_case.h"

namespace driftstrip {
namespace {

struct Sr108 {
  SeakeepingCase sc = test::sr108_test_case();
};
const Sr108& sr108() {
  static const Sr108 s;
  return s;
}
double omega_of(double lambda_over_l) { return std::sqrt(9.81 * 2 * M_PI / (lambda_over_l * 175.0)); }

double scale_of(const Vector5cd& v) { return v.cwiseAbs().maxCoeff(); }

TauStripSolver tau_solver() {
  SeakeepingProblem own = make_problem(sr108().sc, 0.0);
  own.frequency_grid = 0;
  return TauStripSolver(std::move(own));
}

TEST(TauStrip, AtZeroSpeedTheDriftOnlyTurnsTheWaves) {
  // no cross-flow at U = 0: the hull's own sections in the wave at chi + beta (hull axes), the ordinary strip method's
  // answer there, and the travel-frame motions the hull-frame ones turned by -beta (at beta = 0 the method is the
  // ordinary strip method by construction: TauStripSolver::solve)
  SeakeepingProblem own = make_problem(sr108().sc, 0.0);
  own.frequency_grid = 0;
  SeakeepingSolver ordinary(own);
  TauStripSolver tau(own);
  const double U = 0.15 * std::sqrt(9.81 * 175);
  (void)U;
  for (double chi : {180.0, 90.0, 135.0}) {
    const ConditionResult o0 = ordinary.solve(0.0, chi + 5.0, omega_of(1.0)), t0 = tau.solve(5.0, 0.0, chi, omega_of(1.0));
    for (int j = 0; j < 5; ++j) EXPECT_EQ(o0.motion_hull(j), t0.motion_hull(j)) << "chi " << chi << " mode " << j;
    // the surge of G the rotations give (pitch z_G - yaw y_G, hull axes), in travel axes for the way back
    const double beta = 5.0 * M_PI / 180.0;
    const Eigen::Vector3d cog = make_problem(sr108().sc, 0.0).mass_travel.cog_m;
    const Complex surge_h = t0.motion_hull(index(Mode::Pitch)) * cog.z() - t0.motion_hull(index(Mode::Yaw)) * cog.y();
    const Complex surge_t = std::cos(beta) * surge_h + std::sin(beta) * t0.motion_hull(index(Mode::Sway));
    const Vector5cd back = travel_to_hull(t0.motion_travel, beta, surge_t);
    EXPECT_LT((back - t0.motion_hull).norm(), 1e-12 * t0.motion_hull.norm());
  }
  EXPECT_EQ(tau.cross_flow_solves(), 0);
}

TEST(TauStrip, TheHullMovesAcrossTheWavesAtItsDriftVelocity) {
  // beam seas relative to the track: the ship's velocity has no component along the waves, so omega_e = omega, which
  // holds in hull axes only with the lateral velocity U sin(beta) to port that the cross-flow W = -U sin(beta) is
  // the water's counterpart of (a flipped sign would give omega + k U sin 2 beta); head seas: omega + k U
  TauStripSolver tau = tau_solver();
  const double U = 0.275 * std::sqrt(9.81 * 175), w = omega_of(1.0), k = w * w / 9.81;
  EXPECT_NEAR(tau.solve(10.0, U, 90.0, w).omega_e_rad_s, w, 1e-12 * w);
  EXPECT_NEAR(tau.solve(10.0, U, 180.0, w).omega_e_rad_s, w + k * U, 1e-12 * w);
}

TEST(TauStrip, OvertakenWavesAreTheConjugateProblemAtTheAbsoluteEncounterFrequency) {
  // following and quartering seas with U cos chi > c: solved as the conjugate problem at |omega_e|. The Froude-Krylov
  // force does not depend on the speed, so the overtaken wave's, conjugated back, equals the zero-speed one of the same
  // wave (the ordinary strip method at chi + beta) to round-off; wrong if the heading flip or the conjugation were
  TauStripSolver tau = tau_solver();
  const double U = 8.0;
  for (double chi : {0.0, 30.0, 330.0})
    for (double w : {1.5, 1.9}) {
      const ConditionResult r = tau.solve(5.0, U, chi, w), z = tau.solve(5.0, 0.0, chi, w);
      ASSERT_TRUE(r.solved && z.solved) << r.note;
      ASSERT_TRUE(r.encounter_reversed) << "chi " << chi << " omega " << w;
      EXPECT_GT(r.omega_e_rad_s, 0.0);
      EXPECT_LT((r.froude_krylov_travel.conjugate() - z.froude_krylov_travel).norm(), 1e-9 * z.froude_krylov_travel.norm())
          << "chi " << chi << " omega " << w;
    }
}

TEST(TauStrip, OvertakenWavesUseTheSectionsAtTheAbsoluteEncounterFrequencyInTheSameStream) {
  // the conjugate problem is solved in the same cross-flow W (not -W): an overtaken wave and a beam-sea wave of the
  // same |omega_e| (chi = 90: omega_e = omega) at the same drift and speed share their sections, so their 3D added mass
  // and damping agree to round-off (in -W the sway-heave pair changed sign, a review measured 0.38)
  TauStripSolver tau = tau_solver();
  const double U = 8.0, beta = 5.0;
  for (double chi : {0.0, 30.0})
    for (double w : {1.5, 1.9}) {
      const ConditionResult r = tau.solve(beta, U, chi, w);
      ASSERT_TRUE(r.solved && r.encounter_reversed);
      const ConditionResult b = tau.solve(beta, U, 90.0, r.omega_e_rad_s);
      ASSERT_TRUE(b.solved && !b.encounter_reversed);
      EXPECT_LT((r.added_mass - b.added_mass).cwiseAbs().maxCoeff(), 1e-12 * b.added_mass.cwiseAbs().maxCoeff());
      EXPECT_LT((r.damping - b.damping).cwiseAbs().maxCoeff(), 1e-12 * b.damping.cwiseAbs().maxCoeff());
    }
}

TEST(TauStrip, OvertakenWavesTendToTheOrdinaryStripMethodsAsBetaVanishes) {
  // the incident wave of the conjugate problem (heading + pi, -omega) through the sections' diffraction: at beta = 1e-4
  // deg the overtaken waves' motions are the ordinary strip method's to the two discretisations' difference (direct
  // diffraction and interior points below the waterline against Haskind's form and points on it), measured below
  // 1e-2 of the largest response on these short waves (measured 4.1e-3); a wrong incident wave gave 2.5 (a review's mutants)
  TauStripSolver tau = tau_solver();
  SeakeepingProblem own = make_problem(sr108().sc, 0.0);
  own.frequency_grid = 0;
  SeakeepingSolver ordinary(std::move(own));
  const double U = 8.0;
  double worst = 0;
  for (double chi : {0.0, 30.0, 330.0})
    for (double w : {1.5, 1.9}) {
      const ConditionResult o = ordinary.solve(U, chi, w), t = tau.solve(1e-4, U, chi, w);
      ASSERT_TRUE(o.encounter_reversed && t.encounter_reversed);
      worst = std::max(worst, (o.motion_hull - t.motion_hull).cwiseAbs().maxCoeff() / scale_of(o.motion_hull));
    }
  std::printf("[ measured ] overtaken waves, beta 1e-4 deg against the ordinary strip method: %.2e\n", worst);
  EXPECT_LT(worst, 1e-2);
}

TEST(TauStrip, DriftRollDampingAgreesWithTheAsm) {
  // The ASM's strongest drift effect, the beam-sea roll damped by drift at speed, is sin^2(beta) (U / omega_e)^2 B33
  // (STF's pitch speed term seen by the hull's roll; validation.md section 13). The tau method gets it from the
  // sections' roll m-term W n_z with the convective pressure in Tuck's form, (W / omega_e)^2 B33 with W = U sin(beta):
  // the two methods' hull-frame potential roll damping at the roll resonance agree (measured within 2.5 % here); with
  // the convective pressure integrated directly the Neumann-Kelvin sections miss it (under a tenth of the ASM's)
  SeakeepingProblem own = make_problem(sr108().sc, 0.0);
  own.frequency_grid = 0;
  TauStripSolver tuck(own), direct(own, ConvectivePressure::Direct);
  const double U = 0.275 * std::sqrt(9.81 * 175), w = 0.345;
  const int roll = index(Mode::Roll);
  for (double beta : {5.0, 10.0}) {
    SeakeepingProblem p = make_problem(sr108().sc, beta);
    p.frequency_grid = 0;
    SeakeepingSolver asm_solver(std::move(p));
    const double b = beta * M_PI / 180.0;
    auto b44 = [&](const ConditionResult& r) { return travel_to_hull_matrix(r.damping, b)(roll, roll); };
    const double a = b44(asm_solver.solve(U, 90.0, w)), t = b44(tuck.solve(beta, U, 90.0, w)), d = b44(direct.solve(beta, U, 90.0, w));
    std::printf("[ measured ] beta %g: hull-frame B44 ASM %.4g, tau (Tuck) %.4g, tau (direct) %.4g\n", beta, a, t, d);
    EXPECT_NEAR(t / a, 1.0, 0.05) << "beta " << beta;
    EXPECT_LT(std::abs(d), 0.1 * a) << "beta " << beta;
  }
}

TEST(TauStrip, TheCriticalTauIsLeftUnsolvedWithANote) {
  // omega_e |W| / g = 1/4 exactly: the wave is reported unsolved, the run goes on
  TauStripSolver tau = tau_solver();
  const double U = 0.275 * std::sqrt(9.81 * 175), beta = 10.0, W = U * std::sin(beta * M_PI / 180.0);
  // head seas: omega_e = omega + omega^2 U / g = g / (4 W)
  const double we = 9.81 / (4 * W), w = (-1.0 + std::sqrt(1.0 + 4.0 * U * we / 9.81)) / (2.0 * U / 9.81);
  const ConditionResult r = tau.solve(beta, U, 180.0, w);
  EXPECT_FALSE(r.solved);
  EXPECT_NE(r.note.find("critical"), std::string::npos) << r.note;
}

TEST(TauStrip, MirrorSymmetryBetaChiAgainstMinusBetaMinusChi) {
  // the hull's own sections are symmetric: (beta, chi) and (-beta, -chi) are mirror images (W -> -W, chi_h -> -chi_h),
  // so the hull-frame amplitudes agree (sway, roll, yaw change sign)
  TauStripSolver tau = tau_solver();
  const double U = 0.275 * std::sqrt(9.81 * 175);
  for (double beta : {5.0, 10.0})
    for (double chi : {180.0, 90.0, 135.0})
      for (double r : {0.6, 1.2}) {
        const ConditionResult a = tau.solve(beta, U, chi, omega_of(r)), b = tau.solve(-beta, U, std::fmod(360.0 - chi, 360.0), omega_of(r));
        ASSERT_TRUE(a.solved && b.solved) << a.note;
        for (int j = 0; j < 5; ++j)
          EXPECT_NEAR(std::abs(a.motion_hull(j)), std::abs(b.motion_hull(j)), 1e-8 * scale_of(a.motion_hull))
              << "beta " << beta << " chi " << chi << " lambda/L " << r << " mode " << j;
      }
  EXPECT_GT(tau.cross_flow_solves(), 0);
}

TEST(TauStrip, SmallDriftTendsToTheOrdinaryStripMethod) {
  // beta -> 0: the cross-flow W = -U sin beta -> 0 and the solution tends to the ordinary strip method's; it differs at
  // beta -> 0+ by the two discretisations of the same limit only (diffraction solved directly instead of Haskind's form,
  // the interior points 2 % of the beam below the waterline: theory.md section 11), measured below 2e-3 of the largest
  // response
  TauStripSolver tau = tau_solver();
  SeakeepingProblem own = make_problem(sr108().sc, 0.0);
  own.frequency_grid = 0;
  SeakeepingSolver ordinary(std::move(own));
  const double U = 0.15 * std::sqrt(9.81 * 175);
  double worst = 0;
  for (double chi : {180.0, 90.0, 135.0})
    for (double r : {0.5, 1.0, 1.5}) {
      const ConditionResult o = ordinary.solve(U, chi, omega_of(r)), t = tau.solve(1e-4, U, chi, omega_of(r));
      worst = std::max(worst, (o.motion_hull - t.motion_hull).cwiseAbs().maxCoeff() / scale_of(o.motion_hull));
    }
  std::printf("[ measured ] beta 1e-4 deg against the ordinary strip method: %.2e of the largest response\n", worst);
  EXPECT_LT(worst, 2e-3);
}

TEST(TauStrip, DriftCouplingsStartLinearlyInBeta) {
  // head seas on the symmetric hull: sway, roll and yaw are zero at beta = 0 and odd in beta, so they double from
  // beta = 0.5 to 1 deg
  TauStripSolver tau = tau_solver();
  const double U = 0.15 * std::sqrt(9.81 * 175);
  for (double r : {0.6, 1.2}) {
    const ConditionResult a = tau.solve(0.5, U, 180.0, omega_of(r)), b = tau.solve(1.0, U, 180.0, omega_of(r));
    for (Mode m : {Mode::Sway, Mode::Roll, Mode::Yaw})
      EXPECT_NEAR(std::abs(b.motion_hull(index(m))) / std::abs(a.motion_hull(index(m))), 2.0, 0.05)
          << "lambda/L " << r << " mode " << index(m);
  }
}

}  // namespace
}  // namespace driftstrip
