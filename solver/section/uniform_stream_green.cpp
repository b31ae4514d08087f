// SPDX-License-Identifier: GPL-3.0-or-later
// The 2D pulsating source in a uniform stream; see uniform_stream_green.h for the formulas.
#include "solver/section/uniform_stream_green.h"

#include "solver/section/complex_expint.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace driftstrip {
namespace {

using cd = std::complex<double>;
constexpr double kPi = 3.14159265358979323846264338327950288;
const cd kI(0.0, 1.0);

/// Z of a half at (p, q): Z+/- = -(z + zeta) -/+ i (y - xi). @param[in] side +1 / -1
inline cd half_argument(const Eigen::Vector2d& p, const Eigen::Vector2d& q, int side) {
  return cd(-(p.y() + q.y()), -side * (p.x() - q.x()));
}

/// The roots of g k - (omega - W k)^2 on the half whose stream is W (the k > 0 half; the k < 0 half is the same
/// with -W), with their partial-fraction weights: g / (g k - (omega - W k)^2) = sum_j w_j / (k - a_j).
void add_half(double omega, double W, double g, int side, std::vector<StreamWaveTerm>& out) {
  const double tau = omega * W / g, disc = 1.0 + 4.0 * tau, scale = g / (2.0 * W * W);
  if (W == 0.0 || !std::isfinite(scale) || !std::isfinite(omega * omega / (W * W))) {
    // the deep-water source (also for a stream so small that g / W^2 overflows: its short wave is then far below any
    // length of the problem): one pole at K = omega^2 / g, passed below (d k / d omega > 0)
    out.push_back({cd(omega * omega / g), cd(1.0), side, +1});
    return;
  }
  if (disc > 0.0) {
    const double q = std::sqrt(disc);
    const double k2 = scale * (1.0 + 2.0 * tau + q);
    const double k1 = omega * omega / (W * W * k2);  // the product of the roots; no cancellation as W -> 0
    const double c = 1.0 / q;
    for (int j = 0; j < 2; ++j) {
      const double k = j == 0 ? k1 : k2;
      // the radiation condition omega -> omega + i eps moves the root by 2 i eps (omega - W k) / D'(k),
      // D'(k) = g + 2 W (omega - W k) (uniform_stream_green.h)
      const double rel = omega - W * k;
      const double shift = rel / (g + 2.0 * W * rel);
      out.push_back({cd(k), cd(j == 0 ? c : -c), side, shift > 0.0 ? +1 : -1});
    }
  } else {
    const double q = std::sqrt(-disc);
    const cd k1 = scale * cd(1.0 + 2.0 * tau, -q), k2 = std::conj(k1);
    const cd c = 1.0 / (kI * q);  // 1 / (k2 - k1) in units of g / W^2
    out.push_back({k1, c, side, 0});
    out.push_back({k2, -c, side, 0});
  }
}

/// Closed-form integrals of log|p - q| and of d/dn_q log|p - q| over the segment a -> b with unit normal n
/// (the formulas of green2d.cpp's log_segment): with u, w the coordinates of p along and across the segment,
/// int log r ds = [(sb log rb^2 - sa log ra^2)/2 - L + |w| theta], int dlog r/dn_q ds = -sign(w) theta.
std::pair<double, double> log_panel(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                    const Eigen::Vector2d& n, bool on_panel) {
  const Eigen::Vector2d d = b - a, pa = a - p, pb = b - p;
  const double L = d.norm();
  const Eigen::Vector2d t = d / L;
  const double u = (p - a).dot(t), w = on_panel ? 0.0 : (p - a).dot(n);
  const double theta = on_panel ? 0.0 : std::atan2(std::abs(pa.x() * pb.y() - pa.y() * pb.x()), pa.dot(pb));
  const double ra2 = pa.squaredNorm(), rb2 = pb.squaredNorm();
  const double la = ra2 > 0.0 ? std::log(ra2) : 0.0, lb = rb2 > 0.0 ? std::log(rb2) : 0.0;
  const double single = 0.5 * ((L - u) * lb + u * la) - L + std::abs(w) * theta;
  return {single, w > 0.0 ? -theta : (w < 0.0 ? theta : 0.0)};
}

}  // namespace

