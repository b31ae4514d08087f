// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of solver/section/uniform_stream_green: the ray integral against quadrature, the still-water limit
// against green2d, the free-surface condition with the stream, the mirror and reversed-flow symmetries, the
// radiated waves (the upstream wave only for tau < 1/4), and the panel integrals against quadrature.
#include "solver/section/uniform_stream_green.h"

#include "solver/section/green2d.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace driftstrip {
namespace {

using cd = std::complex<double>;
using Eigen::Vector2d;
constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.81;

/// Composite Simpson rule of f over [a, b] with n (even) intervals.
cd simpson(const std::function<cd(double)>& f, double a, double b, int n) {
  const double h = (b - a) / n;
  cd s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return s * h / 3.0;
}

/// int_0^inf e^{-kZ} / (k - a -/+ i0) dk by quadrature: the principal value with the pole subtracted on [0, 2a], the
/// tail to where e^{-k Re Z} < 1e-17, plus +/- i pi e^{-aZ}.
cd ray_by_quadrature(double a, int pole, cd Z) {
  const cd ea = std::exp(-a * Z);
  auto near = [&](double k) { return std::abs(k - a) < 1e-12 ? cd(-Z * ea) : (std::exp(-k * Z) - ea) / (k - a); };
  const double kmax = 2.0 * a + 40.0 / Z.real();
  const cd pv = simpson(near, 0.0, 2.0 * a, 20000) + simpson([&](double k) { return std::exp(-k * Z) / (k - a); }, 2.0 * a, kmax, 400000);
  return pv + double(pole) * cd(0.0, kPi) * ea;
}

TEST(StreamRayIntegral, RealPolesMatchQuadrature) {
  for (double a : {0.3, 1.0, 4.0})
    for (int pole : {+1, -1})
      for (cd Z : {cd(0.7, 0.0), cd(0.5, -1.3), cd(0.5, 1.3), cd(2.0, 0.4), cd(0.4, -6.0)}) {
        const cd got = stream_ray_integral(cd(a), pole, Z), want = ray_by_quadrature(a, pole, Z);
        EXPECT_NEAR(std::abs(got - want), 0.0, 1e-7 * (1.0 + std::abs(want))) << "a " << a << " pole " << pole << " Z " << Z;
      }
}

TEST(StreamRayIntegral, ComplexRootsMatchQuadrature) {
  // the last Z puts -aZ exactly on the negative real axis for a = 1 + 0.8i (the ray starts on E1's cut)
  for (cd a : {cd(1.0, 0.8), cd(1.0, -0.8), cd(-0.5, 2.0), cd(3.0, -0.2)})
    for (cd Z : {cd(0.7, 0.0), cd(0.5, -1.3), cd(0.5, 1.3), cd(1.5, -4.0), cd(1.5, 4.0), cd(1.0, -0.8)}) {
      const double kmax = 40.0 / Z.real();
      const cd want = simpson([&](double k) { return std::exp(-k * Z) / (k - a); }, 0.0, kmax, 400000);
      const cd got = stream_ray_integral(a, 0, Z);
      EXPECT_NEAR(std::abs(got - want), 0.0, 1e-8 * (1.0 + std::abs(want))) << "a " << a << " Z " << Z;
    }
}

TEST(UniformStreamGreen, StillWaterIsTheDeepWaterSource) {
  const double omega = 0.9;
  const UniformStreamGreen g(omega, 0.0, kG);
  for (const auto& [p, q] : std::vector<std::pair<Vector2d, Vector2d>>{
           {{0.3, -1.0}, {-2.0, -0.5}}, {{4.0, -0.2}, {1.0, -3.0}}, {{0.0, -2.0}, {0.0, -0.7}}, {{-7.0, 0.0}, {2.0, -1.0}}}) {
    const UniformStreamGreen::Point got = g.at(p, q);
    const GreenPoint want = green2d(p, q, omega * omega / kG);
    EXPECT_NEAR(std::abs(got.value - want.split.value()), 0.0, 1e-12 * std::abs(want.split.value())) << p.transpose();
    EXPECT_NEAR((got.grad_q - want.grad_q).norm(), 0.0, 1e-12 * want.grad_q.norm()) << p.transpose();
  }
  ASSERT_EQ(g.waves().size(), 2u);
  for (const StreamWave& w : g.waves()) EXPECT_DOUBLE_EQ(w.k_1_m, omega * omega / kG);
}

/// (-i omega + W d/dy)^2 G + g dG/dz at z = 0 relative to g |dG/dz|, by differences of the field point.
double free_surface_residual(const UniformStreamGreen& g, double omega, double W, const Vector2d& q, double y) {
  const double h = 1e-3;
  auto G = [&](double yy, double zz) { return g.at(Vector2d(yy, zz), q).value; };
  const cd g0 = G(y, 0.0);
  const cd gy = (G(y - 2 * h, 0) - 8.0 * G(y - h, 0) + 8.0 * G(y + h, 0) - G(y + 2 * h, 0)) / (12 * h);
  const cd gyy = (-G(y - 2 * h, 0) + 16.0 * G(y - h, 0) - 30.0 * g0 + 16.0 * G(y + h, 0) - G(y + 2 * h, 0)) / (12 * h * h);
  // one-sided fourth-order difference into the fluid
  const cd gz = (25.0 * g0 - 48.0 * G(y, -h) + 36.0 * G(y, -2 * h) - 16.0 * G(y, -3 * h) + 3.0 * G(y, -4 * h)) / (12 * h);
  const cd io(0.0, omega);
  const cd lhs = -omega * omega * g0 - 2.0 * io * W * gy + W * W * gyy + kG * gz;
  return std::abs(lhs) / (kG * std::abs(gz));
}

TEST(UniformStreamGreen, SatisfiesTheFreeSurfaceConditionWithTheStream) {
  const Vector2d q(0.4, -1.2);
  for (double W : {0.8, -0.8, 2.5, -2.5})
    for (double omega : {0.6, 1.4}) {
      const UniformStreamGreen g(omega, W, kG);
      for (double y : {-6.0, -1.0, 0.9, 5.0})
        EXPECT_LT(free_surface_residual(g, omega, W, q, y), 2e-5) << "W " << W << " omega " << omega << " tau " << g.tau() << " y " << y;
    }
}

TEST(UniformStreamGreen, UpstreamWaveOnlyBelowTheCriticalTau) {
  const double W = 1.5;
  for (double omega : {0.5, 1.2, 2.0, 3.0}) {
    const UniformStreamGreen g(omega, W, kG);
    const auto waves = g.waves();
    const bool below = g.tau() < 0.25;
    EXPECT_EQ(waves.size(), below ? 4u : 2u) << "tau " << g.tau();
    int upstream = 0;
    for (const StreamWave& w : waves) {
      // the radiation condition's side is the side the energy leaves to
      EXPECT_EQ(w.group_velocity_m_s > 0 ? 1 : -1, w.towards) << "k " << w.k_1_m;
      upstream += w.towards < 0;
      // on its half's dispersion relation (omega - W side k)^2 = g k
      EXPECT_NEAR(std::pow(omega - W * w.side * w.k_1_m, 2), kG * w.k_1_m, 1e-9 * kG * w.k_1_m) << "k " << w.k_1_m;
    }
    EXPECT_EQ(upstream, below ? 1 : 0);
  }
  EXPECT_THROW(UniformStreamGreen(kG / (4 * W), W, kG), std::invalid_argument);
}

TEST(UniformStreamGreen, SmallStreamTendsToStillWater) {
  // away from the free surface the short waves (2 pi W^2 / g) are gone and G is the deep-water source to O(tau)
  const double omega = 1.0;
  const Vector2d p(0.3, -1.0), q(-2.0, -0.5);
  const cd still = UniformStreamGreen(omega, 0.0, kG).at(p, q).value;
  double prev = 0.0;
  for (double W : {1e-2, 1e-3}) {
    const double d = std::abs(UniformStreamGreen(omega, W, kG).at(p, q).value - still);
    if (prev > 0.0) {
      EXPECT_NEAR(prev / d, 10.0, 1.0) << "first order in W";
    }
    prev = d;
  }
  EXPECT_LT(prev, 1e-2 * std::abs(still));
}

TEST(UniformStreamGreen, PanelIntegralsMatchQuadrature) {
  const double omega = 1.2;
  const Vector2d a(1.0, -0.3), b(1.6, -1.5);
  const Vector2d n = Vector2d((b - a).y(), -(b - a).x()).normalized();
  for (double W : {0.0, 0.9, -2.0})
    for (const Vector2d& p : {Vector2d(-1.0, -0.8), Vector2d(1.2, -2.5), Vector2d(3.0, 0.0)}) {
      const UniformStreamGreen g(omega, W, kG);
      const auto [gi, dgi] = g.panel(p, a, b, n, false);
      const double L = (b - a).norm();
      const cd wg = simpson([&](double s) { return g.at(p, a + (b - a) * (s / L)).value; }, 0.0, L, 2000);
      const cd wd = simpson([&](double s) { return n.cast<cd>().dot(g.at(p, a + (b - a) * (s / L)).grad_q); }, 0.0, L, 2000);
      EXPECT_NEAR(std::abs(gi - wg), 0.0, 1e-9 * std::abs(wg)) << "W " << W << " p " << p.transpose();
      EXPECT_NEAR(std::abs(dgi - wd), 0.0, 1e-9 * (std::abs(wd) + 1e-3)) << "W " << W << " p " << p.transpose();
    }
}

}  // namespace
}  // namespace driftstrip
