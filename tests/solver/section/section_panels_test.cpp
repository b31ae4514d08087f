// SPDX-License-Identifier: GPL-3.0-or-later
// Drifted SR108 stations through the panel preparation and the section solver: the identities of
// docs/theory.md §2 on real asymmetric ship sections, and convergence with the panel count.
#include "solver/section/section_panels.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "geometry/mesh_io.h"
#include "geometry/slicing.h"

namespace driftstrip {
namespace {

const OffsetTable& sr108_drifted(double beta) {
  static std::map<double, OffsetTable> tables;
  auto it = tables.find(beta);
  if (it != tables.end()) return it->second;
  static const TriangleMesh mesh = load_mesh(std::string(DRIFTSTRIP_SOURCE_DIR) + "/meshes/sr108.stl").mesh;
  SlicingOptions o;
  o.drift_deg = beta;
  o.waterline_z_m = 9.5;
  o.stations = 24;
  return tables.emplace(beta, slice_hull(mesh, o)).first->second;
}

TEST(SectionPanels, ContourKeepsEndsCornersAndArea) {
  SectionPiece box;
  box.points = {{-2, 0}, {-2, -1}, {-1, -1}, {1, -1}, {2, -1}, {2, 0}};
  const SectionContour c = panel_contour(box, 20);
  EXPECT_EQ(c.points.front(), Eigen::Vector2d(-2, 0));
  EXPECT_EQ(c.points.back(), Eigen::Vector2d(2, 0));
  SectionPiece back;
  back.points = c.points;
  EXPECT_NEAR(back.area_m2(), 4.0, 1e-12);  // both bilge corners kept exactly
  EXPECT_NEAR(static_cast<double>(c.points.size() - 1), 20.0, 2.0);
}

TEST(SectionPanels, DriftedSr108StationsMeetTheSectionIdentities) {
  // docs/theory.md §2: a = a^T, b = b^T (reciprocity) and b_jk = rho g^2/(2 w^3) Re[A_j+ conj A_k+ + A_j- conj A_k-]
  // (energy), with A_j = K H_j. Tolerances as the BEM meets them on the trapezoid at 40-80 panels.
  const double rho = 1025, g = 9.81;
  BemOptions opt;
  for (double beta : {5.0, 10.0})
    for (int st : {3, 12, 20}) {
      const SectionGeometry geo = station_geometry(sr108_drifted(beta).stations[st], 60);
      for (double w : {0.5, 0.9, 1.4}) {
        const RadiationSolution r = solve_radiation(geo, w, opt);
        const double amax = r.added_mass.cwiseAbs().maxCoeff(), bmax = r.damping.cwiseAbs().maxCoeff();
        EXPECT_LT((r.added_mass - r.added_mass.transpose()).cwiseAbs().maxCoeff(), 5e-3 * amax) << beta << " " << st << " " << w;
        EXPECT_LT((r.damping - r.damping.transpose()).cwiseAbs().maxCoeff(), 5e-3 * bmax) << beta << " " << st << " " << w;
        const double K = w * w / g;
        for (int j = 0; j < 3; ++j)
          for (int k = 0; k < 3; ++k) {
            const std::complex<double> e =
                K * K * (r.kochin_plus(j) * std::conj(r.kochin_plus(k)) + r.kochin_minus(j) * std::conj(r.kochin_minus(k)));
            const double b_energy = rho * g * g / (2 * w * w * w) * e.real();
            EXPECT_NEAR(r.damping(j, k), b_energy, 5e-3 * bmax)
                << "energy, beta " << beta << " station " << st << " w " << w << " " << j << k;
          }
        // asymmetric: the odd couplings are present
        EXPECT_GT(std::abs(r.added_mass(0, 1)), 1e-4 * amax);
      }
    }
}

TEST(SectionPanels, DoublingThePanelsChangesSr108CoefficientsLittle) {
  // Issue acceptance: doubling the panels (60 -> 120, the default of the case file is 60) changes
  // the SR108 section coefficients by less than 0.5 %. Measured on the complex section impedance
  // t_jk = w^2 a_jk - i w b_jk (what the strip sum uses), relative to sqrt(|t_jj| |t_kk|): the
  // potential roll damping about the waterline is tiny next to the roll added inertia, and a
  // near-zero coupling has no relative error of its own.
  BemOptions opt;
  double worst = 0;
  for (double beta : {0.0, 10.0})
    for (int st : {2, 8, 12, 18, 22}) {
      const Station& s = sr108_drifted(beta).stations[st];
      for (double w : {0.4, 0.8, 1.2}) {
        const RadiationSolution a = solve_radiation(station_geometry(s, 60), w, opt);
        const RadiationSolution b = solve_radiation(station_geometry(s, 120), w, opt);
        const Eigen::Matrix3cd ta = w * w * a.added_mass.cast<std::complex<double>>() -
                                    std::complex<double>(0, w) * a.damping.cast<std::complex<double>>();
        const Eigen::Matrix3cd tb = w * w * b.added_mass.cast<std::complex<double>>() -
                                    std::complex<double>(0, w) * b.damping.cast<std::complex<double>>();
        for (int j = 0; j < 3; ++j)
          for (int k = 0; k < 3; ++k) {
            const double d = std::abs(ta(j, k) - tb(j, k)) / std::sqrt(std::abs(tb(j, j)) * std::abs(tb(k, k)));
            worst = std::max(worst, d);
            EXPECT_LT(d, 5e-3) << "t" << j << k << " beta " << beta << " station " << st << " w " << w;
          }
      }
    }
  std::printf("worst change of the section impedance, 60 -> 120 panels: %.2e\n", worst);
}

}  // namespace
}  // namespace driftstrip