cd stream_ray_integral(cd a, int pole, cd Z) {
  if (pole != 0) {
    // real root: from the principal branch for Im Z <= 0 (the ray (k - a) Z passes the origin on the side of the
    // pole's displacement), by conjugation for Im Z > 0: R_sigma(a, Z) = conj(R_-sigma(a, conj Z))
    const double ar = a.real();
    if (Z.imag() <= 0.0) {
      cd r = exp_e1(-ar * Z);
      if (pole > 0) r += 2.0 * kPi * kI * std::exp(-ar * Z);
      return r;
    }
    const cd Zc = std::conj(Z);
    cd r = exp_e1(-ar * Zc);
    if (pole < 0) r += 2.0 * kPi * kI * std::exp(-ar * Zc);
    return std::conj(r);
  }
  // complex root: e^{-aZ} int_{ray} e^{-t}/t dt along t = (k - a) Z; the principal E1 plus 2 pi i for a crossing of
  // the negative real axis from above (Im Z < 0), minus it from below (Im Z > 0)
  const cd t0 = -a * Z;
  cd r = exp_e1(t0);
  if (Z.imag() != 0.0) {
    const double ks = (a * Z).imag() / Z.imag();
    // ks == 0 with Im Z < 0: the ray starts on the cut and leaves it downwards, so it needs the lower side that exp_e1
    // (upper side on the cut) does not give
    const bool crosses = (ks > 0.0 || (ks == 0.0 && Z.imag() < 0.0)) && ((ks - a) * Z).real() < 0.0;
    if (crosses) r += (Z.imag() < 0.0 ? 1.0 : -1.0) * 2.0 * kPi * kI * std::exp(t0);
  }
  return r;
}

UniformStreamGreen::UniformStreamGreen(double omega, double W, double g) : omega_(omega), W_(W), g_(g), tau_(omega * W / g) {
  if (!(omega > 0.0) || !std::isfinite(omega) || !std::isfinite(W) || !(g > 0.0))
    throw std::invalid_argument("uniform-stream source: omega and g must be finite and > 0, W finite");
  if (std::abs(std::abs(tau_) - 0.25) < 1e-6)
    throw std::invalid_argument("uniform-stream source: tau = omega W / g = " + std::to_string(tau_) +
                                " is at the critical 1/4, where the two upstream roots merge (their group velocity relative "
                                "to the section is zero) and the source's partial fractions are singular; move omega or "
                                "the cross-flow by a little");
  add_half(omega, W, g, +1, terms_);
  add_half(omega, -W, g, -1, terms_);
}

std::vector<StreamWave> UniformStreamGreen::waves() const {
  std::vector<StreamWave> out;
  for (const StreamWaveTerm& t : terms_) {
    if (t.pole == 0) continue;
    const double k = t.a.real();
    // R's wave term 2 pi i e^{-aZ} is on y > xi for the k > 0 half with the pole below, y < xi above; the k < 0 half
    // mirrored
    StreamWave w;
    w.k_1_m = k;
    w.towards = t.side * t.pole;
    w.side = t.side;
    // omega = W k_s + s' sqrt(g |k_s|) on the signed wave number k_s = side k, s' = sign(omega - W k_s)
    const double ks = t.side * k;
    const double sp = (omega_ - W_ * ks) > 0.0 ? 1.0 : -1.0;
    w.group_velocity_m_s = W_ + sp * (ks > 0 ? 1.0 : -1.0) * 0.5 * std::sqrt(g_ / k);
    out.push_back(w);
  }
  return out;
}

