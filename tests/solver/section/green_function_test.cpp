// SPDX-License-Identifier: GPL-3.0-or-later
// The Green-function seam: the deep-water kernel behind GreenFunction gives, row by row, the panel integrals
// of the reference integrator (green2d.h, itself checked against adaptive quadrature), for two pieces.
#include "solver/section/green_function.h"

#include <gtest/gtest.h>

#include <cmath>

#include "solver/section/detail/dense_kernels.h"
#include "solver/section/green2d.h"

namespace driftstrip {
namespace {

TEST(GreenFunction, DeepWaterRowsEqualTheReferenceIntegrator) {
  // a semicircle of radius 1 (12 panels) and a submerged circle of radius 0.3 at depth 1.5 (8 panels, closed)
  PanelledPieces p;
  std::vector<Eigen::Vector2d> a, b;
  for (int i = 0; i <= 12; ++i) {
    const double t = M_PI * i / 12;
    a.emplace_back(-std::cos(t), -std::sin(t));
  }
  for (int i = 0; i <= 8; ++i) {
    const double t = 2 * M_PI * i / 8;
    b.emplace_back(0.3 * std::cos(t) + 2.5, -1.5 + 0.3 * std::sin(t));
  }
  for (const auto* nodes : {&a, &b}) {
    std::vector<Eigen::Vector2d> n;
    for (std::size_t i = 0; i + 1 < nodes->size(); ++i) {
      const Eigen::Vector2d t = ((*nodes)[i + 1] - (*nodes)[i]).normalized();
      n.emplace_back(t.y(), -t.x());
    }
    p.first_panel.push_back(p.panel_count);
    p.panel_count += static_cast<int>(n.size());
    p.nodes.push_back(*nodes);
    p.normals.push_back(n);
  }
  const auto g = make_green_function(GreenFunctionKind::DeepWater, p, KernelIsa::kScalar);
  EXPECT_EQ(g->name(), "deep water");
  std::vector<Eigen::Vector2d> pts{0.5 * (a[3] + a[4]), Eigen::Vector2d(0.4, 0.0), Eigen::Vector2d(1.7, -0.8)};
  const auto rows = g->rows(pts, {3, -1, -1});
  const double K = 1.3;
  g->set_wave_number(K);
  detail::SplitRows A, S;
  A.reshape_for_overwrite(3, p.panel_count);
  S.reshape_for_overwrite(3, p.panel_count);
  g->wave_rows(*rows, 0, A, S);
  for (std::size_t pc = 0; pc < 2; ++pc) {
    PolylineGreenIntegrator ref(K, p.nodes[pc], p.normals[pc]);
    std::vector<PanelIntegral> out(ref.number_of_panels());
    for (int r = 0; r < 3; ++r) {
      ref.integrate(pts[r], pc == 0 && r == 0 ? 3 : -1, out.data());
      for (int j = 0; j < ref.number_of_panels(); ++j) {
        const int col = p.first_panel[pc] + j;
        EXPECT_NEAR(S.row_re(r)[col], out[j].g.real(), 1e-14) << r << " " << col;
        EXPECT_NEAR(S.row_im(r)[col], out[j].g.imag(), 1e-14) << r << " " << col;
        EXPECT_NEAR(A.row_re(r)[col], out[j].dg_dn.real(), 1e-14) << r << " " << col;
        EXPECT_NEAR(A.row_im(r)[col], out[j].dg_dn.imag(), 1e-14) << r << " " << col;
      }
    }
  }
}

}  // namespace
}  // namespace driftstrip
