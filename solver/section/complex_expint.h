// SPDX-License-Identifier: GPL-3.0-or-later
// Complex exponential integral E1(z) for the 2D free-surface Green function.
//
// std::expint is real-only, so this file provides E1 of complex argument. The algorithm follows the
// region split of Kashiwagi's NSM code (EZE1Z, as ported in myozinaung/New-Strip-Method-MATLAB) but with
// thresholds and term counts chosen for ~1e-13 relative accuracy instead of 1e-8:
//   * power series, Abramowitz & Stegun 5.1.11:  E1(z) = -gamma - ln z - sum_{n>=1} (-z)^n / (n n!),
//     used for small |z| and in a wedge around the negative real axis, where its terms do not cancel;
//   * continued fraction, Abramowitz & Stegun 5.1.22, in its even (J-fraction) contraction
//     e^z E1(z) = 1/(z+1- 1/(z+3- 4/(z+5- 9/(z+7- ...)))), evaluated by the modified Lentz method
//     to full double precision, elsewhere;
//   * Taylor expansions of e^z E1(z) about the centres of unit cells (coefficients from F' = F - 1/z,
//     built once per process) for 6 < |z| < 40 in the left half plane, where the series needs up to 168
//     terms and the continued fraction converges slowly near the negative real axis;
//   * asymptotic series e^z E1(z) ~ sum_{n>=0} (-1)^n n!/z^{n+1} (A&S 5.1.51) for |z| >= 40 near the
//     negative real axis, with the exponentially small Stokes term -i pi e^z erfc(Im z/sqrt(2|z|)).
//
// Branch cut: the principal branch, cut along the negative real axis. ON the cut (Im z == 0, Re z < 0) the
// value is taken from the UPPER side, E1(-x + i0) = -Ei(x) - i pi, as the Green function needs
// (docs/theory.md §2). A negative zero imaginary part (Im z == -0.0) is treated as +0, i.e. also gives the
// upper-side value; only Im z < 0 strictly gives the lower side, E1(conj z) = conj E1(z).
#pragma once

#include <complex>

namespace driftstrip {

/// Exponential integral E1(z) = int_z^inf e^{-t}/t dt (principal branch), complex argument.
/// @param[in] z  argument; z == 0 gives +inf, non-finite input gives NaN.
/// @return E1(z); on the negative real axis the upper-side value -Ei(x) - i pi (see file comment).
///         Overflows to infinity for Re z < about -700.
std::complex<double> expint_e1(std::complex<double> z);

/// Scaled exponential integral e^z E1(z), the numerically stable form (bounded by about 1/|z| for large
/// |z|, no overflow). Same branch conventions as expint_e1.
/// @param[in] z  argument; z == 0 gives +inf.
/// @return e^z E1(z).
std::complex<double> exp_e1(std::complex<double> z);

/// Entire function Ein(z) = sum_{n>=1} (-1)^{n+1} z^n / (n n!) = E1(z) + ln z + gamma (A&S 5.1.11,
/// DLMF 6.2.3). Used by the Green function near Z -> 0, where E1 + ln must not be formed by cancellation.
/// @param[in] z  argument (any finite complex number; accurate to ~1e-14 relative for |z| <= 40 in the
///               left half plane and |z| <= 8 elsewhere, beyond that computed as E1 + ln z + gamma).
/// @return Ein(z).
std::complex<double> expint_ein(std::complex<double> z);

/// e^z E1(z) + ln z, the part of the Green function wave term that stays bounded as z -> 0 (limit -gamma).
/// In the power-series region it is formed as e^z (Ein(z) - gamma) + (1 - e^z) ln z, so that E1 and ln z
/// do not cancel; elsewhere as exp_e1(z) + ln z. The caller passes e^z and ln z (principal branch, upper side
/// on the cut, i.e. the same side as E1), which the Green function already has.
/// @param[in] z      argument, z != 0.
/// @param[in] exp_z  e^z.
/// @param[in] log_z  ln z on the same side of the cut as E1 (Im z = +0 -> arg = +pi).
/// @return e^z E1(z) + ln z.
std::complex<double> exp_e1_plus_log(std::complex<double> z, std::complex<double> exp_z, std::complex<double> log_z);

}  // namespace driftstrip