UniformStreamGreen::Point UniformStreamGreen::at(const Eigen::Vector2d& p, const Eigen::Vector2d& q) const {
  const double dy = p.x() - q.x(), dz1 = p.y() - q.y(), dz3 = p.y() + q.y();
  const double r1sq = dy * dy + dz1 * dz1, r3sq = dy * dy + dz3 * dz3;
  Point out;
  out.value = 0.5 * std::log(r1sq) - 0.5 * std::log(r3sq);
  // d/dxi log r1 = -dy / r1^2, d/dzeta log r1 = -dz1 / r1^2; d/dxi log r3 = -dy / r3^2, d/dzeta log r3 = dz3 / r3^2
  out.grad_q = Eigen::Vector2cd(-dy / r1sq + dy / r3sq, -dz1 / r1sq - dz3 / r3sq);
  for (const StreamWaveTerm& t : terms_) {
    const cd Z = half_argument(p, q, t.side);
    const cd R = stream_ray_integral(t.a, t.pole, Z);
    const cd dR = -t.a * R - 1.0 / Z;  // dR/dZ
    out.value -= t.w * R;
    // dZ/dxi = i side, dZ/dzeta = -1
    out.grad_q -= t.w * dR * Eigen::Vector2cd(kI * double(t.side), -1.0);
  }
  return out;
}

UniformStreamGreen::NodeTerms UniformStreamGreen::node_terms(const Eigen::Vector2d& p, const Eigen::Vector2d& q) const {
  NodeTerms t;
  // Z- = conj(Z+), and log is conjugation-symmetric away from its cut (Re Z >= 0 here): one complex log per node
  t.Z[0] = half_argument(p, q, +1);
  t.Z[1] = std::conj(t.Z[0]);
  t.logZ[0] = std::log(t.Z[0]);
  t.logZ[1] = std::conj(t.logZ[0]);
  for (std::size_t k = 0; k < terms_.size(); ++k) {
    const StreamWaveTerm& tm = terms_[k];
    t.R[k] = stream_ray_integral(tm.a, tm.pole, t.Z[tm.side > 0 ? 0 : 1]);
  }
  return t;
}

std::pair<cd, cd> UniformStreamGreen::panel(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                            const Eigen::Vector2d& n, bool p_is_midpoint) const {
  return panel_with(p, a, b, n, p_is_midpoint, node_terms(p, a), node_terms(p, b));
}

std::pair<cd, cd> UniformStreamGreen::panel_with(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                                 const Eigen::Vector2d& n, bool p_is_midpoint, const NodeTerms& ta,
                                                 const NodeTerms& tb) const {
  const auto [s1, d1] = log_panel(p, a, b, n, p_is_midpoint);
  // log r3 over the image panel, with the image normal (d/dn_q log |p - q'| = d/dn' log |p - q'| at q')
  const Eigen::Vector2d am(a.x(), -a.y()), bm(b.x(), -b.y()), nm(n.x(), -n.y());
  const auto [s3, d3] = log_panel(p, am, bm, nm, false);
  cd g = s1 - s3, dg = d1 - d3;
  const Eigen::Vector2d t = (b - a).normalized();
  for (std::size_t k = 0; k < terms_.size(); ++k) {
    const StreamWaveTerm& tm = terms_[k];
    const int h = tm.side > 0 ? 0 : 1;
    // Z is linear along the panel: dZ/ds = -t_z + i side t_y; dZ/dn_q = -n_z + i side n_y. int R ds from the
    // antiderivative P = -(R + log Z) / a (dR/dZ = -aR - 1/Z), int dR/dn_q ds = (dZ/dn_q)(R_b - R_a) / (dZ/ds)
    const cd dzds(-t.y(), tm.side * t.x()), dzdn(-n.y(), tm.side * n.x());
    const cd Pa = -(ta.R[k] + ta.logZ[h]) / tm.a, Pb = -(tb.R[k] + tb.logZ[h]) / tm.a;
    g -= tm.w * (Pb - Pa) / dzds;
    dg -= tm.w * dzdn * (tb.R[k] - ta.R[k]) / dzds;
  }
  return {g, dg};
}

}  // namespace driftstrip
