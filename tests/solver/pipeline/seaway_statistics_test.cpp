// SPDX-License-Identifier: GPL-3.0-or-later
// Sea-state statistics of a solved case: long-crested equals the direct integral of the heading's transfer
// function, and cos-2s spreading with s -> infinity tends to the long-crested result.
#include "solver/pipeline/seaway_statistics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "geometry/hydrostatics.h"
#include "geometry/mesh_io.h"
#include "solver/pipeline/seakeeping_case.h"

namespace driftstrip {
namespace {

TEST(SeawayStatistics, LongCrestedAndTheNarrowSpreadingLimit) {
  SeakeepingCase sc;
  sc.mesh = load_mesh(std::string(DRIFTSTRIP_SOURCE_DIR) + "/meshes/sr108.stl").mesh;
  sc.waterline_z_m = 9.5;
  const Hydrostatics h = compute_hydrostatics(*sc.mesh, 9.5);
  sc.mass_hull = mass_from_gyradii(1025 * h.volume_m3, Eigen::Vector3d(h.center_of_buoyancy_m.x(), 0, 0.05), Eigen::Vector3d(8.331, 42, 42),
                                   Eigen::Vector3d::Zero());
  sc.hydro_hull = hydrostatic_data(h, 1025, 9.81);
  sc.lpp_m = 175;
  sc.sections.stations = 12;
  sc.sections.panels = 24;
  sc.roll_damping = std::make_shared<FractionOfCriticalRollDamping>(0.05);
  sc.drift_deg = {5.0};
  sc.speed_m_s = {5.0};
  sc.heading_deg.clear();
  // 5-degree steps round the circle, 1-degree steps from 116 to 184 deg where the narrow spreadings live
  for (int d = 0; d < 360; d += (d >= 115 && d < 184) ? 1 : 5) sc.heading_deg.push_back(d);
  for (int i = 0; i < 41; ++i) sc.omega_rad_s.push_back(0.2 + 0.05 * i);  // 0.2 .. 2.2 rad/s: the sea's energy inside
  const SeakeepingResults r = solve_case(sc);
  Seaway lc{"lc", std::make_shared<Jonswap>(3.0, 10.0, 3.3, Jonswap::Normalisation::Exact), nullptr, 150.0};
  std::vector<Seaway> seas{lc};
  for (double s : {50.0, 200.0, 800.0}) {
    Seaway n = lc;
    n.spreading = std::make_shared<Cos2sSpreading>(s);
    seas.push_back(n);
  }
  std::vector<std::string> warnings;
  const auto a = seaway_statistics(r, seas, Fluid{}, &warnings);
  ASSERT_EQ(a.size(), 4u * 2 * 5);
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  // long-crested: the heading's own transfer function through long_crested_statistics
  const std::size_t h150 = static_cast<std::size_t>(std::find(r.heading_deg.begin(), r.heading_deg.end(), 150.0) - r.heading_deg.begin());
  ASSERT_EQ(r.heading_deg[h150], 150.0);
  std::vector<double> w;
  std::vector<std::complex<double>> heave;
  for (std::size_t i = 0; i < r.omega_rad_s.size(); ++i) {
    w.push_back(r.omega_rad_s[i]);
    heave.push_back(r.at(0, 0, h150, i).motion_travel(1));
  }
  const ResponseStatistics direct = long_crested_statistics(w, heave, 5.0, 150 * M_PI / 180, *lc.spectrum, Fluid{});
  EXPECT_DOUBLE_EQ(a[1].stats.m0, direct.m0);  // travel frame, heave
  // cos-2s spreads like sqrt(2/s) rad (11.5, 5.7, 2.9 deg for s = 50, 200, 800): the significant heave, roll and
  // pitch approach the long-crested ones as s grows, the difference falling like 1/s (the mean of |H|^2 over the
  // spread differs from its centre value by its curvature times the variance 2/s): each fourfold s divides the
  // difference by about 4 (measured 3.6-4.0; pitch, the smallest, 2.6 then 3.6), so the ratio lies in [0.2, 0.45]
  for (int j : {1, 2, 3}) {
    double prev = NAN;
    for (int k = 1; k <= 3; ++k) {
      const double dev = std::abs(a[10 * k + j].stats.significant() / a[j].stats.significant() - 1.0);
      if (k > 1) {
        EXPECT_GT(dev / prev, 0.2) << "mode " << j << " s index " << k;
        EXPECT_LT(dev / prev, 0.45) << "mode " << j << " s index " << k;
      }
      prev = dev;
    }
  }
}

}  // namespace
}  // namespace driftstrip
