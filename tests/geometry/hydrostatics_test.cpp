// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/hydrostatics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "geometry/mesh_io.h"
#include "geometry/wigley.h"
#include "tests/geometry/test_meshes.h"

namespace driftstrip {
namespace {

using testing::box_mesh;

TEST(Hydrostatics, BoxClosedForm) {
  // Box L x B x D at draft T: V = LBT, KB = T/2, Awp = LB, BMt = B^2/(12T), BMl = L^2/(12T).
  const double L = 10, B = 2, D = 3, T = 1.25;
  const TriangleMesh m = box_mesh(L, B, D, 3, -5.0);
  const Hydrostatics h = compute_hydrostatics(m, T);
  EXPECT_NEAR(h.volume_m3, L * B * T, 1e-10);
  EXPECT_NEAR(h.center_of_buoyancy_m.x(), 0.0, 1e-10);
  EXPECT_NEAR(h.center_of_buoyancy_m.y(), 0.0, 1e-10);
  EXPECT_NEAR(h.center_of_buoyancy_m.z(), T / 2, 1e-10);
  EXPECT_NEAR(h.waterplane_area_m2, L * B, 1e-10);
  EXPECT_NEAR(h.bm_transverse_m, B * B / (12 * T), 1e-10);
  EXPECT_NEAR(h.bm_longitudinal_m, L * L / (12 * T), 1e-9);
  EXPECT_NEAR(h.waterline_length_m, L, 1e-12);
  EXPECT_NEAR(h.waterline_breadth_m, B, 1e-12);
  EXPECT_NEAR(h.wetted_surface_m2, L * B + 2 * (L + B) * T, 1e-9);
  EXPECT_NEAR(h.block_coefficient, 1.0, 1e-12);
  EXPECT_NEAR(h.midship_coefficient, 1.0, 1e-10);
  EXPECT_NEAR(h.waterplane_area_m2 / (L * B), h.waterplane_coefficient, 1e-12);
}

TEST(Hydrostatics, RefusesWaterlineOutsideHullAndHoles) {
  TriangleMesh m = box_mesh(4, 2, 2);
  EXPECT_THROW(compute_hydrostatics(m, -0.1), InputError);  // below the keel
  EXPECT_THROW(compute_hydrostatics(m, 2.5), InputError);   // above the deck
  m.faces.erase(m.faces.begin());                           // a hole in the bottom
  EXPECT_THROW(compute_hydrostatics(m, 1.0), InputError);
  TriangleMesh inv = box_mesh(4, 2, 2);
  flip_orientation(inv);
  EXPECT_THROW(compute_hydrostatics(inv, 1.0), InputError);
}

/// Exact integrals of the Wigley form by Gauss-Legendre quadrature, exact for these polynomials
/// (degree <= 30 in each of xi, zeta with 20 points).
struct WigleyExact {
  double V, zB, Awp, It;
};
WigleyExact wigley_exact(const WigleyHull& h) {
  static const double x20[10] = {0.0765265211334973, 0.2277858511416451, 0.3737060887154195, 0.5108670019508271,
                                 0.6360536807265150, 0.7463319064601508, 0.8391169718222188, 0.9122344282513259,
                                 0.9639719272779138, 0.9931285991850949};
  static const double w20[10] = {0.1527533871307258, 0.1491729864726037, 0.1420961093183820, 0.1316886384491766,
                                 0.1181945319615184, 0.1019301198172404, 0.0832767415767048, 0.0626720483341091,
                                 0.0406014298003869, 0.0176140071391521};
  WigleyExact e{0, 0, 0, 0};
  double Vz = 0;
  for (int i = 0; i < 20; ++i) {
    const double xi = i < 10 ? -x20[i] : x20[i - 10], wx = w20[i % 10];
    const double x = 0.5 * h.length_m * xi;
    const double yw = wigley_half_breadth(h, x, h.draft_m);
    e.Awp += wx * 0.5 * h.length_m * 2 * yw;
    e.It += wx * 0.5 * h.length_m * (2.0 / 3.0) * yw * yw * yw;
    for (int j = 0; j < 20; ++j) {
      const double t = j < 10 ? -x20[j] : x20[j - 10], wz = w20[j % 10];
      const double z = 0.5 * h.draft_m * (1 + t);
      const double y = wigley_half_breadth(h, x, z);
      const double dA = wx * 0.5 * h.length_m * wz * 0.5 * h.draft_m;
      e.V += dA * 2 * y;
      Vz += dA * 2 * y * z;
    }
  }
  e.zB = Vz / e.V;
  return e;
}

TEST(Hydrostatics, WigleyConvergesToClosedForm) {
  const WigleyHull h = journee_wigley(3);
  const WigleyExact ex = wigley_exact(h);
  // Journee (1992) Table 1, model III: volume 0.0780 m^3 (3 digits), Cb 0.4622.
  EXPECT_NEAR(ex.V, 0.0780, 0.0001);
  EXPECT_NEAR(ex.V / (h.length_m * h.beam_m * h.draft_m), 0.4622, 1e-4);
  double prev_err = INFINITY;
  for (int n : {41, 81, 161, 321}) {
    const TriangleMesh m = wigley_mesh(h, n, n / 2 + 1);
    const Hydrostatics hs = compute_hydrostatics(m, h.draft_m);
    const double err = std::abs(hs.volume_m3 / ex.V - 1);
    EXPECT_LT(err, prev_err * 0.5) << "volume error must shrink (second order) under refinement, n = " << n;
    prev_err = err;
    if (n == 321) {
      EXPECT_LT(err, 1e-4);
      EXPECT_NEAR(hs.center_of_buoyancy_m.z() / ex.zB, 1.0, 1e-4);
      // fore-aft symmetric form, but the triangulation is not: O(h^2) like the rest
      EXPECT_NEAR(hs.center_of_buoyancy_m.x() / h.length_m, 0.0, 1e-4);
      EXPECT_NEAR(hs.waterplane_area_m2 / ex.Awp, 1.0, 1e-4);
      EXPECT_NEAR(hs.bm_transverse_m / (ex.It / ex.V), 1.0, 1e-4);
    }
  }
}

TEST(Hydrostatics, Sr108MatchesVeresDataCheck) {
  // meshes/sr108.stl at T = 9.5 m against the VERES data check of the MSS toolbox (meshes/README.md)
  // (input.hyd of the MSS toolbox): volume 24,009 m^3 (0.5 %), KB 5.207 m, LCB 2.547 m aft,
  // Awp 3,151 m^2, KMt 10.546 m (1 % each).
  const LoadedMesh lm = load_mesh(testing::source_path("meshes/sr108.stl"));
  HydrostaticsOptions opt;
  opt.lpp_m = 175.0;
  const Hydrostatics h = compute_hydrostatics(lm.mesh, 9.5, opt);
  EXPECT_NEAR(h.volume_m3 / 24009.0, 1.0, 0.005);
  EXPECT_NEAR(h.center_of_buoyancy_m.z() / 5.207, 1.0, 0.01);
  EXPECT_NEAR(h.center_of_buoyancy_m.x() / -2.547, 1.0, 0.01);
  EXPECT_NEAR(h.waterplane_area_m2 / 3151.0, 1.0, 0.01);
  EXPECT_NEAR(h.km_transverse_m / 10.546, 1.0, 0.01);
  EXPECT_NEAR(h.center_of_buoyancy_m.y(), 0.0, 1e-9);  // exact mirror image port/starboard
  EXPECT_NEAR(h.block_coefficient, 0.569, 0.005);
  EXPECT_NEAR(h.midship_coefficient, 0.966, 0.01);
}

TEST(Hydrostatics, Dtmb5415FromShared) {
  // Optional external hull (the shared hull collection's SOURCES.md, section 3), computed at z = 6.15 m: V 8,386 m^3, LCB 70.28 m from the
  // AP, Awp 2,093 m^2, KB 3.66 m, BMt 5.82 m (1 %).
  const std::string path = testing::shared_path("hulls/dtmb5415_fullscale_navaltoolbox.stl");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "optional external hull not present (DTMB 5415 mesh): " << path;
  const LoadedMesh lm = load_mesh(path);
  const Hydrostatics h = compute_hydrostatics(lm.mesh, 6.15);
  EXPECT_NEAR(h.volume_m3 / 8386.0, 1.0, 0.01);
  EXPECT_NEAR(h.center_of_buoyancy_m.x() / 70.28, 1.0, 0.01);
  EXPECT_NEAR(h.waterplane_area_m2 / 2093.0, 1.0, 0.01);
  EXPECT_NEAR(h.center_of_buoyancy_m.z() / 3.66, 1.0, 0.01);
  EXPECT_NEAR(h.bm_transverse_m / 5.82, 1.0, 0.01);
}

TEST(Hydrostatics, DtcModelFromShared) {
  // Optional external hull (the shared hull collection's SOURCES.md, section 2), at z = 0.244 m: V 0.8267 m^3, LCB x 2.930 m,
  // Awp 4.339 m^2, KB 0.1345 m, BWL 0.8585 m (1 %).
  const std::string gz = testing::shared_path("hulls/dtc_duisburg_test_case_model_scale_openfoam.stl.gz");
  if (!std::filesystem::exists(gz)) GTEST_SKIP() << "optional external hull not present (DTC model mesh): " << gz;
  const LoadedMesh lm = load_mesh(gz);  // read in its gzip
  const Hydrostatics h = compute_hydrostatics(lm.mesh, 0.244);
  EXPECT_NEAR(h.volume_m3 / 0.8267, 1.0, 0.01);
  EXPECT_NEAR(h.center_of_buoyancy_m.x() / 2.930, 1.0, 0.01);
  EXPECT_NEAR(h.waterplane_area_m2 / 4.339, 1.0, 0.01);
  EXPECT_NEAR(h.center_of_buoyancy_m.z() / 0.1345, 1.0, 0.01);
  EXPECT_NEAR(h.waterline_breadth_m / 0.8585, 1.0, 0.01);
}

}  // namespace
}  // namespace driftstrip
