// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file uniform_stream_green.h
/// The 2D pulsating source in a uniform stream, deep water: the Green function of a ship section in a steady
/// cross-flow (the tau strip method of a drifting ship, docs/theory.md section 11, where the form below is derived
/// from the Fourier representation; the translating-pulsating source of Wehausen & Laitone 1960, Surface Waves,
/// Handbuch der Physik IX, and its four waves for tau < 1/4 as in Grue & Palm 1985, J. Fluid Mech. 151).
///
/// Coordinates as green2d.h: section (y, z), fluid in z < 0, field point p = (y, z), source q = (xi, zeta); the
/// stream W runs along +y (the velocity of the water past the section). Internal time factor e^{-i omega t}.
/// G satisfies laplacian G = 2 pi delta(p - q), the free-surface condition linearised about the stream,
///   (-i omega + W d/dy)^2 G + g dG/dz = 0 on z = 0,
/// decays as z -> -inf, and radiates (omega -> omega + i epsilon). Its Fourier form is
///   G = log r1 - log r3 - S(W, Z+) - S(-W, Z-),   Z+/- = -(z + zeta) -/+ i (y - xi),
///   S(W, Z) = int_0^inf g e^{-k Z} / (g k - (omega - W k)^2) dk,
/// the k > 0 half (S(W, Z+)) and the k < 0 half (S(-W, Z-)) of the wave spectrum. With tau = omega W / g the
/// denominator's roots on a half are k = (g / 2W^2)(1 + 2 tau -/+ sqrt(1 + 4 tau)): two real waves when
/// 1 + 4 tau > 0 (on the half against the stream only while tau < 1/4: the upstream wave) and a complex pair
/// otherwise; by partial fractions S = c [R(k1, Z) - R(k2, Z)], c = 1 / sqrt(1 + 4 tau), with the analytic
///   R(a, Z) = int_0^inf e^{-k Z} / (k - a) dk,  Re Z > 0,   dR/dZ = -a R - 1/Z,
/// its real poles passed on the side the radiation condition gives (sign of d k / d omega). At W = 0 one
/// wave k = omega^2 / g per half remains and G is the deep-water source of green2d.h.
#include <Eigen/Core>

#include <complex>
#include <vector>

namespace driftstrip {

/// One term w R(a, Z) of a half of the wave spectrum.
struct StreamWaveTerm {
  std::complex<double> a;  ///< the root (1/m); real for a radiated wave
  std::complex<double> w;  ///< its partial-fraction weight
  int side = +1;           ///< +1: the k > 0 half (Z+), -1: the k < 0 half (Z-)
  int pole = 0;            ///< real roots: +1 pole passed below (k = a + i0), -1 above (a - i0); 0 complex
};

/// A radiated wave of the source: present for y -> +inf (towards = +1) or -inf (-1), wave number k.
struct StreamWave {
  double k_1_m = 0.0;  ///< wave number
  int towards = +1;    ///< the side of the source where the wave is found
  int side = +1;       ///< its half of the spectrum: the wave is e^{i side k y} (internal convention)
  /// Group velocity relative to the section (m/s): the wave's energy leaves the source along `towards`.
  double group_velocity_m_s = 0.0;
};

/// The uniform-stream source at one frequency.
class UniformStreamGreen {
 public:
  /// @param[in] omega_rad_s frequency in the section's frame (> 0) @param[in] stream_m_s W, along +y
  /// @param[in] g_m_s2 gravity
  /// @throws std::invalid_argument within 1e-6 of the critical 1 + 4 tau = 0 or 1 - 4 tau = 0 (|tau| = 1/4: the two
  ///         upstream roots merge, their group velocity relative to the section is zero, and G itself grows like
  ///         (1 - 4|tau|)^(-1/2); the section's coefficients stay finite through it, but the partial fractions are
  ///         ill-conditioned there)
  UniformStreamGreen(double omega_rad_s, double stream_m_s, double g_m_s2);

  /// Value and source-point gradient at (p, q), q != p, q' != p.
  struct Point {
    std::complex<double> value;
    Eigen::Vector2cd grad_q;  ///< (dG/dxi, dG/dzeta)
  };
  /// @param[in] p field point (z <= 0) @param[in] q source point (zeta <= 0) @return G and grad_q G
  Point at(const Eigen::Vector2d& p, const Eigen::Vector2d& q) const;

  /// Exact integrals of G and dG/dn_q over the straight panel a -> b with unit normal n.
  /// @param[in] p field point @param[in] a, b panel ends @param[in] n panel normal
  /// @param[in] p_is_midpoint p is this panel's midpoint (principal value of the double layer, 0)
  /// @return (int G ds, int dG/dn_q ds)
  std::pair<std::complex<double>, std::complex<double>> panel(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                                              const Eigen::Vector2d& b, const Eigen::Vector2d& n,
                                                              bool p_is_midpoint) const;

  /// The wave terms' values at one (p, q): R of each term and Z, log Z of each half, shared by the two panels that meet
  /// at a node (panel_with below).
  struct NodeTerms {
    std::complex<double> R[4];          ///< per term, in the order of terms()
    std::complex<double> Z[2], logZ[2];  ///< per half (0: k > 0, 1: k < 0)
  };
  /// @param[in] p field point @param[in] q node @return the node's terms
  NodeTerms node_terms(const Eigen::Vector2d& p, const Eigen::Vector2d& q) const;
  /// panel() from the node terms of its ends (the same result). @param[in] ta, tb node_terms(p, a), node_terms(p, b)
  std::pair<std::complex<double>, std::complex<double>> panel_with(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                                                   const Eigen::Vector2d& b, const Eigen::Vector2d& n,
                                                                   bool p_is_midpoint, const NodeTerms& ta,
                                                                   const NodeTerms& tb) const;

  /// @return the terms (two per half, one per half at W = 0)
  const std::vector<StreamWaveTerm>& terms() const { return terms_; }
  /// @return the radiated waves (4 for |tau| < 1/4, 2 beyond; 2 at W = 0)
  std::vector<StreamWave> waves() const;
  /// @return tau = omega W / g
  double tau() const { return tau_; }

 private:
  double omega_, W_, g_, tau_;
  std::vector<StreamWaveTerm> terms_;
};

/// R(a, Z) = int_0^inf e^{-kZ} / (k - a) dk for Re Z >= 0 (Z != 0): a real > 0 with the pole at a + i0 (pole = +1)
/// or a - i0 (pole = -1), or a complex (pole = 0). From the principal E1: R = e^{-aZ} E1(-aZ) + 2 pi i n e^{-aZ}, n
/// counting the crossings of E1's cut by the ray (k - a) Z, k >= 0.
/// @param[in] a root @param[in] pole side @param[in] Z argument @return R
std::complex<double> stream_ray_integral(std::complex<double> a, int pole, std::complex<double> Z);

}  // namespace driftstrip
