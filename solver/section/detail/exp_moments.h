// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: exact integrals of an exponential along a straight segment, shared by the section solver (incident
// wave over the panels: diffraction normal velocity, Froude-Krylov force, Kochin functions) and the strip
// integration (sectional Froude-Krylov force over the contour segments).
#pragma once

#include <complex>

namespace driftstrip {
namespace detail {

using cd = std::complex<double>;

/// Integrals over one straight panel of e^{alpha + beta s} and s e^{alpha + beta s}, s in [0, L], from the
/// exponential at its two ends E_a = e^alpha, E_b = e^{alpha + x}, x = beta L:
/// I0 = L (E_b - E_a)/x, I1 = L^2 (E_b (x - 1) + E_a)/x^2; power series in x times E_a for |x| < 0.05
/// (no cancellation; 10 terms reach 1e-17), closed form otherwise (cancellation <= 1/|x|^2 eps). A contour
/// then needs one complex exponential per node.
/// @param[in]  Ea, Eb   e^alpha and e^{alpha + beta L}.
/// @param[in]  x        beta L.
/// @param[in]  L        panel length.
/// @param[out] I0, I1   the two moments.
inline void exp_moments_from_ends(cd Ea, cd Eb, cd x, double L, cd& I0, cd& I1) {
  if (std::norm(x) < 0.0025) {
    // (e^x - 1)/x = sum x^n/(n+1)!,  (e^x(x-1)+1)/x^2 = sum x^n/(n! (n+2))
    cd term = 1.0;  // x^n / n!
    cd f0 = 0.0, f1 = 0.0;
    for (int n = 0; n < 10; ++n) {
      f0 += term * (1.0 / (n + 1));
      f1 += term * (1.0 / (n + 2));
      term *= x * (1.0 / (n + 1));
    }
    I0 = Ea * L * f0;
    I1 = Ea * L * L * f1;
    return;
  }
  const cd inv_x = std::conj(x) / std::norm(x);  // |x| >= 0.05: no scaling needed (library division is slower)
  I0 = L * (Eb - Ea) * inv_x;
  I1 = L * L * (Eb * (x - 1.0) + Ea) * inv_x * inv_x;
}

/// The same from the exponent: e^{alpha + beta s} over s in [0, L].
/// @param[in]  alpha, beta  exponent coefficients.
/// @param[in]  L            panel length.
/// @param[out] I0, I1       the two moments.
inline void exp_moments(cd alpha, cd beta, double L, cd& I0, cd& I1) {
  const cd x = beta * L;
  exp_moments_from_ends(std::exp(alpha), std::exp(alpha + x), x, L, I0, I1);
}

}  // namespace detail
}  // namespace driftstrip
