// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the deep-water 2D Green function (solver/section/green2d.h).
//
// Sources of the checks:
//  * docs/theory.md §2 [C] W/F table (wave part W = -2 Re F - 2 pi i e^{-Z});
//  * the defining properties of the pulsating source (docs/theory.md §2, Mackay 2021; Wehausen & Laitone
//    1960 §13): free-surface condition dG/dz = K G on z = 0, Laplace equation, reciprocity G(p,q) = G(q,p),
//    outgoing far field -2 pi i e^{K(z+zeta)} e^{iK|y-xi|} (time factor e^{-i omega t});
//  * the closed-form panel integrals (straight segments as in Frank 1967, NSRDC Rep. 2375; E1-based wave
//    part) against adaptive Gauss-Legendre quadrature of the point values.
#include "solver/section/green2d.h"
#include "solver/section/detail/panel_rows.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <functional>
#include <vector>

namespace driftstrip {
namespace {

using cd = std::complex<double>;
using Eigen::Vector2d;
constexpr double kPi = 3.14159265358979323846;

double rel_err(cd a, cd b) { return std::abs(a - b) / std::abs(b); }

TEST(Green2d, FastAtan2MatchesLibm) {
  // detail::fast_atan2 (Cephes kernel) against std::atan2 over all quadrants, tiny and huge ratios and the
  // signed-zero cases the Green function relies on (atan2(+0, x<0) = +pi: upper side of the E1 cut).
  double worst = 0.0;
  unsigned s = 12345u;
  auto rnd = [&] {
    s = s * 1664525u + 1013904223u;
    return (s >> 8) / double(1u << 24) * 2.0 - 1.0;
  };
  for (int i = 0; i < 200000; ++i) {
    const double y = rnd() * std::pow(10.0, 6.0 * rnd()), x = rnd() * std::pow(10.0, 6.0 * rnd());
    worst = std::max(worst, std::abs(detail::fast_atan2(y, x) - std::atan2(y, x)));
  }
  EXPECT_LT(worst, 1e-15);  // a few ulp of pi
  for (double y : {0.0, -0.0, 1.0, -1.0}) {
    for (double x : {0.0, -0.0, 1.0, -1.0}) EXPECT_EQ(detail::fast_atan2(y, x), std::atan2(y, x)) << y << " " << x;
  }
  std::printf("[ worst ] fast_atan2 - std::atan2: %.2e\n", worst);
}

TEST(Green2d, NotesWaveTable) {
  // docs/theory.md §2, W column (12 significant digits).
  struct Row {
    double V, X;
    cd W;
  };
  const Row rows[] = {{0.5, 0.0, {0.550996597103, -3.81094452946}}, {0.5, 1.0, {2.97904208716, -2.0590621168}},
                      {2.0, 0.3, {1.34765307706, -0.812357642373}}, {0.1, 5.0, {-5.51268916653, -1.61269360852}},
                      {1.0, 1.0, {2.17981116338, -1.24888430409}},  {4.0, 10.0, {-0.00865592820017, 0.0965608157047}}};
  for (const Row& r : rows) EXPECT_LT(rel_err(green2d_wave(r.V, r.X), r.W), 1e-10) << r.V << " " << r.X;
}

TEST(Green2d, SplitEqualsNotesForm) {
  // G = log(r1/r3) + W  (docs/theory.md §2, second line) must equal log r1 + log r3 + G_reg.
  const double K = 1.3;
  const Vector2d pts[][2] = {
      {{0.2, -0.5}, {1.1, -0.3}}, {{0.0, -1e-4}, {1e-4, -2e-4}}, {{-3.0, -2.0}, {4.0, -0.1}}, {{0.5, 0.0}, {0.5, -0.7}}};
  for (const auto& pq : pts) {
    const Vector2d p = pq[0], q = pq[1];
    const double r1 = (p - q).norm(), r3 = (p - Vector2d(q.x(), -q.y())).norm();
    const cd ref = std::log(r1 / r3) + green2d_wave(-K * (p.y() + q.y()), K * std::abs(p.x() - q.x()));
    EXPECT_LT(rel_err(green2d(p, q, K).split.value(), ref), 1e-12) << p.transpose() << " | " << q.transpose();
  }
}

TEST(Green2d, FreeSurfaceCondition) {
  // dG/dz - K G = 0 on z = 0 (docs/theory.md §2, K = omega^2/g), in the field and in the source variable.
  for (double K : {0.05, 1.0, 7.0}) {
    for (const Vector2d& q : {Vector2d(0.3, -0.4), Vector2d(-1.0, -0.05), Vector2d(2.0, -2.0)}) {
      const Vector2d p(0.1, 0.0);
      const GreenPoint g = green2d(p, q, K);
      const cd res = g.grad_p.y() - K * g.split.value();
      EXPECT_LT(std::abs(res), 1e-11 * (1.0 + std::abs(g.grad_p.y()))) << "K " << K << " q " << q.transpose();
      const GreenPoint h = green2d(q, p, K);  // source on the surface
      EXPECT_LT(std::abs(h.grad_q.y() - K * h.split.value()), 1e-11 * (1.0 + std::abs(h.grad_q.y())));
    }
  }
}

TEST(Green2d, Reciprocity) {
  const double K = 0.8;
  const Vector2d p(0.4, -0.3), q(-1.2, -0.9);
  EXPECT_LT(rel_err(green2d(p, q, K).split.value(), green2d(q, p, K).split.value()), 1e-14);
}

TEST(Green2d, GradientsMatchFiniteDifferences) {
  const double K = 1.7, h = 1e-6;
  const Vector2d pairs[][2] = {
      {{0.2, -0.5}, {1.1, -0.3}}, {{0.0, -0.02}, {0.03, -0.01}}, {{-2.0, -1.5}, {1.0, -0.2}}, {{0.5, -0.3}, {0.5 + 1e-9, -0.8}}};
  for (const auto& pq : pairs) {
    const Vector2d p = pq[0], q = pq[1];
    const GreenPoint g = green2d(p, q, K);
    for (int c = 0; c < 2; ++c) {
      const Vector2d e = Vector2d::Unit(c) * h;
      const cd fd_q = (green2d(p, q + e, K).split.value() - green2d(p, q - e, K).split.value()) / (2 * h);
      const cd fd_p = (green2d(p + e, q, K).split.value() - green2d(p - e, q, K).split.value()) / (2 * h);
      const cd fd_reg = (green2d(p, q + e, K).split.regular - green2d(p, q - e, K).split.regular) / (2 * h);
      const double scale = 1.0 + std::abs(g.grad_q(c));
      EXPECT_LT(std::abs(fd_q - g.grad_q(c)), 1e-6 * scale) << "grad_q " << c << " p " << p.transpose();
      EXPECT_LT(std::abs(fd_p - g.grad_p(c)), 1e-6 * (1.0 + std::abs(g.grad_p(c)))) << "grad_p " << c;
      EXPECT_LT(std::abs(fd_reg - g.grad_q_regular(c)), 1e-6 * scale) << "grad_reg " << c;
    }
  }
}

TEST(Green2d, RegularPartIsHarmonic) {
  // Laplacian of G_reg (in q) vanishes away from Z = 0: 5-point stencil, O(h^2) ~ 1e-6.
  const double K = 2.0, h = 1e-3;
  for (const Vector2d& q : {Vector2d(0.3, -0.4), Vector2d(1.5, -0.1), Vector2d(-0.2, -1.3)}) {
    const Vector2d p(0.0, -0.2);
    auto f = [&](const Vector2d& x) { return green2d(p, x, K).split.regular; };
    const cd lap =
        (f(q + Vector2d(h, 0)) + f(q - Vector2d(h, 0)) + f(q + Vector2d(0, h)) + f(q - Vector2d(0, h)) - 4.0 * f(q)) / (h * h);
    EXPECT_LT(std::abs(lap), 1e-4 * K * K) << q.transpose();
  }
}

TEST(Green2d, OutgoingFarField) {
  // G -> -2 pi i e^{K(z+zeta)} e^{iK|y-xi|} (docs/theory.md §2); the remainder decays like 1/X^2.
  const double K = 1.0;
  const Vector2d q(0.0, -0.5);
  double prev = 1.0;
  for (double y : {50.0, 500.0}) {
    const Vector2d p(y, -0.3);
    const cd far = cd(0.0, -2.0 * kPi) * std::exp(K * (p.y() + q.y())) * std::exp(cd(0.0, K * y));
    const double err = std::abs(green2d(p, q, K).split.value() - far);
    EXPECT_LT(err, 2.0 / (K * K * y * y));
    EXPECT_LT(err, prev);
    prev = err;
  }
}

TEST(Green2d, ContinuousAcrossVerticalThroughSource) {
  // X = 0 uses the upper side of the E1 cut; G and its gradient must be continuous (even in y - xi).
  const double K = 1.2;
  const Vector2d q(0.3, -0.6);
  const GreenPoint g0 = green2d(Vector2d(0.3, -0.2), q, K);
  for (double dy : {1e-10, -1e-10}) {
    const GreenPoint g = green2d(Vector2d(0.3 + dy, -0.2), q, K);
    EXPECT_LT(std::abs(g.split.value() - g0.split.value()), 1e-9);
    EXPECT_LT((g.grad_q - g0.grad_q).norm(), 1e-8);
  }
}

// ---------------------------------------------------------------------------------------------------------
// Closed-form panel integrals against adaptive Gauss-Legendre quadrature.

/// Adaptive 10-point Gauss-Legendre on [s0, s1]: bisects until two levels agree to tol.
cd adaptive_gauss(const std::function<cd(double)>& f, double s0, double s1, double tol, int depth = 0) {
  static const double x[5] = {0.1488743389816312, 0.4333953941292472, 0.6794095682990244, 0.8650633666889845, 0.9739065285171717};
  static const double w[5] = {0.2955242247147529, 0.2692667193099963, 0.2190863625159820, 0.1494513491505806, 0.0666713443086881};
  auto gl = [&](double a, double b) {
    const double c = 0.5 * (a + b), h = 0.5 * (b - a);
    cd s = 0.0;
    for (int i = 0; i < 5; ++i) s += w[i] * (f(c - h * x[i]) + f(c + h * x[i]));
    return s * h;
  };
  const double m = 0.5 * (s0 + s1);
  const cd whole = gl(s0, s1), halves = gl(s0, m) + gl(m, s1);
  // The absolute floor 1e-17 stops the bisection where round-off, not truncation, dominates.
  if (std::abs(whole - halves) <= std::max(tol, 1e-17) || depth > 45) return halves;
  return adaptive_gauss(f, s0, m, 0.5 * tol, depth + 1) + adaptive_gauss(f, m, s1, 0.5 * tol, depth + 1);
}

/// Reference integrals over panel a->b by quadrature of the point values, split at the foot of the
/// perpendicular from p and from its image and at the crossing of y = y_p (log and kink points).
PanelIntegral reference_panel(const Vector2d& p, const Vector2d& a, const Vector2d& b, const Vector2d& n, double K,
                              bool p_on_panel) {
  const Vector2d d = b - a;
  const double L = d.norm();
  const Vector2d t = d / L;
  std::vector<double> cuts = {0.0, L};
  auto add_cut = [&](double s) {
    if (s > 1e-12 * L && s < L - 1e-12 * L) cuts.push_back(s);
  };
  add_cut((p - a).dot(t));
  add_cut((Vector2d(p.x(), -p.y()) - a).dot(t));
  if (std::abs(t.x()) > 1e-14) add_cut((p.x() - a.x()) / t.x());
  std::sort(cuts.begin(), cuts.end());
  // Merge coincident cuts (e.g. foot of the perpendicular and y = y_p for a point on the panel): a
  // zero-length piece would put quadrature nodes exactly on the log singularity.
  cuts.erase(std::unique(cuts.begin(), cuts.end(), [&](double x, double y) { return y - x < 1e-12 * L; }), cuts.end());
  PanelIntegral r;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double u = (p - a).dot(t);
    r.g += adaptive_gauss(
        [&](double s) {
          const GreenSplit g = green2d(p, a + s * t, K).split;
          // On the panel, log r1 = log|s - u| exactly (coordinates would round r1 to 0 next to p).
          return p_on_panel ? std::log(std::abs(s - u)) + g.log_r3 + g.regular : g.value();
        },
        cuts[i], cuts[i + 1], 1e-13);
    r.dg_dn += adaptive_gauss(
        [&](double s) {
          const GreenPoint g = green2d(p, a + s * t, K);
          // On the panel itself the log r1 double layer vanishes identically (principal value, w = 0):
          // integrate the log r3 and regular parts only, written out to avoid cancelling 1/r1^2 terms.
          if (p_on_panel) {
            const Vector2d q = a + s * t;
            const double dy = p.x() - q.x(), r3sq = dy * dy + (p.y() + q.y()) * (p.y() + q.y());
            const Eigen::Vector2cd gr = g.grad_q_regular + Eigen::Vector2d(-dy / r3sq, (p.y() + q.y()) / r3sq).cast<cd>();
            return gr(0) * n.x() + gr(1) * n.y();  // (Eigen dot() would conjugate)
          }
          return g.grad_q(0) * n.x() + g.grad_q(1) * n.y();
        },
        cuts[i], cuts[i + 1], 1e-13);
  }
  return r;
}

TEST(Green2d, PanelIntegralsMatchQuadrature) {
  struct Case {
    Vector2d p, a, b;
    double K;
    bool on;
    const char* what;
  };
  auto mid = [](Vector2d a, Vector2d b) { return Vector2d(0.5 * (a + b)); };
  const Vector2d a1(-1.0, 0.0), b1(-0.9, -0.3);
  const Vector2d a2(0.2, -1.0), b2(0.5, -0.95);
  const Case cases[] = {
      {Vector2d(0.3, -0.8), a2, b2, 1.0, false, "far panel"},
      {Vector2d(0.33, -1.01), a2, b2, 1.0, false, "close below the panel"},
      {mid(a2, b2), a2, b2, 0.7, true, "self panel (split at p)"},
      {mid(a1, b1), a1, b1, 2.5, true, "self panel touching the waterline"},
      {Vector2d(-0.5, 0.0), a1, b1, 1.6, false, "lid point, waterline panel"},
      {Vector2d(-0.95, -0.6), Vector2d(-0.95, -0.2), Vector2d(-0.95, -0.5), 1.1, false, "vertical panel, X = 0"},
      {Vector2d(0.0, -0.2), Vector2d(-0.4, -0.5), Vector2d(0.5, -0.7), 3.0, false, "panel crossing y = y_p"},
      {Vector2d(0.0, -0.2), Vector2d(-0.4, -0.5), Vector2d(0.5, -0.7), 0.01, false, "low K"},
      {Vector2d(0.0, -0.5), Vector2d(-0.4, -0.5), Vector2d(0.5, -0.7), 40.0, false, "high K"},
  };
  double worst = 0.0;
  for (const Case& c : cases) {
    const Vector2d d = (c.b - c.a).normalized();
    const Vector2d n(d.y(), -d.x());
    const PanelIntegral ex = integrate_green_panel(c.p, c.a, c.b, n, c.K, c.on);
    const PanelIntegral ref = reference_panel(c.p, c.a, c.b, n, c.K, c.on);
    EXPECT_LT(std::abs(ex.g - ref.g), 1e-10 * (1.0 + std::abs(ref.g))) << c.what << ": " << ex.g << " vs " << ref.g;
    EXPECT_LT(std::abs(ex.dg_dn - ref.dg_dn), 1e-10 * (1.0 + std::abs(ref.dg_dn)))
        << c.what << ": " << ex.dg_dn << " vs " << ref.dg_dn;
    worst = std::max(
        {worst, std::abs(ex.g - ref.g) / (1.0 + std::abs(ref.g)), std::abs(ex.dg_dn - ref.dg_dn) / (1.0 + std::abs(ref.dg_dn))});
  }
  std::printf("[ worst ] closed-form panel integrals vs adaptive Gauss-Legendre: %.2e\n", worst);
}

TEST(Green2d, DoubleLayerOfClosedPolygonIsTwoPi) {
  // Gauss: the sum of int dG/dn_q ds over a closed polygon with outward normals is 2 pi for p inside,
  // pi at a panel midpoint and 0 outside. Only log r1 contributes: log r3 and G_reg are harmonic in q inside
  // the polygon (their singularities, the image point and Z = 0, lie outside), so their flux vanishes.
  // Checks the sign convention of the closed-form double layer and the principal value on the self panel.
  const double K = 1.0;
  std::vector<Vector2d> poly;
  const int m = 24;
  for (int i = 0; i <= m; ++i) {  // counter-clockwise polygon, radius 0.2 about (0, -3): outward = right of travel
    const double th = 2.0 * kPi * i / m;
    poly.emplace_back(0.2 * std::cos(th), -3.0 + 0.2 * std::sin(th));
  }
  std::vector<Vector2d> normals;
  for (int i = 0; i < m; ++i) {
    const Vector2d t = (poly[i + 1] - poly[i]).normalized();
    normals.emplace_back(t.y(), -t.x());
  }
  PolylineGreenIntegrator integ(K, poly, normals);
  std::vector<PanelIntegral> out(m);
  auto total = [&](const Vector2d& p, int self) {
    integ.integrate(p, self, out.data());
    cd s = 0.0;
    for (const auto& o : out) s += o.dg_dn;
    return s;
  };
  EXPECT_LT(std::abs(total(Vector2d(0.05, -3.02), -1) - 2.0 * kPi), 1e-12);
  EXPECT_LT(std::abs(total(0.5 * (poly[3] + poly[4]), 3) - kPi), 1e-12);
  EXPECT_LT(std::abs(total(Vector2d(0.5, -3.0), -1)), 1e-12);
}

TEST(Green2d, ComplexExpKernelsAgree) {
  // detail::complex_exp: the AVX2 path (libmvec exp/sin/cos, < 4 ulp each) against std::exp, cos and sin
  // over the exponents the strip integrals meet (k z from -30 to 0, k y sin chi within +-40), with a tail
  // of 3 (n = 1003, not a multiple of the lane width).
  const int n = 1003;
  std::vector<double> a(n), b(n), r1(n), i1(n), r2(n), i2(n);
  for (int k = 0; k < n; ++k) {
    a[k] = -30.0 * k / (n - 1);
    b[k] = 40.0 * std::sin(0.37 * k);
  }
  detail::complex_exp(n, a.data(), b.data(), r1.data(), i1.data(), KernelIsa::kScalar);
  detail::complex_exp(n, a.data(), b.data(), r2.data(), i2.data(), resolve_isa(KernelIsa::kAvx2));
  double worst = 0;
  for (int k = 0; k < n; ++k) {
    const double mag = std::exp(a[k]);
    worst = std::max(worst, std::hypot(r1[k] - r2[k], i1[k] - i2[k]) / mag);
    EXPECT_NEAR(std::hypot(r1[k], i1[k]), mag, 1e-15 * mag) << k;
  }
  EXPECT_LT(worst, 2e-15);
  std::printf("[ worst ] complex_exp kernels %.1e relative\n", worst);
}

}  // namespace
}  // namespace driftstrip
