// SPDX-License-Identifier: GPL-3.0-or-later
// The Alternative Strip Method end to end on SR108 (issue: lateral drift end to end).
#include <gtest/gtest.h>

#include <cmath>

#include "solver/pipeline/seakeeping_case.h"
#include "tests/solver/pipeline/sr108_test_case.h"
#include "solver/pipeline/seaway_statistics.h"
#include "solver/motions/ikeda_roll_damping.h"
#include "geometry/hydrostatics.h"
#include "geometry/mesh_io.h"

namespace driftstrip {
namespace {

constexpr double kDeg = M_PI / 180.0;

struct Sr108 {
  SeakeepingCase sc = test::sr108_test_case();
  MassProperties mass = sc.mass_hull;
  double zw = sc.waterline_z_m;
  SeakeepingSolver solver(double beta_deg, int frequency_grid = 40) const {
    SeakeepingProblem p = make_problem(sc, beta_deg);
    p.frequency_grid = frequency_grid;
    return SeakeepingSolver(std::move(p));
  }
};

const Sr108& sr108() {
  static const Sr108 s;
  return s;
}

double omega_of(double lambda_over_l) { return std::sqrt(9.81 * 2 * M_PI / (lambda_over_l * 175.0)); }

TEST(Drift, OvertakenWavesAreTheConjugateProblemAtTheAbsoluteEncounterFrequency) {
  // Following and quartering seas with U cos chi > c: omega_e < 0 is solved as the conjugate problem at |omega_e|
  // (docs/theory.md, following seas). The Froude-Krylov force does not depend on the speed, so the one of the
  // overtaken wave, conjugated back, must equal the zero-speed one of the same wave to round-off; this fails if
  // the heading flip or the conjugation were wrong (e.g. a wave travelling the other way, or a sign of sin chi).
  for (double beta : {0.0, 5.0}) {
    SeakeepingSolver s = sr108().solver(beta, 0);
    const double U = 8.0;  // g / U = 1.23 rad/s: shorter waves are overtaken in following seas
    for (double chi : {0.0, 30.0, 330.0})
      for (double w : {1.5, 1.9}) {
        const ConditionResult fast = s.solve(U, chi, w), still = s.solve(0.0, chi, w);
        ASSERT_TRUE(fast.solved && still.solved) << fast.note;
        const double k = w * w / 9.81, we = w - k * U * std::cos(chi * kDeg);
        ASSERT_LT(we, 0.0);
        EXPECT_TRUE(fast.encounter_reversed);
        EXPECT_FALSE(still.encounter_reversed);
        EXPECT_NEAR(fast.omega_e_rad_s, -we, 1e-12);
        const double scale = still.froude_krylov_travel.norm();
        for (int j = 0; j < 5; ++j)
          EXPECT_NEAR(std::abs(std::conj(fast.froude_krylov_travel(j)) - still.froude_krylov_travel(j)), 0.0, 1e-12 * scale)
              << "beta " << beta << " chi " << chi << " omega " << w << " mode " << j;
        for (int j = 0; j < 5; ++j) EXPECT_TRUE(std::isfinite(std::abs(fast.motion_travel(j))));
      }
  }
}

TEST(Drift, ZeroDriftHeadSeasHasNoLateralMotionAndBothFramesAgree) {
  SeakeepingSolver s = sr108().solver(0.0);
  const double U = 0.2 * std::sqrt(9.81 * 175);
  for (double r : {0.6, 1.0, 1.4, 2.0}) {
    const ConditionResult c = s.solve(U, 180, omega_of(r));
    ASSERT_TRUE(c.solved);
    const double heave = std::abs(c.motion_travel(1));
    for (int j : {0, 2, 4}) EXPECT_LT(std::abs(c.motion_travel(j)), 1e-9 * heave) << "mode " << j << " lambda/L " << r;
    for (int j = 0; j < 5; ++j) EXPECT_EQ(c.motion_hull(j), c.motion_travel(j));
  }
}

TEST(Drift, MirrorSymmetryBetaChiAgainstMinusBetaMinusChi) {
  // docs/validation.md §5: RAO amplitudes at (beta, chi) equal those at (-beta, -chi); -90 written as 270.
  const double U = 0.15 * std::sqrt(9.81 * 175);
  for (double beta : {5.0, 10.0}) {
    SeakeepingSolver a = sr108().solver(beta), b = sr108().solver(-beta);
    for (double chi : {180.0, 90.0, 135.0})
      for (double r : {0.5, 1.0, 1.8}) {
        const ConditionResult ra = a.solve(U, chi, omega_of(r));
        const ConditionResult rb = b.solve(U, std::fmod(360.0 - chi, 360.0), omega_of(r));
        ASSERT_TRUE(ra.solved && rb.solved);
        double scale = 0;
        for (int j = 0; j < 5; ++j) scale = std::max(scale, std::abs(ra.motion_hull(j)));
        for (int j = 0; j < 5; ++j) {
          EXPECT_NEAR(std::abs(ra.motion_hull(j)), std::abs(rb.motion_hull(j)), 1e-9 * scale)
              << "beta " << beta << " chi " << chi << " lambda/L " << r << " mode " << j;
          EXPECT_NEAR(std::abs(ra.force_travel(j)), std::abs(rb.force_travel(j)), 1e-9 * ra.force_travel.norm());
        }
      }
  }
}

TEST(Drift, HeadSeaLateralMotionsGrowWithDriftAndVanishAtZero) {
  const double U = 0.15 * std::sqrt(9.81 * 175);
  const double w = omega_of(1.2);
  std::vector<Vector5cd> m;
  for (double beta : {0.0, 1.0, 2.0, 4.0}) {
    SeakeepingSolver s = sr108().solver(beta);
    const ConditionResult c = s.solve(U, 180, w);
    ASSERT_TRUE(c.solved);
    Vector5cd nondim = c.motion_hull;  // translations per A, rotations per kA
    for (int j = 2; j < 5; ++j) nondim(j) /= c.wave_number_1_m;
    m.push_back(nondim);
  }
  const double heave = std::abs(m[0](1));
  for (int j : {0, 2, 4}) {
    EXPECT_LT(std::abs(m[0](j)), 1e-9 * heave) << "mode " << j;
    // round-off at beta = 0 is ~1e-12; one degree of drift gives a response many orders above it
    EXPECT_GT(std::abs(m[1](j)), 1e-4 * heave) << "mode " << j << ": drift must excite the lateral modes";
    EXPECT_GT(std::abs(m[2](j)), std::abs(m[1](j))) << "mode " << j;
    EXPECT_GT(std::abs(m[3](j)), std::abs(m[2](j))) << "mode " << j;
    // first order in beta for small beta: doubling beta roughly doubles the response
    EXPECT_NEAR(std::abs(m[2](j)) / std::abs(m[1](j)), 2.0, 0.3) << "mode " << j;
  }
}

TEST(Drift, ThreadsGiveBitIdenticalResults) {
  SeakeepingSolver a = sr108().solver(5.0), b = sr108().solver(5.0);
  std::vector<double> we;
  const double U = 0.275 * std::sqrt(9.81 * 175);
  for (double r : {0.5, 1.0, 1.5}) we.push_back(make_wave_condition(omega_of(r), U, M_PI, 9.81).omega_e_rad_s);
  a.precompute(we, 1);
  b.precompute(we, 2);
  for (double r : {0.5, 1.0, 1.5}) {
    const ConditionResult ra = a.solve(U, 180, omega_of(r)), rb = b.solve(U, 180, omega_of(r));
    for (int j = 0; j < 5; ++j) EXPECT_EQ(ra.motion_travel(j), rb.motion_travel(j));
  }
}

TEST(Drift, AtZeroSpeedAnObliqueCutSeesTheWaveAtChiPlusBeta) {
  // With U = 0 the drift angle only turns the cutting direction: the hull sees the wave at chi + beta
  // from its own x axis, so its hull-frame heave and pitch must match the plain strip method
  // (beta = 0) at heading chi + beta. This checks the heading and frame bookkeeping end to end.
  // Sway, roll and yaw are not compared: hull sway needs the travel-frame surge, which strip theory
  // does not solve (8-9 % of the sway force at 5 deg here), and hull roll is the difference
  // cos(beta) F4_t - sin(beta) F5_t of two moments four times its size (docs/validation.md).
  const double beta = 5.0;
  SeakeepingSolver cut = sr108().solver(beta), plain = sr108().solver(0.0);
  for (double chi : {90.0, 135.0, 180.0})
    for (double r : {0.8, 1.5, 2.9}) {
      const ConditionResult a = cut.solve(0.0, chi, omega_of(r)), b = plain.solve(0.0, chi + beta, omega_of(r));
      ASSERT_TRUE(a.solved && b.solved);
      const double heave = std::abs(b.motion_hull(1)), pitch = std::abs(b.motion_hull(3)) / b.wave_number_1_m;
      const double scale = std::max(heave, pitch);
      EXPECT_NEAR(std::abs(a.motion_hull(1)), heave, 0.02 * scale) << "heave, chi " << chi << " lambda/L " << r;
      EXPECT_NEAR(std::abs(a.motion_hull(3)) / a.wave_number_1_m, pitch, 0.02 * scale)
          << "pitch, chi " << chi << " lambda/L " << r;
    }
}

TEST(Drift, LongWavePhasesFollowTheConventions) {
  // docs/conventions.md: x(t) = Re(x e^{i w t}), phase a lead on the crest at the origin. A ship in
  // long waves follows the surface: head seas, zeta = A cos(w t + k x): heave in phase (0 deg),
  // pitch (bow down) = -slope = kA sin(w t): -90 deg. Beam seas (waves to port), zeta = A cos(w t - k y):
  // sway follows the particles, A sin(w t): -90 deg; roll (port up) = slope = kA sin(w t): -90 deg.
  SeakeepingSolver s = sr108().solver(0.0);
  auto phase = [](std::complex<double> v) { return std::arg(v) * 180 / M_PI; };
  const ConditionResult head = s.solve(0.0, 180, omega_of(15.0));
  EXPECT_NEAR(phase(head.motion_hull(1)), 0.0, 2.0);
  EXPECT_NEAR(phase(head.motion_hull(3)), -90.0, 2.0);
  const ConditionResult beam = s.solve(0.0, 90, omega_of(15.0));
  EXPECT_NEAR(phase(beam.motion_hull(0)), -90.0, 2.0);
  EXPECT_NEAR(phase(beam.motion_hull(2)), -90.0, 5.0);
  EXPECT_NEAR(phase(beam.motion_hull(1)), 0.0, 2.0);
}

TEST(Drift, InLongWavesTheShipRidesTheSurfaceRelativeMotionVanishes) {
  // lambda = 15 L: the hull follows the surface, so the relative vertical motion s = z_P - zeta(P) is a small part of
  // the wave amplitude at the bow and at the beam's edge in head and beam seas alike (measured below 0.05 A)
  SeakeepingSolver s = sr108().solver(0.0);
  const Eigen::Vector3d g_t = make_problem(sr108().sc, 0.0).mass_travel.cog_m;
  for (double chi : {180.0, 90.0}) {
    const ConditionResult c = s.solve(0.0, chi, omega_of(15.0));
    for (const Eigen::Vector3d& p : {Eigen::Vector3d(80, 0, 2), Eigen::Vector3d(0, 12, 2)})
      EXPECT_LT(std::abs(point_transfer(c, g_t, 0.0, p, PointQuantity::RelativeMotionZ, 9.81)), 0.05) << chi;
  }
  // and in short head waves it is the wave itself (the ship hardly moves)
  const ConditionResult short_wave = s.solve(0.0, 180.0, omega_of(0.2));
  EXPECT_NEAR(std::abs(point_transfer(short_wave, g_t, 0.0, Eigen::Vector3d(80, 0, 2), PointQuantity::RelativeMotionZ, 9.81)), 1.0, 0.05);
}

TEST(Drift, FrequencyGridInterpolationMatchesDirectSolves) {
  // Sections solved on a grid of encounter frequencies (graded towards the low ones, seakeeping.cpp) and
  // interpolated must give the motions of direct solves, on a 40-point grid and on the default one (36):
  // measured 1.4e-5 on both here (4-point Lagrange; the uniform 40-point grid before gave 1.7e-5).
  const double U = 0.275 * std::sqrt(9.81 * 175);
  SeakeepingSolver direct = sr108().solver(10.0, 0);
  std::vector<double> ratios, we;
  for (int i = 0; i < 28; ++i) ratios.push_back(0.3 + 0.1 * i);
  for (double chi : {180.0, 90.0})
    for (double r : ratios) we.push_back(make_wave_condition(omega_of(r), U, chi * kDeg, 9.81).omega_e_rad_s);
  for (int points : {40, SeakeepingProblem{}.frequency_grid}) {
    SeakeepingSolver grid = sr108().solver(10.0, points);
    grid.precompute(we, 2);
    EXPECT_EQ(grid.section_solves(), static_cast<long>(points) * static_cast<long>(grid.stations().size()));
    double worst = 0;
    for (double chi : {180.0, 90.0})
      for (double r : {0.45, 1.15, 2.05}) {
        const ConditionResult a = direct.solve(U, chi, omega_of(r)), b = grid.solve(U, chi, omega_of(r));
        ASSERT_TRUE(a.solved && b.solved);
        Vector5cd na = a.motion_hull, nb = b.motion_hull;
        for (int j = 2; j < 5; ++j) na(j) /= a.wave_number_1_m, nb(j) /= b.wave_number_1_m;
        const double scale = na.cwiseAbs().maxCoeff();
        for (int j = 0; j < 5; ++j) {
          EXPECT_NEAR(std::abs(nb(j)), std::abs(na(j)), 1e-4 * scale)
              << points << " points, chi " << chi << " lambda/L " << r << " mode " << j;
          worst = std::max(worst, std::abs(std::abs(nb(j)) - std::abs(na(j))) / scale);
        }
      }
    std::printf("[ worst ] %d-point grid: %.2e of the largest response\n", points, worst);
  }
}

}  // namespace
}  // namespace driftstrip

