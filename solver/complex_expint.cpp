// SPDX-License-Identifier: GPL-3.0-or-later
// Complex exponential integral, see complex_expint.h for the algorithm and the branch conventions.
#include "solver/complex_expint.h"

#include <cmath>
#include <limits>

namespace driftstrip {
namespace {

using cd = std::complex<double>;

constexpr double kEulerGamma = 0.57721566490153286060651209008240243;
constexpr double kPi = 3.14159265358979323846264338327950288;
constexpr double kEps = 1.1102230246251565e-16;  // 2^-53, unit round-off

/// Which of the three expansions evaluates E1 at a point of the closed upper half plane.
enum class Method { kSeries, kContinuedFraction, kAsymptotic };

/// Region split for Im z >= 0. The thresholds come from a scan of the truncation and round-off error
/// against mpmath (tools/e1_region_scan.py): the power series loses about e^{|z|(1 - cos(pi - arg z))}
/// to cancellation, so it is kept to the left half plane for larger |z|; the continued fraction needs many
/// iterations near the negative real axis, where the series is exact instead.
/// @param[in] x   Re z.
/// @param[in] r2  |z|^2 (squared, so that the hot path needs no hypot).
/// @return the method to use.
Method choose_method(double x, double r2) {
  if (r2 <= 4.0) return Method::kSeries;                        // |z| <= 2: cancellation <= e^2/(2 E1(2)) eps
  if (r2 <= 16.0 && x <= 0.0) return Method::kSeries;           // |z| <= 4, arg z >= 90 deg
  const double r = std::sqrt(r2);
  if (r <= 4.0 && x <= 0.5 * r) return Method::kSeries;         // arg z >= 60 deg
  if (r <= 6.0 && x <= 0.0) return Method::kSeries;             // arg z >= 90 deg
  if (r <= 10.0 && x <= -0.5 * r) return Method::kSeries;       // arg z >= 120 deg
  if (r < 40.0 && x <= -0.866 * r) return Method::kSeries;      // arg z >= 150 deg
  if (r >= 40.0 && x <= -0.9848 * r) return Method::kAsymptotic;  // arg z >= 170 deg
  return Method::kContinuedFraction;
}

/// 1/w without the inf/NaN bookkeeping of the library complex division (|w| is moderate here).
/// @param[in] w  nonzero complex number with |w| in [1e-150, 1e150].
/// @return 1/w.
inline cd recip(cd w) {
  const double s = 1.0 / (w.real() * w.real() + w.imag() * w.imag());
  return {w.real() * s, -w.imag() * s};
}

/// Tables for the power series of Ein: coefficients c_n = (-1)^{n+1}/(n n!) (A&S 5.1.11) and, per bucket
/// of |z| of width 1/4, the number of Horner steps per chain J such that the omitted terms
/// |z|^n/(n n!), n > 4J, are below 1e-17 min(|z|, 1) (relative to |Ein| ~ |z| for small |z|).
constexpr int kMaxDegree = 168;   // 4 * 42; enough for |z| < 40 (the series region)
constexpr int kBuckets = 161;     // |z| in [0, 40] in steps of 1/4
struct SeriesTables {
  double c[kMaxDegree + 1];
  int steps[kBuckets];
  constexpr SeriesTables() : c(), steps() {
    double fact = 1.0;
    for (int n = 1; n <= kMaxDegree; ++n) {
      fact *= n;
      c[n] = ((n % 2) != 0 ? 1.0 : -1.0) / (n * fact);
    }
    for (int b = 0; b < kBuckets; ++b) {
      const double R = b == 0 ? 0.25 : 0.25 * b;  // upper edge of the bucket
      const double floor = 1e-17 * (R < 1.0 ? R : 1.0);
      double term = 1.0;  // R^n / n!
      int n = 1;
      for (; n < kMaxDegree; ++n) {
        term *= R / n;
        if (term / n <= floor) break;
      }
      steps[b] = (n + 3) / 4;
    }
  }
};
constexpr SeriesTables kSeries{};

/// Power series of the entire function Ein(z) = sum_{n>=1} (-1)^{n+1} z^n/(n n!) (A&S 5.1.11), by Horner's
/// rule split into four interleaved chains, Ein = z (Q0(w) + z Q1(w) + z^2 Q2(w) + z^3 Q3(w)), w = z^4,
/// Qk(w) = sum_j c_{4j+k+1} w^j, with a degree taken from the |z| bucket table (no convergence test in the
/// loop; the four chains are independent, so the loop runs at throughput rather than latency).
/// @param[in] z  argument, |z| < 40.
/// @return Ein(z).
cd ein_series(cd z) {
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

/// e^z E1(z) by the even contraction of the continued fraction A&S 5.1.22,
/// e^z E1(z) = 1/g,  g = (z+1) - 1^2/((z+3) - 2^2/((z+5) - ...)),
/// with g evaluated by the modified Lentz method (Numerical Recipes 5.2) to full precision.
/// @param[in] z  argument with |z| > 2 off the negative real axis (Method::kContinuedFraction region).
/// @return e^z E1(z).
cd exp_e1_continued_fraction(cd z) {
  cd b = z + 1.0;
  cd g = b;  // Lentz: f_0 = b_0 (nonzero in this region)
  cd c = b;
  cd d = 0.0;
  for (int j = 1; j < 2000; ++j) {
    const double a = -static_cast<double>(j) * j;
    b += 2.0;
    d = recip(b + a * d);
    c = b + a * recip(c);
    const cd delta = c * d;
    g *= delta;
    if (std::abs(delta.real() - 1.0) + std::abs(delta.imag()) <= 2.0 * kEps) break;
  }
  return recip(g);
}

/// e^z E1(z) by its asymptotic series sum_{n>=0} (-1)^n n!/z^{n+1} (A&S 5.1.51), summed to the smallest
/// term, plus the Stokes term of the upper side of the cut, -i pi e^z erfc(Im z / sqrt(2|z|)).
/// @param[in] z  argument with |z| >= 40 and Im z >= 0.
/// @return e^z E1(z); the truncation error is below sqrt(2 pi |z|) e^{-|z|} ~ 1e-16 relative.
cd exp_e1_asymptotic(cd z) {
  const cd inv_z = recip(z);
  cd t = inv_z;
  cd sum = t;
  double prev = std::norm(t);
  for (int n = 1; n < 200; ++n) {
    const cd next = t * (-static_cast<double>(n)) * inv_z;
    const double nn = std::norm(next);
    if (nn >= prev) break;  // smallest term reached
    t = next;
    sum += t;
    prev = nn;
    if (nn <= kEps * kEps * 0.25 * std::norm(sum)) break;
  }
  if (z.real() < 0.0) {
    const double r = std::abs(z);
    sum += cd(0.0, -kPi) * std::exp(z) * std::erfc(z.imag() / std::sqrt(2.0 * r));
  }
  return sum;
}

/// e^z E1(z) in the closed upper half plane.
/// @param[in] z  argument with Im z >= +0 (a -0.0 imaginary part must already have been made +0).
/// @param[in] scaled  true: return e^z E1(z); false: return E1(z).
/// @return the requested value.
cd e1_upper(cd z, bool scaled) {
  const double r = std::abs(z);
  switch (choose_method(z.real(), r * r)) {
    case Method::kSeries: {
      // A&S 5.1.11. std::log of (x, +0.0) with x < 0 is ln|x| + i pi: the upper side of the cut.
      const cd e1 = -kEulerGamma - std::log(z) + ein_series(z);
      return scaled ? std::exp(z) * e1 : e1;
    }
    case Method::kContinuedFraction: {
      const cd s = r > 1e100 ? 1.0 / z : exp_e1_continued_fraction(z);
      return scaled ? s : std::exp(-z) * s;
    }
    case Method::kAsymptotic:
    default: {
      const cd s = exp_e1_asymptotic(z);
      return scaled ? s : std::exp(-z) * s;
    }
  }
}

/// Common driver: special values and the reflection E1(conj z) = conj E1(z) for Im z < 0.
/// @param[in] z  argument.
/// @param[in] scaled  true for e^z E1(z).
/// @return E1(z) or e^z E1(z).
cd e1_dispatch(cd z, bool scaled) {
  if (!std::isfinite(z.real()) || !std::isfinite(z.imag())) {
    return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  }
  if (z.real() == 0.0 && z.imag() == 0.0) return {std::numeric_limits<double>::infinity(), 0.0};
  if (z.imag() < 0.0) return std::conj(e1_upper(std::conj(z), scaled));
  return e1_upper(cd(z.real(), std::abs(z.imag())), scaled);  // -0.0 -> +0.0: upper side
}

}  // namespace

std::complex<double> expint_e1(std::complex<double> z) { return e1_dispatch(z, false); }

std::complex<double> exp_e1(std::complex<double> z) { return e1_dispatch(z, true); }

std::complex<double> expint_ein(std::complex<double> z) {
  const double r2 = std::norm(z);
  if (r2 == 0.0) return 0.0;
  // Same side of the cut for E1 and ln: a -0.0 imaginary part counts as +0 in both.
  const cd z_up = z.imag() == 0.0 ? cd(z.real(), 0.0) : z;
  const double x = z_up.real();
  if (r2 < 1e300 && choose_method(x, r2) == Method::kSeries) return ein_series(z_up);
  // Outside the series region |E1| is either small against |ln z| (right half plane) or dominant (left
  // half plane), so E1 + ln z + gamma (DLMF 6.2.3) does not cancel there.
  return expint_e1(z_up) + std::log(z_up) + kEulerGamma;
}

std::complex<double> exp_e1_plus_log(std::complex<double> z, std::complex<double> exp_z, std::complex<double> log_z) {
  const double r2 = std::norm(z);
  if (r2 < 1e300 && choose_method(z.real(), r2) == Method::kSeries) {
    // E1 = -gamma - ln z + Ein  =>  e^z E1 + ln z = e^z (Ein - gamma) + (1 - e^z) ln z   (A&S 5.1.11)
    return exp_z * (ein_series(z) - kEulerGamma) + (1.0 - exp_z) * log_z;
  }
  return exp_e1(z) + log_z;
}

}  // namespace driftstrip