namespace driftstrip {
namespace {
TEST(SectionPanels, CutsNearMeshVerticesGiveValidTablesAndSections) {
  // Regression (found in review): cuts through or near a mesh vertex where many edges meet gave
  // runs of points 1e-16 apart; the table could then not be read back and the section solver
  // refused the panels. 3 meshes x 6 drift angles x 57 station counts were clean after the fix;
  // these are the combinations that failed before.
  const TriangleMesh m = load_mesh(std::string(DRIFTSTRIP_SOURCE_DIR) + "/meshes/wigley1.stl").mesh;
  for (double beta : {0.0, 5.0, 15.0})
    for (int n : {9, 12, 36, 45, 54}) {
      SlicingOptions o;
      o.drift_deg = beta;
      o.waterline_z_m = 0.25;
      o.stations = n;
      const OffsetTable t = slice_hull(m, o);
      EXPECT_NO_THROW(parse_offset_table(offset_table_to_text(t), "t.off")) << beta << " " << n;
      for (const auto& s : t.stations) EXPECT_NO_THROW(validate_section(station_geometry(s, 60))) << beta << " " << n << " x " << s.x_m;
    }
}
}  // namespace
}  // namespace driftstrip

namespace driftstrip {
namespace {

SectionContour submerged_circle(double R, double depth, int n) {
  SectionContour c;
  c.submerged = true;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;  // counter-clockwise in (y, z)
    c.points.emplace_back(R * std::cos(t), -depth + R * std::sin(t));
  }
  return c;
}

TEST(SubmergedPieces, CircleHasEqualSwayAndHeaveCoefficients) {
  // Ogilvie (1963), J. Fluid Mech. 16:451: for a submerged circular cylinder the sway and heave
  // added mass and damping are equal at every frequency (the radiated waves differ only in phase).
  BemOptions opt;
  opt.rho_kg_m3 = 1000;
  opt.g_m_s2 = 9.81;
  SectionGeometry g;
  g.pieces.push_back(submerged_circle(1.0, 2.0, 120));
  for (double KR : {0.1, 0.3, 0.5, 1.0}) {
    const double w = std::sqrt(KR * 9.81);
    const RadiationSolution r = solve_radiation(g, w, opt);
    const double a0 = 1000 * M_PI;  // rho pi R^2
    EXPECT_NEAR(r.added_mass(0, 0) / a0, r.added_mass(1, 1) / a0, 2e-3) << "KR " << KR;
    EXPECT_NEAR(r.damping(0, 0) / (a0 * w), r.damping(1, 1) / (a0 * w), 2e-3) << "KR " << KR;
    EXPECT_GT(r.damping(1, 1), 0.0);
    // energy: b_jj = rho g^2 / (2 w^3) (|A_j+|^2 + |A_j-|^2)
    const double K = w * w / 9.81;
    for (int j = 0; j < 2; ++j) {
      const double e = 1000 * 9.81 * 9.81 / (2 * w * w * w) * K * K * (std::norm(r.kochin_plus(j)) + std::norm(r.kochin_minus(j)));
      EXPECT_NEAR(r.damping(j, j), e, 2e-3 * a0 * w) << "energy, mode " << j << " KR " << KR;
    }
  }
}

TEST(SubmergedPieces, DeepCircleTendsToTheUnboundedAddedMass) {
  // Far below the surface the free surface matters as (R / 2h)^2: a -> rho pi R^2, b -> 0.
  BemOptions opt;
  SectionGeometry g;
  g.pieces.push_back(submerged_circle(1.0, 20.0, 120));
  const RadiationSolution r = solve_radiation(g, std::sqrt(0.5 * 9.81), opt);
  const double a0 = 1025 * M_PI;
  EXPECT_NEAR(r.added_mass(0, 0) / a0, 1.0, 5e-3);
  EXPECT_NEAR(r.added_mass(1, 1) / a0, 1.0, 5e-3);
  EXPECT_LT(r.damping(1, 1), 1e-6 * a0);
}

TEST(SubmergedPieces, HullWithABulbSolvesInOneSystem) {
  // A rectangle B = 2, T = 1 with a submerged circle under it (a bulb cut clear of the surface):
  // the two pieces interact, the matrices stay symmetric and the energy identity holds.
  SectionPiece box;
  box.points = {{-1, 0}, {-1, -1}, {1, -1}, {1, 0}};
  Station st;
  st.pieces.push_back(box);
  SectionPiece bulb;
  bulb.submerged = true;
  for (int i = 0; i < 24; ++i) bulb.points.emplace_back(0.4 * std::cos(2 * M_PI * i / 24), -1.8 + 0.4 * std::sin(2 * M_PI * i / 24));
  st.pieces.push_back(bulb);
  const SectionGeometry g = station_geometry(st, 80);
  ASSERT_EQ(g.pieces.size(), 2u);
  EXPECT_TRUE(g.pieces[1].submerged);
  BemOptions opt;
  const double w = 2.0;
  const RadiationSolution r = solve_radiation(g, w, opt);
  const double amax = r.added_mass.cwiseAbs().maxCoeff(), bmax = r.damping.cwiseAbs().maxCoeff();
  EXPECT_LT((r.added_mass - r.added_mass.transpose()).cwiseAbs().maxCoeff(), 5e-3 * amax);
  EXPECT_LT((r.damping - r.damping.transpose()).cwiseAbs().maxCoeff(), 5e-3 * bmax);
  const double K = w * w / 9.81;
  for (int j = 0; j < 3; ++j) {
    const double e = 1025 * 9.81 * 9.81 / (2 * w * w * w) * K * K * (std::norm(r.kochin_plus(j)) + std::norm(r.kochin_minus(j)));
    EXPECT_NEAR(r.damping(j, j), e, 5e-3 * bmax) << j;
  }
  // and the bulb changes the result of the box alone (it is not ignored)
  SectionGeometry alone;
  alone.pieces.push_back(g.pieces[0]);
  EXPECT_GT(std::abs(r.added_mass(1, 1) - solve_radiation(alone, w, opt).added_mass(1, 1)), 1e-2 * amax);
}

}  // namespace
}  // namespace driftstrip