namespace driftstrip {
namespace {

/// SR108 with Ikeda's roll damping from its own cut (no bilge keels), in regular waves of amplitude A.
SeakeepingCase sr108_ikeda(double wave_amplitude_m) {
  SeakeepingCase sc = sr108().sc;
  const OffsetTable own = make_problem(sc, 0.0).table;
  sc.roll_damping = std::make_shared<IkedaRollDamping>(ikeda_hull_from_table(own, 175, sc.mass_hull.cog_m.z(), sc.fluid));
  sc.roll_amplitude.wave_amplitude_m = wave_amplitude_m;
  return sc;
}

TEST(IkedaRollDampingEndToEnd, AmplitudeIterationConvergesToTheRollItGivesSymmetricInDrift) {
  // Equivalent linearisation: at the fixed point the model's roll amplitude is the roll the motions give in waves
  // of amplitude A (docs/theory.md section 8), at +beta and -beta alike (beam seas from starboard at -beta are the
  // mirror image of beam seas from port at +beta: heading 270 at -beta mirrors 90 at +beta).
  const SeakeepingCase sc = sr108_ikeda(1.0);
  for (double beta : {0.0, 5.0}) {
    SeakeepingSolver plus(make_problem(sc, beta)), minus(make_problem(sc, -beta));
    for (double w : {0.30, 0.345, 0.40}) {
      const ConditionResult r = plus.solve(5.0, 90.0, w), m = minus.solve(5.0, 270.0, w);
      ASSERT_TRUE(r.solved && m.solved);
      EXPECT_TRUE(r.roll_converged) << r.note;
      EXPECT_GE(r.roll_iterations, 2);
      EXPECT_LE(r.roll_iterations, 20);
      const double roll = std::abs(r.motion_hull(index(Mode::Roll)));  // rad per m of wave amplitude
      EXPECT_NEAR(r.roll_amplitude_rad, 1.0 * roll, 1e-5) << "beta " << beta << ", omega " << w;
      EXPECT_NEAR(m.roll_amplitude_rad, r.roll_amplitude_rad, 1e-6 * r.roll_amplitude_rad + 1e-9);
      EXPECT_NEAR(m.added_roll_damping, r.added_roll_damping, 1e-6 * r.added_roll_damping);
      EXPECT_GT(r.roll_damping_parts.eddy, 0.0);
      EXPECT_GT(r.roll_damping_parts.lift, 0.0);
    }
  }
}

TEST(IkedaRollDampingEndToEnd, LargerWavesRollLessPerMetreAndNothingIsNan) {
  // Eddy damping grows with the roll amplitude: the roll per unit wave amplitude at the roll resonance falls as the
  // waves grow; the total B44 grows.
  SeakeepingSolver small(make_problem(sr108_ikeda(0.5), 0.0)), large(make_problem(sr108_ikeda(2.0), 0.0));
  const double w = 2 * M_PI / 18.2;
  const ConditionResult a = small.solve(0.0, 90.0, w), b = large.solve(0.0, 90.0, w);
  ASSERT_TRUE(a.solved && b.solved);
  const int roll = index(Mode::Roll);
  EXPECT_LT(std::abs(b.motion_hull(roll)), 0.9 * std::abs(a.motion_hull(roll)));
  EXPECT_GT(b.added_roll_damping, a.added_roll_damping);
  for (const ConditionResult* r : {&a, &b})
    for (int j = 0; j < 5; ++j) EXPECT_TRUE(std::isfinite(std::abs(r->motion_hull(j))));
}

TEST(IkedaRollDampingEndToEnd, SameResultsOnOneAndTwoThreads) {
  SeakeepingCase sc = sr108_ikeda(1.0);
  sc.drift_deg = {5.0};
  sc.speed_m_s = {6.2};
  sc.heading_deg = {90.0, 180.0};
  sc.omega_rad_s = {0.3, 0.35, 0.5, 0.8};
  sc.threads = 1;
  const SeakeepingResults one = solve_case(sc);
  sc.threads = 2;
  const SeakeepingResults two = solve_case(sc);
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one.data()[i].roll_amplitude_rad, two.data()[i].roll_amplitude_rad);
    EXPECT_EQ(one.data()[i].added_roll_damping, two.data()[i].added_roll_damping);
    EXPECT_EQ(one.data()[i].motion_travel, two.data()[i].motion_travel);
  }
}

}  // namespace
}  // namespace driftstrip

