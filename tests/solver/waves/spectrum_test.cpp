// SPDX-License-Identifier: GPL-3.0-or-later
// Wave spectra and spreading against their definitions (DNV-RP-C205 2010, section 3.5) and a public
// implementation's numbers: m0 = Hs^2 / 16, the stated periods, JONSWAP's period ratios, spreading integrals.
#include "solver/waves/spectrum.h"

#include <gtest/gtest.h>

#include <cmath>

namespace driftstrip {
namespace {

/// Hs, T1 = 2 pi m0 / m1, Tz = 2 pi sqrt(m0 / m2), Tp (argmax) of a spectrum by its moments over [0.02, 400] rad/s
/// (the omega^-5 tails beyond 400 rad/s are below 1e-5 of m2 for these periods).
struct Periods {
  double hs, t1, tz, tp;
};
Periods periods(const WaveSpectrum& s) {
  auto m = [&](int n) { return spectral_moment(s, n, 0.02, 4, 100000) + spectral_moment(s, n, 4, 400, 20000); };
  const double m0 = m(0), m1 = m(1), m2 = m(2);
  double best = 0, wp = 0;
  for (double w = 0.02; w < 40; w += 1e-3)
    if (s.density(w) > best) best = s.density(w), wp = w;
  for (double w = wp - 1e-3; w < wp + 1e-3; w += 1e-7)  // refine the peak
    if (s.density(w) > best) best = s.density(w), wp = w;
  return {4 * std::sqrt(m0), 2 * M_PI * m0 / m1, 2 * M_PI * std::sqrt(m0 / m2), 2 * M_PI / wp};
}

TEST(Spectrum, PiersonMoskowitzHasItsHsAndTp) {
  for (double tp : {6.0, 10.0, 15.0}) {
    const Periods p = periods(PiersonMoskowitz(3.0, tp));
    EXPECT_NEAR(p.hs / 3.0, 1.0, 1e-4) << tp;  // m0 = Hs^2 / 16 (DNV-RP-C205 eq. 3.5.5.1 integrates exactly)
    EXPECT_NEAR(p.tp / tp, 1.0, 1e-4) << tp;
    // closed forms: m_n = Gamma(1 - n/4) (5/4)^(n/4) wp^n m0, so Tz / Tp = (4/5)^(1/4) / pi^(1/4) = 0.71036 and
    // T1 / Tp = 1 / (Gamma(3/4) (5/4)^(1/4)) = 0.77177
    EXPECT_NEAR(p.tz / tp, std::pow(0.8, 0.25) / std::pow(M_PI, 0.25), 1e-4) << tp;
    EXPECT_NEAR(p.t1 / tp, 1.0 / (std::tgamma(0.75) * std::pow(1.25, 0.25)), 1e-4) << tp;
    // DNV-RP-C205's polynomial fits at gamma = 1 carry the fit error: 1.1e-3 (Tz) and 1.7e-3 (T1)
    EXPECT_NEAR(p.tz / tp, Jonswap::tz_over_tp(1.0), 2e-3) << tp;
    EXPECT_NEAR(p.t1 / tp, Jonswap::t1_over_tp(1.0), 2e-3) << tp;
  }
}

TEST(Spectrum, IttcTwoParameterHasItsHsAndPeriod) {
  // A = 173 Hs^2 / T1^4, B = 691 / T1^4 (or 123 / 495 with Tz): S = A w^-5 exp(-B w^-4) has m0 = A / (4 B) exactly,
  // so the three-digit constants give Hs sqrt(4 A / B) / Hs = sqrt(4 * 173 / 691) = 1.00073 with T1 and
  // sqrt(4 * 123 / 495) = 0.99697 with Tz: Hs is checked against that, the periods to 1e-3.
  for (double t : {5.0, 8.0, 12.0}) {
    const Periods a = periods(IttcTwoParameter::from_t1(4.0, t));
    EXPECT_NEAR(a.hs / 4.0, std::sqrt(4.0 * 173.0 / 691.0), 1e-4) << t;
    EXPECT_NEAR(a.t1 / t, 1.0, 1e-3) << t;
    const Periods b = periods(IttcTwoParameter::from_tz(4.0, t));
    EXPECT_NEAR(b.hs / 4.0, std::sqrt(4.0 * 123.0 / 495.0), 1e-4) << t;
    EXPECT_NEAR(b.tz / t, 1.0, 1e-3) << t;
  }
}

TEST(Spectrum, JonswapPeriodsAndNormalisation) {
  for (double gamma : {1.0, 2.0, 3.3, 5.0}) {
    // exact normalisation: m0 = Hs^2 / 16 to 1e-4; DNV's A_gamma = 1 - 0.287 ln gamma is an approximation
    const Periods e = periods(Jonswap(3.0, 10.0, gamma, Jonswap::Normalisation::Exact));
    EXPECT_NEAR(e.hs / 3.0, 1.0, 1e-4) << gamma;
    EXPECT_NEAR(e.tp / 10.0, 1.0, 1e-4) << gamma;
    // the period ratios of DNV-RP-C205 eqs. 3.5.5.7-8 (polynomial fits in gamma)
    EXPECT_NEAR(e.tz / 10.0, Jonswap::tz_over_tp(gamma), 2e-3) << gamma;
    EXPECT_NEAR(e.t1 / 10.0, Jonswap::t1_over_tp(gamma), 2e-3) << gamma;
    const Periods d = periods(Jonswap(3.0, 10.0, gamma));
    EXPECT_NEAR(d.hs / 3.0, 1.0, 0.01) << gamma;
  }
  // DNV-RP-C205 eq. 3.5.5.5
  EXPECT_DOUBLE_EQ(Jonswap::default_gamma(4.0, 7.0), 5.0);  // Tp / sqrt(Hs) = 3.5
  EXPECT_NEAR(Jonswap::default_gamma(4.0, 8.4), std::exp(5.75 - 1.15 * 4.2), 1e-12);
  EXPECT_DOUBLE_EQ(Jonswap::default_gamma(1.0, 6.0), 1.0);
}

TEST(Spectrum, JonswapAgainstAPublicImplementation) {
  // Hs 2 m, Tp 10 s, gamma 3.3 at omega = linspace(0.1, pi, 10): the values of the ndspec crate's JONSWAP test
  // (DNV form with A_gamma = 1 - 0.287 ln gamma), as quoted in the project's working references.
  const double expect[10] = {0, 0.03985516, 0.27677771, 0.06581066, 0.01900272, 0.00684205, 0.0029088, 0.00139781, 0.00073696, 0.00041764};
  const Jonswap j(2.0, 10.0, 3.3);
  for (int i = 0; i < 10; ++i) {
    const double w = 0.1 + (M_PI - 0.1) * i / 9;
    EXPECT_NEAR(j.density(w), expect[i], 1e-7 + 1e-6 * expect[i]) << w;
  }
}

TEST(Spectrum, OchiHubbleAddsItsParts) {
  // Hs^2 = Hs1^2 + Hs2^2 (each part integrates to Hs_j^2 / 16); with lambda = 1 a part is Pierson-Moskowitz
  const OchiHubble o(2.0, 14.0, 2.0, 3.0, 8.0, 1.0);
  EXPECT_NEAR(periods(o).hs / std::sqrt(4.0 + 9.0), 1.0, 1e-4);
  const OchiHubble pm_only(0.0, 10.0, 1.0, 3.0, 9.0, 1.0);
  const PiersonMoskowitz pm(3.0, 9.0);
  for (double w : {0.4, 0.7, 1.0, 2.0}) EXPECT_NEAR(pm_only.density(w), pm.density(w), 1e-12 * pm.density(w) + 1e-15);
}

TEST(Spectrum, TabulatedInterpolatesAndRefusesBadTables) {
  const TabulatedSpectrum t({0.5, 1.0, 2.0}, {1.0, 3.0, 1.0});
  EXPECT_DOUBLE_EQ(t.density(0.75), 2.0);
  EXPECT_DOUBLE_EQ(t.density(2.5), 0.0);
  EXPECT_NEAR(spectral_moment(t, 0, 0.5, 2.0), 0.5 * 2.0 + 1.0 * 2.0, 1e-9);
  EXPECT_THROW(TabulatedSpectrum({1.0, 0.5}, {1.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(TabulatedSpectrum({0.5, 1.0}, {1.0, -1.0}), std::invalid_argument);
}

TEST(Spreading, IntegratesToOneWithThePublishedValues) {
  auto integral = [](const DirectionalSpreading& d) {
    double s = 0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) s += d.density(-M_PI + 2 * M_PI * (i + 0.5) / n);
    return s * 2 * M_PI / n;
  };
  for (double s : {1.0, 2.0, 10.0, 60.0}) EXPECT_NEAR(integral(Cos2sSpreading(s)), 1.0, 1e-9) << s;
  for (double n : {2.0, 4.0, 10.0}) EXPECT_NEAR(integral(CosNSpreading(n)), 1.0, 1e-9) << n;
  // cos-2s with s = 2 at 0, 45 and 90 degrees: 0.4244, 0.3092, 0.1061 (Gamma(3) / (2 sqrt(pi) Gamma(2.5)) cos^4(theta/2))
  const Cos2sSpreading c(2.0);
  EXPECT_NEAR(c.density(0), 0.4244, 5e-5);
  EXPECT_NEAR(c.density(M_PI / 4), 0.3092, 5e-5);
  EXPECT_NEAR(c.density(M_PI / 2), 0.1061, 5e-5);
  // s -> infinity tends to long-crested: cos^2s(theta/2) ~ exp(-s theta^2 / 4), a spread of sqrt(2/s) rad, so the
  // share within +-20 deg grows with s towards 1 (s = 150: 3 standard deviations, 0.997)
  auto within = [](double s) {
    const Cos2sSpreading d(s);
    const double a = 20 * M_PI / 180;
    double sum = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) sum += d.density(-a + 2 * a * (i + 0.5) / n);
    return sum * 2 * a / n;
  };
  EXPECT_LT(within(10), within(50));
  EXPECT_LT(within(50), within(150));
  EXPECT_NEAR(within(150), std::erf((20 * M_PI / 180) / std::sqrt(2.0 / 150) / std::sqrt(2.0)), 2e-3);
}

}  // namespace
}  // namespace driftstrip
