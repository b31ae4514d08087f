// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file spectrum.h
/// Wave spectra and directional spreading, one class per model with its name (as xdyn's
/// environment_models/WaveSpectralDensity): the one-sided spectral density S(omega) in m^2 s / rad of the wave
/// elevation, and the spreading D(theta) in 1/rad with integral 1. Formulas as DNV-RP-C205 (2010) section 3.5
/// codifies them; the irregular-seas statistics attach to these.
#include <memory>
#include <string>
#include <vector>

namespace driftstrip {

/// A one-sided wave spectrum S(omega), m0 = Int S d omega = Hs^2 / 16.
class WaveSpectrum {
 public:
  virtual ~WaveSpectrum() = default;
  virtual std::string name() const = 0;
  /// S(omega) (m^2 s / rad) at omega > 0 (rad/s); 0 at omega <= 0.
  virtual double density(double omega_rad_s) const = 0;
};

/// Pierson-Moskowitz, S = (5/16) Hs^2 omega_p^4 omega^-5 exp(-5/4 (omega_p / omega)^4) (DNV-RP-C205 eq. 3.5.5.1).
class PiersonMoskowitz final : public WaveSpectrum {
 public:
  /// @param[in] hs_m significant wave height @param[in] tp_s peak period
  PiersonMoskowitz(double hs_m, double tp_s);
  std::string name() const override { return "pierson-moskowitz"; }
  double density(double omega) const override;

 private:
  double hs_, wp_;
};

/// ITTC / Bretschneider two-parameter spectrum S = A omega^-5 exp(-B omega^-4), with A = 173 Hs^2 / T1^4,
/// B = 691 / T1^4 (mean period T1 = 2 pi m0 / m1) or A = 123 Hs^2 / Tz^4, B = 495 / Tz^4 (zero-crossing period
/// Tz = 2 pi sqrt(m0 / m2)) (ITTC 1978; Lewis 1989, PNA III, ch. 8).
class IttcTwoParameter final : public WaveSpectrum {
 public:
  static IttcTwoParameter from_t1(double hs_m, double t1_s);
  static IttcTwoParameter from_tz(double hs_m, double tz_s);
  std::string name() const override { return "ittc"; }
  double density(double omega) const override;

 private:
  IttcTwoParameter(double a, double b) : a_(a), b_(b) {}
  double a_, b_;
};

/// JONSWAP, S = A_gamma S_PM gamma^exp(-(omega - omega_p)^2 / (2 sigma^2 omega_p^2)), sigma 0.07 below and 0.09
/// above the peak, with DNV's normalising factor A_gamma = 1 - 0.287 ln gamma (DNV-RP-C205 eqs. 3.5.5.3-3.5.5.4),
/// an approximation: m0 differs from Hs^2 / 16 by up to about 1 % (Exact: A_gamma from the integral).
class Jonswap final : public WaveSpectrum {
 public:
  enum class Normalisation { Dnv, Exact };
  /// @param[in] hs_m @param[in] tp_s @param[in] gamma peak enhancement (>= 1) @param[in] norm the normalising factor
  Jonswap(double hs_m, double tp_s, double gamma, Normalisation norm = Normalisation::Dnv);
  /// gamma as DNV-RP-C205 eq. 3.5.5.5 gives it from k = Tp / sqrt(Hs) (s/sqrt(m)): 5 for k <= 3.6, exp(5.75 - 1.15 k)
  /// below 5, 1 above.
  static double default_gamma(double hs_m, double tp_s);
  /// Tz / Tp and T1 / Tp of a JONSWAP spectrum (DNV-RP-C205 eqs. 3.5.5.7-3.5.5.8, fits valid for 1 <= gamma < 7).
  static double tz_over_tp(double gamma);
  static double t1_over_tp(double gamma);
  std::string name() const override { return "jonswap"; }
  double density(double omega) const override;
  double gamma() const { return gamma_; }

 private:
  double shape(double omega) const;  ///< S without the normalising factor
  double hs_, wp_, gamma_, a_gamma_ = 1;
};

/// Ochi-Hubble six-parameter spectrum, the sum of two parts j = 1, 2 (swell, wind sea):
/// S = 1/4 sum_j ((4 lambda_j + 1)/4 omega_pj^4)^lambda_j / Gamma(lambda_j) Hs_j^2 / omega^(4 lambda_j + 1)
///     exp(-(4 lambda_j + 1)/4 (omega_pj / omega)^4) (Ochi & Hubble 1976; DNV-RP-C205 eq. 3.5.5.10); Hs^2 = Hs1^2 + Hs2^2.
class OchiHubble final : public WaveSpectrum {
 public:
  OchiHubble(double hs1_m, double tp1_s, double lambda1, double hs2_m, double tp2_s, double lambda2);
  std::string name() const override { return "ochi-hubble"; }
  double density(double omega) const override;

 private:
  double hs_[2], wp_[2], lambda_[2];
};

/// A spectrum given as a table (omega_i, S_i), linear between the points and zero outside them.
class TabulatedSpectrum final : public WaveSpectrum {
 public:
  /// @param[in] omega increasing frequencies (rad/s) @param[in] s densities (>= 0) @throws std::invalid_argument
  TabulatedSpectrum(std::vector<double> omega, std::vector<double> s);
  std::string name() const override { return "tabulated"; }
  double density(double omega) const override;

 private:
  std::vector<double> w_, s_;
};

/// The n-th spectral moment m_n = Int omega^n S(omega) d omega over [lo, hi] by composite Simpson on `intervals`
/// (even) intervals. @param[in] s spectrum @param[in] n order (0, 1, 2, 4, ...)
double spectral_moment(const WaveSpectrum& s, int n, double lo_rad_s, double hi_rad_s, int intervals = 20000);

/// Directional spreading D(theta) about the main direction, Int D d theta = 1.
class DirectionalSpreading {
 public:
  virtual ~DirectionalSpreading() = default;
  virtual std::string name() const = 0;
  /// D(theta) (1/rad) for theta the angle from the main direction (rad, any value; periodic).
  virtual double density(double theta_rad) const = 0;
};

/// cos^n: D = Gamma(1 + n/2) / (sqrt(pi) Gamma(1/2 + n/2)) cos^n(theta) for |theta| < pi/2 (DNV-RP-C205 eq. 3.5.8.4).
class CosNSpreading final : public DirectionalSpreading {
 public:
  explicit CosNSpreading(double n);
  std::string name() const override { return "cos-n"; }
  double density(double theta) const override;

 private:
  double n_, c_;
};

/// cos-2s: D = Gamma(s + 1) / (2 sqrt(pi) Gamma(s + 1/2)) cos^(2s)(theta / 2) for |theta| < pi (Longuet-Higgins,
/// Cartwright & Smith 1963; DNV-RP-C205 eq. 3.5.8.6).
class Cos2sSpreading final : public DirectionalSpreading {
 public:
  explicit Cos2sSpreading(double s);
  std::string name() const override { return "cos-2s"; }
  double density(double theta) const override;

 private:
  double s_, c_;
};

}  // namespace driftstrip