namespace driftstrip {
namespace {

TEST(IkedaRollDampingEndToEnd, StochasticLinearisationInASeaway) {
  // In a sea state the Ikeda damping is evaluated at phi_a = 1.880 sigma / omega_e, sigma the standard deviation of
  // the roll velocity those waves give: at the fixed point sqrt(m2 of roll) over the sea's waves is sigma again.
  SeakeepingCase sc = sr108_ikeda(1.0);
  sc.drift_deg = {0.0, 5.0};
  sc.speed_m_s = {0.0, 6.2};
  sc.heading_deg = {90.0, 180.0};
  sc.omega_rad_s.clear();
  for (int i = 0; i < 29; ++i) sc.omega_rad_s.push_back(0.2 + 0.05 * i);
  auto beam_sea = [](double hs) {
    Seaway s;
    s.name = "Hs " + std::to_string(hs);
    s.spectrum = std::make_shared<Jonswap>(hs, 12.0, 3.3);
    s.main_heading_deg = 90;
    return s;
  };
  sc.seaways = {beam_sea(2.0), beam_sea(6.0)};
  const SeakeepingResults r = solve_case(sc);
  ASSERT_EQ(r.seaway_solutions.size(), 2u);
  for (std::size_t q = 0; q < 2; ++q) {
    ASSERT_EQ(r.seaway_solutions[q].roll.size(), 4u);
    for (const SeawayLinearisation& x : r.seaway_solutions[q].roll) {
      EXPECT_TRUE(x.converged);
      std::vector<double> w;
      std::vector<std::complex<double>> tf;
      for (std::size_t i = 0; i < r.omega_rad_s.size(); ++i) {
        const ConditionResult& c = r.in_seaway(q, x.drift, x.speed, 0, i);
        if (!c.solved) continue;
        EXPECT_NEAR(c.roll_amplitude_rad, kStochasticRollAmplitude * x.roll_velocity_std_rad_s / c.omega_e_rad_s, 1e-12);
        w.push_back(r.omega_rad_s[i]);
        tf.push_back(c.motion_hull(index(Mode::Roll)));
      }
      const ResponseStatistics st = long_crested_statistics(w, tf, r.speed_m_s[x.speed], M_PI / 2, *sc.seaways[q].spectrum, sc.fluid);
      EXPECT_NEAR(std::sqrt(st.m2), x.roll_velocity_std_rad_s, 1e-5 * x.roll_velocity_std_rad_s);
      EXPECT_NEAR(std::sqrt(st.m0), x.roll_std_rad, 1e-9);
      // head seas (weight 0) are left as solved in regular waves
      EXPECT_EQ(r.in_seaway(q, x.drift, x.speed, 1, 10).motion_travel, r.at(x.drift, x.speed, 1, 10).motion_travel);
    }
  }
  // three times the wave height rolls more, but less than three times as much (more eddy damping)
  for (std::size_t k = 0; k < 4; ++k) {
    const double small = r.seaway_solutions[0].roll[k].roll_std_rad, large = r.seaway_solutions[1].roll[k].roll_std_rad;
    EXPECT_GT(large, small);
    EXPECT_LT(large, 3.0 * small) << k;
  }
}

TEST(IkedaRollDampingEndToEnd, AFractionModelIsNotRelinearised) {
  SeakeepingCase sc = sr108().sc;
  sc.speed_m_s = {0.0};
  sc.heading_deg = {90.0};
  sc.omega_rad_s = {0.3, 0.4};
  Seaway s;
  s.spectrum = std::make_shared<Jonswap>(4.0, 12.0, 3.3);
  s.main_heading_deg = 90;
  sc.seaways = {s};
  EXPECT_TRUE(solve_case(sc).seaway_solutions.empty());
}

}  // namespace
}  // namespace driftstrip

