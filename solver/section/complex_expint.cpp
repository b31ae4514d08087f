// SPDX-License-Identifier: GPL-3.0-or-later
// Complex exponential integral, see complex_expint.h for the algorithm and the branch conventions.
#include "solver/section/complex_expint.h"

#include "solver/section/detail/expint_series.h"
#include "solver/section/detail/kernel_abi.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace driftstrip {
namespace {

using cd = std::complex<double>;
using detail::choose_method;
using detail::ein_series;
using detail::kEulerGamma;
using detail::Method;

constexpr double kPi = 3.14159265358979323846264338327950288;
constexpr double kEps = 1.1102230246251565e-16;  // 2^-53, unit round-off

/// 1/w without the inf/NaN bookkeeping of the library complex division (|w| is moderate here).
/// @param[in] w  nonzero complex number with |w| in [1e-150, 1e150].
/// @return 1/w.
inline cd recip(cd w) {
  const double s = 1.0 / (w.real() * w.real() + w.imag() * w.imag());
  return {w.real() * s, -w.imag() * s};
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

/// Taylor expansions of F(z) = e^z E1(z) (upper side) about the centres of unit cells covering the part of
/// the second quadrant where the continued fraction would otherwise run, 6 < |z| < 40, Re z <= 0, Im z >= 0
/// (the 2D Green function at larger K r3 needs exactly these arguments, and the continued fraction costs
/// 20-60 complex divisions there). F' = F - 1/z gives the coefficients a_n = F^(n)(z0)/n! by the forward
/// recursion a_n = a_{n-1}/n - (-1)^{n-1}/(n z0^n), stable since the error of a_{n-1} is divided by n; F is
/// analytic but at z = 0, and the upper-side values continue analytically across the negative real axis,
/// so the expansion about a centre at Im z0 = 1/2 also gives the upper-side value ON the cut. Each cell
/// keeps terms until two consecutive |a_n| (h/sqrt 2)^n fall below 1e-17 |F(z0)|: 13-19 terms, relative
/// error 2e-16 against mpmath beyond the error of F(z0) itself (which is the continued fraction's, ~1e-15;
/// checked against mpmath in the tests). Built once per process (1,600 cells, about 1 ms).
class TaylorTable {
 public:
  static constexpr int kCells = 40;  ///< per axis: -Re z and Im z in [0, 40), cells of size 1
  TaylorTable() {
    // Coefficients per cell first, then copied into fixed-stride real/imaginary arrays (zero-padded to the
    // longest cell) that the scalar evaluation and the vector kernel (which gathers by cell) both read.
    std::vector<std::vector<cd>> cells(kCells * kCells);
    for (int iv = 0; iv < kCells; ++iv) {
      for (int ix = 0; ix < kCells; ++ix) {
        const cd z0 = centre(iv, ix);
        if (std::abs(z0) < 4.5) continue;  // never used: |z| <= 6 is the power series
        std::vector<cd>& coef = cells[iv * kCells + ix];
        const cd f0 = centre_value(z0);
        const double rho = std::sqrt(0.5), floor = 1e-17 * std::abs(f0);
        const cd inv_z0 = recip(z0);
        cd a = f0, pw = 1.0;  // pw = z0^-n
        double rn = 1.0;      // rho^n
        coef.push_back(a);
        for (int n = 1, small = 0; n < 60 && small < 2; ++n) {
          pw *= inv_z0;
          rn *= rho;
          a = a / static_cast<double>(n) - ((n - 1) % 2 == 0 ? 1.0 : -1.0) * pw / static_cast<double>(n);
          coef.push_back(a);
          small = std::abs(a) * rn < floor ? small + 1 : 0;
        }
        stride_ = std::max(stride_, static_cast<int>(coef.size()));
      }
    }
    stride_ += stride_ % 2;  // even, so that the vector kernel can take the terms in (even, odd) pairs
    re_.assign(cells.size() * stride_, 0.0);
    im_.assign(cells.size() * stride_, 0.0);
    count_.assign(cells.size(), 0);
    for (std::size_t c = 0; c < cells.size(); ++c) {
      count_[c] = static_cast<int>(cells[c].size());
      for (std::size_t k = 0; k < cells[c].size(); ++k) {
        re_[c * stride_ + k] = cells[c][k].real();
        im_[c * stride_ + k] = cells[c][k].imag();
      }
    }
  }
  /// @param[in] z  Re z <= 0, Im z >= 0, 6 < |z| < 40.
  /// @return e^z E1(z).
  cd eval(cd z) const {
    const int iv = std::min(kCells - 1, static_cast<int>(-z.real()));
    const int ix = std::min(kCells - 1, static_cast<int>(z.imag()));
    const int c = iv * kCells + ix;
    const cd d = z - centre(iv, ix);
    const double* ar = re_.data() + static_cast<std::size_t>(c) * stride_;
    const double* ai = im_.data() + static_cast<std::size_t>(c) * stride_;
    // Horner in d^2 on the even and odd coefficients (two independent chains)
    const double d2r = d.real() * d.real() - d.imag() * d.imag(), d2i = 2.0 * d.real() * d.imag();
    double er = 0.0, ei = 0.0, orr = 0.0, oi = 0.0;
    const int top = count_[c] - 1;
    for (int k = (top % 2 == 0 ? top : top - 1); k >= 0; k -= 2) {
      const double tr = er * d2r - ei * d2i + ar[k];
      ei = er * d2i + ei * d2r + ai[k];
      er = tr;
    }
    for (int k = (top % 2 == 1 ? top : top - 1); k >= 1; k -= 2) {
      const double tr = orr * d2r - oi * d2i + ar[k];
      oi = orr * d2i + oi * d2r + ai[k];
      orr = tr;
    }
    return {er + (d.real() * orr - d.imag() * oi), ei + (d.real() * oi + d.imag() * orr)};
  }
  /// @return the plain-data view for the vector kernels.
  detail::KernelTaylorTable view() const { return {re_.data(), im_.data(), count_.data(), stride_, kCells}; }

  /// e^z E1(z) at a centre by the method that is accurate there (the region split before the table): the
  /// power series in the wedges around the negative real axis where the continued fraction converges
  /// slowly (|z| <= 10 and arg >= 120 deg, |z| < 40 and arg >= 150 deg; cancellation <= e^{|z|(1 + cos arg)}),
  /// the continued fraction elsewhere. Both agree with mpmath to 4e-14 there (e1_reference_mpmath.inc).
  static cd centre_value(cd z) {
    const double r = std::abs(z);
    if ((r <= 10.0 && z.real() <= -0.5 * r) || (r < 40.0 && z.real() <= -0.866 * r)) {
      return std::exp(z) * (-kEulerGamma - std::log(z) + ein_series(z));
    }
    return exp_e1_continued_fraction(z);
  }

 private:
  static cd centre(int iv, int ix) { return {-(iv + 0.5), ix + 0.5}; }
  int stride_ = 0;                 ///< coefficients per cell in re_, im_ (the longest cell's count)
  std::vector<double> re_, im_;    ///< cell c, term k at c * stride_ + k; zero beyond count_[c]
  std::vector<int> count_;         ///< terms per cell (0 for the cells next to the origin, never used)
};

const TaylorTable& taylor_table() {
  static const TaylorTable table;  // thread-safe initialisation (C++11 magic statics)
  return table;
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
    case Method::kTaylorTable: {
      // Unscaled E1 keeps the direct methods: near the cut its imaginary part -pi is e^{|z|} times the
      // imaginary part of e^z E1, which the table carries only to its absolute accuracy.
      if (scaled) return taylor_table().eval(z);
      return std::exp(-z) * TaylorTable::centre_value(z);
    }
    case Method::kContinuedFraction: {
      // 1/z as conj(z)/r/r: the solver is built with -fcx-limited-range, whose complex quotient would
      // overflow |z|^2 for |z| > 1e154
      const cd s = r > 1e100 ? std::conj(z) / r / r : exp_e1_continued_fraction(z);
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

namespace detail {
std::complex<double> exp_e1_taylor(std::complex<double> z) { return taylor_table().eval(z); }
KernelTaylorTable taylor_table_view() { return taylor_table().view(); }
}  // namespace detail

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
  return detail::exp_e1_plus_log(z, exp_z, log_z);
}

}  // namespace driftstrip
