// SPDX-License-Identifier: GPL-3.0-or-later
// Deep-water 2D pulsating-source Green function and its exact integrals over straight panels.
//
// Coordinates are section coordinates (y, z): y horizontal (to port), z up, fluid in z < 0. Field point
// p = (y, z), source point q = (xi, zeta). Time factor e^{-i omega t}; laplacian G = 2 pi delta; K = omega^2/g.
//
// Form (Mackay 2021, Eur. J. Mech. B/Fluids 87:151-160, as written out in the rodpcastro blog post 0009;
// docs/theory.md §2):
//   X = K|y - xi|,  V = -K(z + zeta) >= 0,  Z = V - iX,  r1 = |p - q|,  r3 = |p - q'|,  q' = (xi, -zeta)
//   G = log r1 - log r3 - 2 Re[F(Z)] - 2 pi i e^{-Z},   F(Z) = e^{-Z} E1(-Z),
// with E1 taken on the upper side of its cut when X = 0 (-Z = -V + i0). G satisfies G_zeta = K G on zeta = 0
// and radiates: G -> -2 pi i e^{K(z+zeta)} e^{iK|y-xi|}.
//
// Split used by the panel method: G = log r1 + log r3 + G_reg with the regular part
//   G_reg = -2 Re[H(Z)] + 2 log K - 2 pi i e^{-Z},   H(Z) = F(Z) + log(-Z)   (|-Z| = K r3),
// where H is bounded at Z -> 0 (H -> -gamma) and H'(Z) = -F(Z) (from F' = -F - 1/Z, docs/theory.md §2).
// Because Z is linear in the arc length along a straight panel (on each side of y = xi), the panel
// integrals of G_reg and of its normal derivative have closed forms in H, Z log(-Z) and e^{-Z} at the panel
// ends (the E1-based segment integration of Frank 1967, NSRDC Rep. 2375). The log r1, log r3 parts and their
// normal derivatives are integrated in closed form too.
#pragma once

#include "solver/section/detail/panel_rows.h"

#include <Eigen/Core>

#include <complex>
#include <vector>

