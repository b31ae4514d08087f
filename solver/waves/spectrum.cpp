// SPDX-License-Identifier: GPL-3.0-or-later
#include "solver/waves/spectrum.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace driftstrip {
namespace {

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(what);
}

/// Pierson-Moskowitz shape (DNV-RP-C205 eq. 3.5.5.1).
double pm(double hs, double wp, double w) {
  if (!(w > 0)) return 0.0;
  const double r = wp / w;
  return 5.0 / 16.0 * hs * hs * std::pow(wp, 4) * std::pow(w, -5) * std::exp(-1.25 * r * r * r * r);
}

}  // namespace

PiersonMoskowitz::PiersonMoskowitz(double hs, double tp) : hs_(hs), wp_(2 * M_PI / tp) {
  require(hs > 0 && tp > 0 && std::isfinite(hs) && std::isfinite(tp), "pierson-moskowitz: Hs and Tp must be positive");
}
double PiersonMoskowitz::density(double w) const { return pm(hs_, wp_, w); }

IttcTwoParameter IttcTwoParameter::from_t1(double hs, double t1) {
  require(hs > 0 && t1 > 0, "ittc: Hs and T1 must be positive");
  return IttcTwoParameter(173.0 * hs * hs / std::pow(t1, 4), 691.0 / std::pow(t1, 4));
}
IttcTwoParameter IttcTwoParameter::from_tz(double hs, double tz) {
  require(hs > 0 && tz > 0, "ittc: Hs and Tz must be positive");
  return IttcTwoParameter(123.0 * hs * hs / std::pow(tz, 4), 495.0 / std::pow(tz, 4));
}
double IttcTwoParameter::density(double w) const { return w > 0 ? a_ * std::pow(w, -5) * std::exp(-b_ * std::pow(w, -4)) : 0.0; }

Jonswap::Jonswap(double hs, double tp, double gamma, Normalisation norm) : hs_(hs), wp_(2 * M_PI / tp), gamma_(gamma) {
  require(hs > 0 && tp > 0 && std::isfinite(hs) && std::isfinite(tp), "jonswap: Hs and Tp must be positive");
  require(gamma >= 1 && gamma <= 20, "jonswap: gamma must be from 1 to 20");
  if (norm == Normalisation::Dnv) {
    a_gamma_ = 1.0 - 0.287 * std::log(gamma);
  } else {
    // exact: the shape's m0 made Hs^2 / 16, numerically over [0.15, 30] omega_p (below, exp(-1.25 (wp/w)^4) < 1e-100)
    // plus the omega^-5 tail beyond, where gamma's factor is 1: (5/16) Hs^2 wp^4 / (4 w_hi^4)
    a_gamma_ = 1.0;
    struct Shape final : WaveSpectrum {
      const Jonswap* j;
      std::string name() const override { return ""; }
      double density(double w) const override { return j->shape(w); }
    } s;
    s.j = this;
    const double tail = 5.0 / 64.0 * hs * hs * std::pow(1.0 / 30.0, 4);
    a_gamma_ = hs * hs / 16.0 / (spectral_moment(s, 0, 0.15 * wp_, 30.0 * wp_, 60000) + tail);
  }
}
double Jonswap::shape(double w) const {
  if (!(w > 0)) return 0.0;
  const double sigma = w <= wp_ ? 0.07 : 0.09;
  const double d = (w - wp_) / (sigma * wp_);
  return pm(hs_, wp_, w) * std::pow(gamma_, std::exp(-0.5 * d * d));
}
double Jonswap::density(double w) const { return a_gamma_ * shape(w); }
double Jonswap::default_gamma(double hs, double tp) {
  const double k = tp / std::sqrt(hs);
  if (k <= 3.6) return 5.0;
  if (k < 5.0) return std::exp(5.75 - 1.15 * k);
  return 1.0;
}
double Jonswap::tz_over_tp(double g) { return 0.6673 + 0.05037 * g - 0.006230 * g * g + 0.0003341 * g * g * g; }
double Jonswap::t1_over_tp(double g) { return 0.7303 + 0.04936 * g - 0.006556 * g * g + 0.0003610 * g * g * g; }