namespace driftstrip {
namespace {

TEST(MeanWaveForces, BeamSeaDriftForceTendsToTheWaterlineIntegralInShortWaves) {
  // Short beam waves (lambda = 0.05 L, k T = 6.8) are reflected by every section: the strip sum of the sections'
  // 2D drift forces tends to (rho g A^2 / 2) times the wetted length (the strip hull's waterline facing the waves),
  // the ship hardly moving; waves from either side push the ship their way; long waves (lambda = 5 L) hardly push.
  SeakeepingSolver s = sr108().solver(0.0);
  double wetted = 0;
  for (const StripStation& st : s.stations()) wetted += st.weight_m;
  const double half = 0.5 * 1025 * 9.81 * wetted;
  const ConditionResult port = s.solve(0.0, 90.0, omega_of(0.05)), stbd = s.solve(0.0, 270.0, omega_of(0.05));
  ASSERT_TRUE(port.mean_forces.lateral && stbd.mean_forces.lateral);
  EXPECT_NEAR(port.mean_forces.sway_n_m2 / half, 1.0, 0.05);
  EXPECT_NEAR(stbd.mean_forces.sway_n_m2 / half, -1.0, 0.05);
  const ConditionResult longw = s.solve(0.0, 90.0, omega_of(5.0));
  EXPECT_GT(longw.mean_forces.sway_n_m2, 0.0);
  EXPECT_LT(longw.mean_forces.sway_n_m2 / half, 0.1);
  // head seas: not the beam-sea method
  EXPECT_FALSE(s.solve(0.0, 180.0, omega_of(1.0)).mean_forces.lateral);
  // beta -> -beta with the waves mirrored: the force mirrors, the yaw moment too
  SeakeepingSolver plus = sr108().solver(5.0), minus = sr108().solver(-5.0);
  const ConditionResult a = plus.solve(3.0, 90.0, omega_of(0.8)), b = minus.solve(3.0, 270.0, omega_of(0.8));
  EXPECT_NEAR(a.mean_forces.sway_n_m2, -b.mean_forces.sway_n_m2, 1e-6 * std::abs(a.mean_forces.sway_n_m2));
  EXPECT_NEAR(a.mean_forces.yaw_n_m_m2, -b.mean_forces.yaw_n_m_m2, 1e-6 * std::abs(a.mean_forces.yaw_n_m_m2) + 1e-6);
}

}  // namespace
}  // namespace driftstrip

