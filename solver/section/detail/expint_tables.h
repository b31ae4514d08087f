// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: the constant tables of the Ein power series (A&S 5.1.11), data only (no functions with linkage),
// so that the vector kernels (green_kernels_avx2.cpp, compiled with other instruction-set flags) can share
// them with the scalar code of expint_series.h without sharing any code.
#pragma once

namespace driftstrip {
namespace detail {

inline constexpr double kEulerGamma = 0.57721566490153286060651209008240243;

/// Left half plane region split of choose_method (expint_series.h), shared with the vector kernels:
/// power series for |z|^2 <= kSeriesLeftR2, Taylor table of e^z E1 for kSeriesLeftR2 < |z|^2 < kTableR2.
inline constexpr double kSeriesLeftR2 = 36.0;  // |z| <= 6
inline constexpr double kTableR2 = 1600.0;     // |z| < 40

/// Tables for the power series of Ein: coefficients c_n = (-1)^{n+1}/(n n!) (A&S 5.1.11) and, per bucket
/// of |z| of width 1/4, the number of Horner steps per chain J such that the omitted terms
/// |z|^n/(n n!), n > 4J, are below 1e-17 min(|z|, 1) (relative to |Ein| ~ |z| for small |z|).
inline constexpr int kMaxDegree = 168;  // 4 * 42; enough for |z| < 40 (the series region)
inline constexpr int kBuckets = 161;    // |z| in [0, 40] in steps of 1/4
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
inline constexpr SeriesTables kSeries{};

}  // namespace detail
}  // namespace driftstrip