OchiHubble::OchiHubble(double hs1, double tp1, double l1, double hs2, double tp2, double l2) {
  require(hs1 >= 0 && hs2 >= 0 && hs1 + hs2 > 0 && tp1 > 0 && tp2 > 0 && l1 > 0 && l2 > 0,
          "ochi-hubble: Hs >= 0, Tp > 0 and lambda > 0 for both parts");
  hs_[0] = hs1, hs_[1] = hs2, wp_[0] = 2 * M_PI / tp1, wp_[1] = 2 * M_PI / tp2, lambda_[0] = l1, lambda_[1] = l2;
}
double OchiHubble::density(double w) const {
  if (!(w > 0)) return 0.0;
  double s = 0;
  for (int j = 0; j < 2; ++j) {
    const double l = lambda_[j], c = (4 * l + 1) / 4, wp4 = std::pow(wp_[j], 4);
    s += 0.25 * std::pow(c * wp4, l) / std::tgamma(l) * hs_[j] * hs_[j] / std::pow(w, 4 * l + 1) * std::exp(-c * wp4 / std::pow(w, 4));
  }
  return s;
}

TabulatedSpectrum::TabulatedSpectrum(std::vector<double> w, std::vector<double> s) : w_(std::move(w)), s_(std::move(s)) {
  require(w_.size() >= 2 && w_.size() == s_.size(), "tabulated spectrum: at least two (omega, S) pairs");
  for (std::size_t i = 0; i < w_.size(); ++i) {
    require(std::isfinite(w_[i]) && std::isfinite(s_[i]) && s_[i] >= 0 && w_[i] > 0, "tabulated spectrum: omega > 0 and S >= 0");
    if (i) require(w_[i] > w_[i - 1], "tabulated spectrum: omega must increase");
  }
}
double TabulatedSpectrum::density(double w) const {
  if (w < w_.front() || w > w_.back()) return 0.0;
  const auto it = std::upper_bound(w_.begin(), w_.end(), w);
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(it - w_.begin()), w_.size() - 1);
  const double t = (w - w_[i - 1]) / (w_[i] - w_[i - 1]);
  return s_[i - 1] + t * (s_[i] - s_[i - 1]);
}

double spectral_moment(const WaveSpectrum& s, int n, double lo, double hi, int intervals) {
  require(hi > lo && intervals >= 2, "spectral_moment: need hi > lo and intervals >= 2");
  if (intervals % 2) ++intervals;
  const double h = (hi - lo) / intervals;
  double sum = 0;
  for (int i = 0; i <= intervals; ++i) {
    const double w = lo + i * h;
    const double f = std::pow(w, n) * s.density(w);
    sum += f * (i == 0 || i == intervals ? 1.0 : (i % 2 ? 4.0 : 2.0));
  }
  return sum * h / 3.0;
}

// The normalising constants through lgamma: Gamma itself overflows beyond 171.
CosNSpreading::CosNSpreading(double n) : n_(n), c_(std::exp(std::lgamma(1 + n / 2) - std::lgamma(0.5 + n / 2)) / std::sqrt(M_PI)) {
  require(n > 0 && n <= 2000, "cos-n spreading: n from 0 to 2000");
}
double CosNSpreading::density(double theta) const {
  const double t = std::remainder(theta, 2 * M_PI);
  return std::abs(t) < M_PI / 2 ? c_ * std::pow(std::cos(t), n_) : 0.0;
}

Cos2sSpreading::Cos2sSpreading(double s) : s_(s), c_(std::exp(std::lgamma(s + 1) - std::lgamma(s + 0.5)) / (2 * std::sqrt(M_PI))) {
  require(s > 0 && s <= 1000, "cos-2s spreading: s from 0 to 1000");
}
double Cos2sSpreading::density(double theta) const {
  const double t = std::remainder(theta, 2 * M_PI);
  return c_ * std::pow(std::cos(0.5 * t), 2 * s_);
}

}  // namespace driftstrip