namespace driftstrip {
namespace {

TEST(MeanWaveForces, AddedResistanceInHeadSeasAndTheShortWaveLimit) {
  // Radiated energy (Gerritsma & Beukelman 1972): positive around the heave-pitch resonance, vanishing in long waves
  // (the ship rides them); beta -> -beta with mirrored waves gives the same resistance. The short-wave asymptote of
  // the waterline in beam seas agrees with the beam-sea far-field strip sum in short waves (the two methods meet).
  SeakeepingSolver s = sr108().solver(0.0);
  const double U = 0.15 * std::sqrt(9.81 * 175), scale = 1025 * 9.81 * 25.4 * 25.4 / 175;
  double peak = 0;
  for (double r : {0.8, 0.9, 1.0, 1.1, 1.2}) peak = std::max(peak, s.solve(U, 180.0, omega_of(r)).mean_forces.added_resistance_n_m2 / scale);
  EXPECT_GT(peak, 2.0);
  EXPECT_LT(peak, 20.0);
  const ConditionResult longw = s.solve(U, 180.0, omega_of(5.0));
  EXPECT_TRUE(longw.mean_forces.added_resistance);
  EXPECT_LT(std::abs(longw.mean_forces.added_resistance_n_m2 / scale), 0.05 * peak);
  EXPECT_FALSE(s.solve(U, 30.0, omega_of(1.0)).mean_forces.added_resistance);  // following seas: not this method
  SeakeepingSolver plus = sr108().solver(5.0), minus = sr108().solver(-5.0);
  const double a = plus.solve(U, 150.0, omega_of(1.0)).mean_forces.added_resistance_n_m2;
  const double b = minus.solve(U, 210.0, omega_of(1.0)).mean_forces.added_resistance_n_m2;
  EXPECT_NEAR(a, b, 1e-6 * std::abs(a));
  const ConditionResult beam = s.solve(0.0, 90.0, omega_of(0.05));
  EXPECT_NEAR(beam.mean_forces.short_wave.y() / beam.mean_forces.sway_n_m2, 1.0, 0.1);
}

}  // namespace
}  // namespace driftstrip