namespace driftstrip {

/// Point value of G split into its singular and regular parts.
struct GreenSplit {
  double log_r1 = 0.0;                ///< log |p - q|
  double log_r3 = 0.0;                ///< log |p - q'|, q' = (xi, -zeta) the image in z = 0
  std::complex<double> regular{0.0};  ///< G_reg = G - log r1 - log r3
  /// @return the full Green function G = log r1 + log r3 + G_reg.
  std::complex<double> value() const { return log_r1 + log_r3 + regular; }
};

/// G at one (p, q) pair with its gradients.
struct GreenPoint {
  GreenSplit split;
  Eigen::Vector2cd grad_q;          ///< (dG/dxi, dG/dzeta): gradient with respect to the SOURCE point q
  Eigen::Vector2cd grad_q_regular;  ///< gradient of G_reg alone with respect to q
  Eigen::Vector2cd grad_p;          ///< (dG/dy, dG/dz): gradient with respect to the FIELD point p
};

/// Deep-water Green function and gradients at a point pair (docs/theory.md §2; Mackay 2021).
/// @param[in] p  field point (y, z), z <= 0.
/// @param[in] q  source point (xi, zeta), zeta <= 0, q != p and q' != p.
/// @param[in] K  wave number omega^2/g, K > 0.
/// @return value split and gradients; time factor e^{-i omega t}.
GreenPoint green2d(const Eigen::Vector2d& p, const Eigen::Vector2d& q, double K);

/// Wave part W = G - log(r1/r3) = -2 Re F - 2 pi i e^{-Z} as a function of V = -K(z+zeta) >= 0 and
/// X = K|y - xi| >= 0 (the W column of the docs/theory.md §2 table).
/// @param[in] V  nondimensional depth sum, >= 0.
/// @param[in] X  nondimensional horizontal distance, >= 0 (X = 0 uses the upper side of the E1 cut).
/// @return W.
std::complex<double> green2d_wave(double V, double X);

/// Values at one source point that the closed-form panel integrals of G_reg need.
struct WaveNode {
  std::complex<double> Z;         ///< V - iX
  std::complex<double> H;         ///< F(Z) + log(-Z), bounded as Z -> 0
  std::complex<double> exp_mZ;    ///< e^{-Z}
  std::complex<double> Z_log_mZ;  ///< Z log(-Z)
};

/// Evaluates the node quantities of the regular part at (V, X).
/// @param[in] V  >= 0.
/// @param[in] X  >= 0.
/// @return the node values; for Z = 0 exactly H = -gamma and Z log(-Z) = 0 (their limits).
WaveNode wave_node(double V, double X);

/// Integrals of G and of dG/dn_q over one straight panel a->b.
struct PanelIntegral {
  std::complex<double> g{0.0};      ///< int_panel G(p, q) ds_q
  std::complex<double> dg_dn{0.0};  ///< int_panel dG/dn_q(p, q) ds_q, n the panel normal given
};

/// Exact integrals over a polyline q_0 .. q_{m-1} of straight panels, for one field point at a time. This is
/// the kernel of the panel method. Everything that depends on the polyline only (panel frames, mirrored
/// panels, the source factors e^{K zeta -/+ i K xi}) is prepared once; per field point and node it costs two
/// real logs, two atan2 and one E1 series: the node values are shared by the two panels that meet there, the
/// image angle doubles as arg(-Z), log|Z| = log K + log r3, and e^{-Z} = e^{K z +/- i K y} e^{K zeta -/+ i K xi}
/// factorises into a field and a source factor.
class PolylineGreenIntegrator {
 public:
  /// @param[in] K        wave number, > 0.
  /// @param[in] nodes    polyline nodes, all with z <= 0; panel j joins nodes[j] and nodes[j+1].
  /// @param[in] normals  unit normal of each panel (size nodes.size() - 1), perpendicular to the panel.
  PolylineGreenIntegrator(double K, const std::vector<Eigen::Vector2d>& nodes, const std::vector<Eigen::Vector2d>& normals);

  /// Integrates G and dG/dn_q over every panel of the polyline for field point p.
  /// @param[in] p           field point (y, z), z <= 0, not on a node.
  /// @param[in] self_panel  index of the panel whose midpoint is p (its double-layer principal value, 0,
  ///                        is used), or -1 if p is not on the polyline.
  /// @param[out] out        out[j] receives the integrals over panel j (size number_of_panels()).
  void integrate(const Eigen::Vector2d& p, int self_panel, PanelIntegral* out);

  /// @return the number of panels.
  int number_of_panels() const { return frames_.panel_count(); }

 private:
  detail::PolylineFrames frames_;
  detail::PolylineWave wave_;
  std::vector<double> scratch_;  ///< per-node and per-panel work arrays
};

/// Convenience wrapper for one panel (tests, diagnostics).
/// @param[in] p   field point.
/// @param[in] a   panel start.
/// @param[in] b   panel end.
/// @param[in] n   unit normal of the panel.
/// @param[in] K   wave number.
/// @param[in] p_is_midpoint  true if p is the midpoint of this panel (principal value of dG/dn).
/// @return int G ds and int dG/dn_q ds over the panel.
PanelIntegral integrate_green_panel(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                    const Eigen::Vector2d& n, double K, bool p_is_midpoint);

namespace detail {
/// atan2(y, x) with the Cephes double-precision atan kernel (S. L. Moshier, Methods and Programs for
/// Mathematical Functions, 1989: rational approximation after reduction to |t| <= tan(pi/8)), about 2x faster
/// than glibc's correctly rounded atan2 and accurate to a few ulp; the panel integrals call it twice per
/// (field point, node). Same quadrant and signed-zero conventions as std::atan2 for finite input
/// (atan2(+0, x<0) = +pi, atan2(-0, x<0) = -pi, atan2(0, 0) = 0).
/// @param[in] y  ordinate.
/// @param[in] x  abscissa.
/// @return the polar angle in [-pi, pi].
double fast_atan2(double y, double x);
}  // namespace detail

}  // namespace driftstrip
