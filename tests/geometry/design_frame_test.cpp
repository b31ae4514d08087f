// SPDX-License-Identifier: GPL-3.0-or-later
// Hulls placed wrongly in the design frame, made in the test: each gives a warning naming the fix,
// and the hydrostatics measure draft, KB and KM from the baseline z = 0 whatever the lowest point.
#include "geometry/design_frame.h"

#include <gtest/gtest.h>

#include "geometry/hydrostatics.h"
#include "tests/geometry/test_meshes.h"

namespace driftstrip {
namespace {

bool any_has(const std::vector<std::string>& w, const std::string& text) {
  for (const auto& s : w)
    if (s.find(text) != std::string::npos) return true;
  return false;
}

/// Box L x B x D with midship at x = 0, shifted down by `below` (its bottom at z = -below).
TriangleMesh box_below_baseline(double L, double B, double D, double below) {
  TriangleMesh m = testing::box_mesh(L, B, D, 2, -L / 2);
  for (auto& v : m.vertices) v.z() -= below;
  return m;
}

TEST(DesignFrame, DraftKbKmFromTheBaselineNotTheLowestPoint) {
  // A 100 x 10 box reaching 0.5 m below the baseline, waterline z = 4 m: the wetted box is 4.5 m deep,
  // V = 100 * 10 * 4.5, z_B = (4 - 0.5) / 2 = 1.75 m above the baseline; BM = I / V = B^2 / (12 * 4.5) with the
  // waterplane's second moment I = L B^3 / 12 (the metacentric radius of a box, e.g. Lewis 1988, PNA I, ch. 2).
  const TriangleMesh m = box_below_baseline(100, 10, 8, 0.5);
  const Hydrostatics h = compute_hydrostatics(m, 4.0);
  EXPECT_DOUBLE_EQ(h.draft_m, 4.0);
  EXPECT_NEAR(h.volume_m3, 100 * 10 * 4.5, 1e-8);
  EXPECT_NEAR(h.kb_m, 1.75, 1e-10);
  EXPECT_NEAR(h.km_transverse_m, 1.75 + 100.0 / (12 * 4.5), 1e-10);
  EXPECT_NEAR(h.keel_z_m, -0.5, 1e-12);
  EXPECT_NEAR(h.block_coefficient, 4.5 / 4.0, 1e-10);  // on the moulded draft 4 m: > 1, hence the warning
  const auto w = design_frame_warnings(m, h, true);
  EXPECT_TRUE(any_has(w, "reaches 0.5 m below the baseline z = 0")) << w.size();
  EXPECT_TRUE(any_has(w, "--keel-to-zero"));
  EXPECT_TRUE(any_has(w, "Cb 1.125"));
}

TEST(DesignFrame, KeelOnTheBaselineGivesNoWarning) {
  const TriangleMesh m = box_below_baseline(100, 10, 8, 0.0);
  const Hydrostatics h = compute_hydrostatics(m, 4.0, {1025.0, 100.0});
  EXPECT_TRUE(design_frame_warnings(m, h, true).empty());
  EXPECT_THROW(compute_hydrostatics(m, -0.0), InputError);  // waterline on the baseline
}

TEST(DesignFrame, OriginAtTheSternNamesTheTranslation) {
  // x from 0 (aft perpendicular) to 120 m with Lpp given: the midship section x = 0 is the aft end, the LCB
  // lies half a length forward of it; the fix is --translate -60,0,0.
  const TriangleMesh m = testing::box_mesh(120, 12, 8, 2, 0.0);
  HydrostaticsOptions opt;
  opt.lpp_m = 120.0;
  const Hydrostatics h = compute_hydrostatics(m, 4.0, opt);
  const auto w = design_frame_warnings(m, h, true);
  EXPECT_TRUE(any_has(w, "--translate -60,0,0"));
  EXPECT_TRUE(any_has(w, "LCB x = 60 m lies 50 % of L from midship"));
}

TEST(DesignFrame, HullOnItsSideAndModelScale) {
  // Exported with y up and read as z up: 3 m long, 2 m "wide", 0.15 m "high".
  const TriangleMesh side = testing::box_mesh(3, 2, 0.15, 1, -1.5);
  const auto w = design_frame_warnings(side, compute_hydrostatics(side, 0.1), false);
  EXPECT_TRUE(any_has(w, "--up y"));
  EXPECT_TRUE(any_has(w, "a model, with sea-water density"));
  const TriangleMesh model = testing::box_mesh(3, 0.3, 0.3, 1, -1.5);
  EXPECT_FALSE(any_has(design_frame_warnings(model, compute_hydrostatics(model, 0.1, {1000.0, {}}), false), "sea-water"));
}

}  // namespace
}  // namespace driftstrip