namespace driftstrip {
namespace {

TEST(MeanWaveForces, InASeawayTheShortWaveDriftForceScalesWithHsSquared) {
  // Beam sea of short waves (JONSWAP Tp 3 s: lambda_p 14 m = 0.08 L): 2 int S F d omega is F's short-wave value times
  // 2 m0 = Hs^2 / 8, within the shortfall of F below its limit there (the ship hardly moves in such waves)
  SeakeepingCase sc = sr108().sc;
  sc.speed_m_s = {0.0};
  sc.heading_deg = {90.0, 180.0};
  sc.omega_rad_s.clear();
  for (int i = 0; i < 60; ++i) sc.omega_rad_s.push_back(0.8 + 0.06 * i);  // 0.8 .. 4.34 rad/s
  const SeakeepingResults r = solve_case(sc);
  Seaway beam, head;
  beam.spectrum = head.spectrum = std::make_shared<Jonswap>(2.0, 3.0, 3.3);
  beam.main_heading_deg = 90;
  head.main_heading_deg = 180;
  const auto f = seaway_mean_forces(r, {beam, head});
  ASSERT_EQ(f.size(), 2u);
  ASSERT_TRUE(f[0].lateral);
  EXPECT_TRUE(f[0].surge);  // beam seas: the radiated-energy added resistance is 0 there
  EXPECT_EQ(f[0].surge_n, 0.0);
  const double limit = r.at(0, 0, 0, 59).mean_forces.short_wave.y();  // the waterline asymptote
  EXPECT_GT(f[0].sway_n / (limit * 4.0 / 8), 0.8);
  EXPECT_LT(f[0].sway_n / (limit * 4.0 / 8), 1.05);
  EXPECT_TRUE(f[1].surge);
  EXPECT_FALSE(f[1].lateral);
  EXPECT_LT(f[1].surge_n, 0.0);  // a resistance
  // at zero speed the far field covers both seas: in the beam sea within 10 % of the sections' own balance, in the
  // head sea a resistance with no lateral part
  ASSERT_TRUE(f[0].far_field && f[1].far_field);
  EXPECT_NEAR(f[0].far_sway_n / f[0].sway_n, 1.0, 0.1);
  EXPECT_LT(f[1].far_surge_n, 0.0);
  EXPECT_LT(std::abs(f[1].far_sway_n), 1e-9 * std::abs(f[1].far_surge_n));
}

}  // namespace
}  // namespace driftstrip

