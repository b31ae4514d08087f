// SPDX-License-Identifier: GPL-3.0-or-later
#include "solver/seakeeping/seakeeping.h"

#include <gtest/gtest.h>

#include <cmath>

#include "geometry/hydrostatics.h"
#include "geometry/mesh_io.h"
#include "geometry/slicing.h"

namespace driftstrip {
namespace {

const TriangleMesh& sr108() {
  static const TriangleMesh m = load_mesh(std::string(DRIFTSTRIP_SOURCE_DIR) + "/meshes/sr108.stl").mesh;
  return m;
}

constexpr double kDeg = M_PI / 180.0;

TEST(Seakeeping, EncounterFrequencyIsTheSameInHullAndTravelAxes) {
  // docs/theory.md section 1: the wave at heading chi from the track is at chi + beta from the
  // hull x axis, and the ship moves with (U cos beta, U sin beta) in hull axes.
  const double g = 9.81, U = 7.0;
  for (double beta = -30; beta <= 30; beta += 5)
    for (double chi = 0; chi < 360; chi += 15)
      for (double w : {0.3, 0.6, 1.1}) {
        const double k = w * w / g;
        const double travel = w - k * U * std::cos(chi * kDeg);
        const double hull =
            encounter_frequency_hull(w, k, U * std::cos(beta * kDeg), U * std::sin(beta * kDeg), (chi + beta) * kDeg);
        EXPECT_NEAR(hull, travel, 1e-12) << beta << " " << chi;
      }
}

TEST(Seakeeping, MassAndRestoringFromTheRotatedHullAreTheRotatedTensors) {
  // docs/theory.md §1: M' = T M T^T, C' = T C T^T with T = blockdiag(R, R); the rotated
  // waterplane brings C34 and C45.
  const double zw = 9.5, rho = 1025, g = 9.81;
  const Hydrostatics h = compute_hydrostatics(sr108(), zw);
  MassProperties m;
  m.mass_kg = rho * h.volume_m3;
  m.cog_m = Eigen::Vector3d(h.center_of_buoyancy_m.x(), 0, 9.55 - zw);
  m.inertia_about_cog_kg_m2 = m.mass_kg * Eigen::Vector3d(8.331 * 8.331, 42.0 * 42.0, 42.0 * 42.0).asDiagonal().toDenseMatrix();
  m.inertia_about_cog_kg_m2(0, 2) = m.inertia_about_cog_kg_m2(2, 0) = -0.01 * m.inertia_about_cog_kg_m2(0, 0);
  const Matrix6d C0 = hydrostatic_restoring_6dof(hydrostatic_data(h, rho, g), m);
  const Matrix6d M0 = rigid_body_mass_matrix_6dof(m);
  for (double beta : {5.0, 10.0, -20.0}) {
    const double b = beta * kDeg;
    const Matrix6d T = hull_to_travel_6dof(b);
    const MassProperties mt = rotate_mass_about_z(m, -b);
    const Hydrostatics ht = compute_hydrostatics(rotate_about_z(sr108(), -b), zw);
    const Matrix6d C1 = hydrostatic_restoring_6dof(hydrostatic_data(ht, rho, g), mt);
    const Matrix6d M1 = rigid_body_mass_matrix_6dof(mt);
    EXPECT_LT((C1 - T * C0 * T.transpose()).norm(), 1e-9 * C0.norm()) << beta;
    EXPECT_LT((M1 - T * M0 * T.transpose()).norm(), 1e-12 * M0.norm()) << beta;
    EXPECT_GT(std::abs(C1(3, 4)), 1e-4 * C1(3, 3)) << "rotated waterplane couples roll and pitch";
    EXPECT_GT(std::abs(C1(2, 3)), 1e-6 * C1(2, 2)) << "flotation centre off the track axis couples heave and roll";
  }
}

TEST(Seakeeping, TravelToHullRotation) {
  Vector5cd t;
  t << 1.0, 2.0, 0.1, 0.02, 0.03;
  const Vector5cd h0 = travel_to_hull(t, 0.0);
  EXPECT_LT((h0 - t).norm(), 1e-15);
  const double b = 10 * kDeg;
  const Vector5cd h = travel_to_hull(t, b);
  // (roll, pitch) keeps its length; heave and yaw are unchanged
  EXPECT_NEAR(std::norm(h(2)) + std::norm(h(3)), std::norm(t(2)) + std::norm(t(3)), 1e-15);
  EXPECT_EQ(h(1), t(1));
  EXPECT_EQ(h(4), t(4));
  // a roll about the track is mostly roll and a little pitch of the hull: bow turned to starboard
  Vector5cd r = Vector5cd::Zero();
  r(2) = 1.0;
  const Vector5cd hr = travel_to_hull(r, b);
  EXPECT_NEAR(hr(2).real(), std::cos(b), 1e-15);
  EXPECT_NEAR(hr(3).real(), std::sin(b), 1e-15);
}

}  // namespace
}  // namespace driftstrip
