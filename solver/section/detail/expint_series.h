// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: the hot-path pieces of the complex exponential integral (region test and the Ein power series),
// kept inline so that the Green-function panel loop (green2d.cpp) can inline them. Not part of the API; see
// complex_expint.h for the algorithm, the sources and the branch conventions.
#pragma once

#include "solver/section/detail/expint_tables.h"

#include <algorithm>
#include <cmath>
#include <complex>

namespace driftstrip {
std::complex<double> exp_e1(std::complex<double> z);  // complex_expint.h
namespace detail {
/// e^z E1(z) from the Taylor table (complex_expint.cpp) for Method::kTaylorTable arguments only
/// (Re z <= 0, Im z >= 0, 6 < |z| < 40): the direct entry for the panel loop, without exp_e1's dispatch.
std::complex<double> exp_e1_taylor(std::complex<double> z);


/// Which expansion evaluates E1 at a point of the closed upper half plane.
enum class Method { kSeries, kTaylorTable, kContinuedFraction, kAsymptotic };

/// Region split for Im z >= 0. The thresholds come from a scan of the truncation and round-off error
/// against mpmath (tools/e1_region_scan.py): the power series loses about e^{|z|(1 - cos(pi - arg z))}
/// to cancellation, so it is kept to the left half plane for larger |z|; in the left half plane beyond
/// |z| = 6 the Taylor table of e^z E1 (complex_expint.cpp) is cheaper than both the long series (up to 168
/// terms near the negative real axis) and the continued fraction (slow near that axis).
/// @param[in] x   Re z.
/// @param[in] r2  |z|^2 (squared, so that the hot path needs no hypot).
/// @return the method to use.
inline Method choose_method(double x, double r2) {
  if (r2 <= 4.0) return Method::kSeries;               // |z| <= 2: cancellation <= e^2/(2 E1(2)) eps
  if (r2 <= kSeriesLeftR2 && x <= 0.0) return Method::kSeries;  // |z| <= 6, arg z >= 90 deg
  if (r2 < kTableR2 && x <= 0.0) return Method::kTaylorTable;    // 6 < |z| < 40, arg z >= 90 deg
  const double r = std::sqrt(r2);
  if (r <= 4.0 && x <= 0.5 * r) return Method::kSeries;           // arg z >= 60 deg
  if (r >= 40.0 && x <= -0.9848 * r) return Method::kAsymptotic;  // arg z >= 170 deg
  return Method::kContinuedFraction;
}

/// Power series of the entire function Ein(z) = sum_{n>=1} (-1)^{n+1} z^n/(n n!) (A&S 5.1.11), by Horner's
/// rule split into four interleaved chains, Ein = z (Q0(w) + z Q1(w) + z^2 Q2(w) + z^3 Q3(w)), w = z^4,
/// Qk(w) = sum_j c_{4j+k+1} w^j, with a degree taken from the |z| bucket table (no convergence test in the
/// loop; the four chains are independent, so the loop runs at throughput rather than latency).
/// @param[in] z  argument, |z| < 40.
/// @return Ein(z).
inline std::complex<double> ein_series(std::complex<double> z) {
  const double zr = z.real(), zi = z.imag();
  const double r = std::sqrt(zr * zr + zi * zi);
  const int bucket = std::min(kBuckets - 1, static_cast<int>(std::ceil(4.0 * r)));
  const int J = kSeries.steps[bucket];
  const double z2r = zr * zr - zi * zi, z2i = 2.0 * zr * zi;
  const double wr = z2r * z2r - z2i * z2i, wi = 2.0 * z2r * z2i;  // w = z^4
  const double* c = kSeries.c;
  int top = 4 * (J - 1) + 1;
  double s0r = c[top], s1r = c[top + 1], s2r = c[top + 2], s3r = c[top + 3];
  double s0i = 0.0, s1i = 0.0, s2i = 0.0, s3i = 0.0;
  for (int j = J - 2; j >= 0; --j) {
    const int k = 4 * j + 1;
    double tr, ti;
    tr = s0r * wr - s0i * wi + c[k];
    ti = s0r * wi + s0i * wr;
    s0r = tr;
    s0i = ti;
    tr = s1r * wr - s1i * wi + c[k + 1];
    ti = s1r * wi + s1i * wr;
    s1r = tr;
    s1i = ti;
    tr = s2r * wr - s2i * wi + c[k + 2];
    ti = s2r * wi + s2i * wr;
    s2r = tr;
    s2i = ti;
    tr = s3r * wr - s3i * wi + c[k + 3];
    ti = s3r * wi + s3i * wr;
    s3r = tr;
    s3i = ti;
  }
  // Q = s0 + z (s1 + z (s2 + z s3))
  double qr = s2r + (zr * s3r - zi * s3i), qi = s2i + (zr * s3i + zi * s3r);
  double tr = s1r + (zr * qr - zi * qi), ti = s1i + (zr * qi + zi * qr);
  qr = s0r + (zr * tr - zi * ti);
  qi = s0i + (zr * ti + zi * tr);
  return {zr * qr - zi * qi, zr * qi + zi * qr};
}

/// e^z E1(z) + ln z (see complex_expint.h, exp_e1_plus_log), inline version for the panel loop.
/// @param[in] z      argument, z != 0.
/// @param[in] exp_z  e^z.
/// @param[in] log_z  ln z on the same side of the cut as E1.
/// @return e^z E1(z) + ln z.
inline std::complex<double> exp_e1_plus_log(std::complex<double> z, std::complex<double> exp_z, std::complex<double> log_z) {
  const double r2 = std::norm(z);
  const Method method = r2 < 1e300 ? choose_method(z.real(), r2) : Method::kContinuedFraction;
  if (method == Method::kSeries) {
    // E1 = -gamma - ln z + Ein  =>  e^z E1 + ln z = e^z (Ein - gamma) + (1 - e^z) ln z   (A&S 5.1.11)
    const std::complex<double> e = ein_series(z) - kEulerGamma;
    const double er = exp_z.real(), ei = exp_z.imag();
    const double lr = log_z.real(), li = log_z.imag();
    // Written out: std::complex operator* carries a NaN-recovery branch that is not needed here.
    return {er * e.real() - ei * e.imag() + (1.0 - er) * lr + ei * li, er * e.imag() + ei * e.real() + (1.0 - er) * li - ei * lr};
  }
  if (method == Method::kTaylorTable && z.imag() >= 0.0) return exp_e1_taylor(z) + log_z;  // upper half plane only
  return exp_e1(z) + log_z;
}

}  // namespace detail
}  // namespace driftstrip