namespace driftstrip {
namespace {

TEST(MeanWaveForces, AtZeroSpeedTheFarFieldGivesEveryHeading) {
  // Maruo's far-field balance of the strips at zero speed (docs/theory.md section 9): in beam seas it meets the
  // sections' own 2D balance summed along the hull (within 10 %, a band set before the comparison: the ends and
  // the hull's finite length are what differ); waves from either side mirror the force and the moment; head seas
  // on the symmetric hull push along the track only; at 120 deg in short waves the lateral force is within 20 % of
  // the waterline's short-wave limit; the force always has a part along the waves (the energy form of Maruo's balance)
  SeakeepingSolver s = sr108().solver(0.0);
  for (double r : {0.2, 0.3, 0.5, 0.7}) {
    const ConditionResult b = s.solve(0.0, 90.0, omega_of(r));
    ASSERT_TRUE(b.mean_forces.far_field && b.mean_forces.lateral);
    EXPECT_NEAR(b.mean_forces.far_field_force.y() / b.mean_forces.sway_n_m2, 1.0, 0.1) << r;
  }
  // near the roll resonance (lambda = 3 L) nearly all the small lateral force is the work of the roll damping: with
  // the momentum of the power it absorbs the far field meets the sections' balance (within 5 %; without it, 0)
  const ConditionResult res = s.solve(0.0, 90.0, omega_of(3.0));
  EXPECT_NEAR(res.mean_forces.far_field_force.y() / res.mean_forces.sway_n_m2, 1.0, 0.05);
  for (double r : {0.1, 0.3, 1.0}) {
    const ConditionResult a = s.solve(0.0, 120.0, omega_of(r)), m = s.solve(0.0, 240.0, omega_of(r));
    const Eigen::Vector3d fa = a.mean_forces.far_field_force, fm = m.mean_forces.far_field_force;
    EXPECT_NEAR(fa.x(), fm.x(), 1e-6 * fa.norm()) << r;
    EXPECT_NEAR(fa.y(), -fm.y(), 1e-6 * fa.norm()) << r;
    EXPECT_NEAR(fa.z(), -fm.z(), 1e-6 * fa.norm() * 175) << r;
    const Eigen::Vector2d along(std::cos(120 * M_PI / 180), std::sin(120 * M_PI / 180));
    EXPECT_GT(fa.head<2>().dot(along), 0.0) << r;
    const ConditionResult h = s.solve(0.0, 180.0, omega_of(r));
    const Eigen::Vector3d fh = h.mean_forces.far_field_force;
    EXPECT_LT(fh.x(), 0.0) << r;  // head waves travel aft and push the ship aft
    EXPECT_LT(std::abs(fh.y()), 1e-9 * std::abs(fh.x())) << r;
    EXPECT_LT(std::abs(fh.z()), 1e-9 * std::abs(fh.x()) * 175) << r;
  }
  for (double r : {0.2, 0.3}) {
    const ConditionResult a = s.solve(0.0, 120.0, omega_of(r));
    EXPECT_NEAR(a.mean_forces.far_field_force.y() / a.mean_forces.short_wave.y(), 1.0, 0.2) << r;
  }
  // at speed the far field is not given (its waves' Doppler shift is not in this balance)
  EXPECT_FALSE(s.solve(5.0, 120.0, omega_of(0.5)).mean_forces.far_field);
}

}  // namespace
}  // namespace driftstrip
