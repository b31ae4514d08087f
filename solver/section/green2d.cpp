// SPDX-License-Identifier: GPL-3.0-or-later
// Deep-water 2D Green function, see green2d.h for the formulas and sources.
#include "solver/section/green2d.h"

#include "solver/section/complex_expint.h"
#include "solver/section/detail/expint_series.h"
#include "solver/section/detail/panel_rows.h"

#include <algorithm>
#include <cmath>

namespace driftstrip {
namespace {

using cd = std::complex<double>;
constexpr double kPi = 3.14159265358979323846264338327950288;
constexpr double kEulerGamma = 0.57721566490153286060651209008240243;

/// 2D cross product a_y b_z - a_z b_y.
inline double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

/// log(r^2) with the harmless convention log(0) := 0 (it is always multiplied by a zero length then).
inline double log_sq(double r2) { return r2 > 0.0 ? std::log(r2) : 0.0; }

/// Closed-form integrals of log|p - q| and d/dn_q log|p - q| over the straight segment a->b (length L,
/// unit tangent t, unit normal n). With u = (p-a).t, w = (p-a).n, sigma = s - u:
///   int log r ds = [sigma/2 log(sigma^2+w^2) - sigma + w atan(sigma/w)]  =  (sb log rb^2 - sa log ra^2)/2 - L + |w| theta
///   int dlog r/dn_q ds = int (q-p).n / r^2 ds = -w int dsigma/(sigma^2 + w^2) = -sign(w) theta,
/// theta in [0, pi] being the angle the segment subtends at p.
/// @param[in] p         field point.
/// @param[in] a, t, n   segment start, unit tangent and unit normal.
/// @param[in] L         segment length.
/// @param[in] log_ra_sq, log_rb_sq  log|p-a|^2, log|p-b|^2 (shared between neighbouring panels).
/// @param[in] theta     subtended angle (from the node polar angles); ignored if on_segment.
/// @param[in] on_segment  true if p is on the segment itself (w = 0, double-layer principal value 0).
/// @param[out] single_layer  int log r ds.
/// @param[out] double_layer  int dlog r/dn_q ds.
inline void log_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& t, const Eigen::Vector2d& n,
                        double L, double log_ra_sq, double log_rb_sq, double theta, bool on_segment, double& single_layer,
                        double& double_layer) {
  const Eigen::Vector2d pa = p - a;
  const double u = pa.dot(t);
  const double w = on_segment ? 0.0 : pa.dot(n);
  if (on_segment) theta = 0.0;
  const double sa = -u, sb = L - u;
  single_layer = 0.5 * (sb * log_rb_sq - sa * log_ra_sq) - L + std::abs(w) * theta;
  double_layer = w > 0.0 ? -theta : (w < 0.0 ? theta : 0.0);
}

/// Node values of the regular part from the shared quantities.
/// @param[in] V, X     >= 0.
/// @param[in] exp_mZ   e^{-Z}.
/// @param[in] log_mZ   log(-Z) (upper side of the cut when X = 0).
/// @return the WaveNode; Z = 0 gives the limits H = -gamma, Z log(-Z) = 0.
inline WaveNode make_wave_node(double V, double X, cd exp_mZ, cd log_mZ) {
  WaveNode w;
  w.Z = cd(V, -X);
  w.exp_mZ = exp_mZ;
  if (V == 0.0 && X == 0.0) {
    w.H = -kEulerGamma;
    w.Z_log_mZ = 0.0;
    return w;
  }
  w.H = detail::exp_e1_plus_log(cd(-V, X), exp_mZ, log_mZ);
  w.Z_log_mZ = cd(V * log_mZ.real() + X * log_mZ.imag(), V * log_mZ.imag() - X * log_mZ.real());  // (V - iX) log
  return w;
}

/// Closed-form integrals of G_reg and dG_reg/dn_q over a piece of panel on which s_x = sign(y - xi) is
/// constant, from node A to node B (length len). Z(s) = Z_A + c s with c = dZ/ds = K(-t_z + i s_x t_y), so
///   int Re H ds = Re[(1/c) int H dZ],  int H dZ = -H + Z log(-Z) - Z + const   (H' = -F, int F dZ = -H + const)
///   int G_reg ds = -2 Re[(dZlogZ - dH)/c] + 2 len (1 + log K) + 2 pi i dE/c
///   int dG_reg/dn_q ds = -2K Re[(n_z - i s_x n_y)(-dH)/c] + 2 pi K (i n_z + s_x n_y) dE/c
/// with dG_reg/dxi = -2K s_x (Im F + pi e^{-Z}), dG_reg/dzeta = -2K Re F - 2 pi i K e^{-Z}, d = B - A.
/// @param[in] A, B   node values at the two ends.
/// @param[in] t, n   unit tangent and normal of the panel.
/// @param[in] sx     sign(y - xi) on this piece (+1 or -1).
/// @param[in] len    length of the piece.
/// @param[in] K      wave number.
/// @param[in] c_len  2 (1 + log K).
/// @param[in,out] acc  accumulated integrals.
inline void regular_piece(const WaveNode& A, const WaveNode& B, const Eigen::Vector2d& t, const Eigen::Vector2d& n, double sx,
                          double len, double K, double c_len, PanelIntegral& acc) {
  // Real arithmetic written out (std::complex products carry a NaN-recovery branch; this is the inner loop).
  // 1/c = conj(c)/K^2, |c| = K.
  const double cr = -t.y() / K, ci = -sx * t.x() / K;
  const double hr = B.H.real() - A.H.real(), hi = B.H.imag() - A.H.imag();  // dH
  const double ur = B.Z_log_mZ.real() - A.Z_log_mZ.real() - hr;             // dZL - dH
  const double ui = B.Z_log_mZ.imag() - A.Z_log_mZ.imag() - hi;
  const double er = B.exp_mZ.real() - A.exp_mZ.real(), ei = B.exp_mZ.imag() - A.exp_mZ.imag();  // dE
  const double dr = er * cr - ei * ci, di = er * ci + ei * cr;                                  // dE / c
  const double two_pi = 2.0 * kPi;
  acc.g += cd(-2.0 * (ur * cr - ui * ci) + len * c_len - two_pi * di, two_pi * dr);
  const double pr = hr * cr - hi * ci, pi = hr * ci + hi * cr;  // dH / c
  const double ny = sx * n.x(), nz = n.y();                     // s_x n_y, n_z
  acc.dg_dn += cd(2.0 * K * (nz * pr + ny * pi) + two_pi * K * (ny * dr - nz * di), two_pi * K * (ny * di + nz * dr));
}

/// Cephes atan(x) for |x| <= 1 after the reduction of atan.c (Moshier 1989): x > tan(pi/8) is mapped by
/// atan(x) = pi/4 + atan((x-1)/(x+1)); then atan(x) = x + x z P(z)/Q(z), z = x^2.
/// @param[in] x  argument, 0 <= x <= 1.
/// @return atan(x).
inline double atan_unit(double x) {
  constexpr double P0 = -8.750608600031904122785E-1, P1 = -1.615753718733365076637E1, P2 = -7.500855792314704667340E1,
                   P3 = -1.228866684490136173410E2, P4 = -6.485021904942025371773E1;
  constexpr double Q0 = 2.485846490142306297962E1, Q1 = 1.650270098316988542046E2, Q2 = 4.328810604912902668951E2,
                   Q3 = 4.853903996359136964868E2, Q4 = 1.945506571482613964425E2;
  constexpr double kTanPi8 = 0.41421356237309504880, kMoreBits = 6.123233995736765886130E-17;
  double y = 0.0, extra = 0.0;
  if (x > kTanPi8) {
    y = 0.25 * kPi;
    extra = 0.5 * kMoreBits;
    x = (x - 1.0) / (x + 1.0);
  }
  const double z = x * x;
  const double p = (((P0 * z + P1) * z + P2) * z + P3) * z + P4;
  const double q = ((((z + Q0) * z + Q1) * z + Q2) * z + Q3) * z + Q4;
  return y + (x + (x * z * p / q + extra));
}

/// Inline body of detail::fast_atan2 (used in the panel loop).
inline double atan2_cephes(double y, double x) {
  const double ay = std::abs(y), ax = std::abs(x);
  if (ax == 0.0 && ay == 0.0) return std::signbit(x) ? std::copysign(kPi, y) : std::copysign(0.0, y);
  double a;
  if (ay <= ax) {
    a = atan_unit(ay / ax);  // in [0, pi/4]
  } else {
    a = 0.5 * kPi - atan_unit(ax / ay);  // in (pi/4, pi/2]
  }
  if (std::signbit(x)) a = kPi - a;
  return std::signbit(y) ? -a : a;
}

/// wave_node(V, 0) for the point where a panel crosses the vertical through the field point (X = 0):
/// e^{-Z} = e^{-V} and log(-Z) = log V + i pi (upper side) without the complex exp/log calls; the same
/// bits as wave_node(V, 0.0) (cos 0 = 1, sin 0 = 0, hypot(V, 0) = V, atan2(+0, -V) = pi exactly).
/// @param[in] V  >= 0.
/// @return the node values.
inline WaveNode wave_node_on_axis(double V) {
  if (V == 0.0) return make_wave_node(0.0, 0.0, cd(1.0, 0.0), cd(0.0));
  return make_wave_node(V, 0.0, cd(std::exp(-V), 0.0), cd(std::log(V), kPi));
}

/// Regular part over a panel that crosses the vertical through the field point p (s_x = sign(y - xi)
/// changes sign at xi(s*) = y): the two pieces either side of s*, joined by the node on the axis.
/// @param[in]     f       the panel.
/// @param[in]     b_y     abscissa of the panel's end node.
/// @param[in]     p       field point.
/// @param[in]     A, B    node values at the panel's start and end.
/// @param[in]     K       wave number.
/// @param[in]     c_len   2 (1 + log K).
/// @param[in,out] acc     accumulated integrals.
inline void crossing_panel(const detail::PolylineFrames::Frame& f, double b_y, const Eigen::Vector2d& p, const WaveNode& A,
                           const WaveNode& B, double K, double c_len, PanelIntegral& acc) {
  const double da = p.x() - f.a.x(), db = p.x() - b_y;
  const double s_star = da / f.t.x();  // xi(s*) = y
  const double V = std::max(0.0, -K * (p.y() + f.a.y() + s_star * f.t.y()));
  const WaveNode mid = wave_node_on_axis(V);
  regular_piece(A, mid, f.t, f.n, da > 0.0 ? 1.0 : -1.0, s_star, K, c_len, acc);
  regular_piece(mid, B, f.t, f.n, db > 0.0 ? 1.0 : -1.0, f.L - s_star, K, c_len, acc);
}

}  // namespace

namespace detail {
double fast_atan2(double y, double x) { return atan2_cephes(y, x); }
}  // namespace detail

WaveNode wave_node(double V, double X) {
  const double eV = std::exp(-V);
  const cd exp_mZ(eV * std::cos(X), eV * std::sin(X));
  const cd log_mZ = (V == 0.0 && X == 0.0) ? cd(0.0) : std::log(cd(-V, X));  // (-V, +0) -> arg = +pi
  return make_wave_node(V, X, exp_mZ, log_mZ);
}

std::complex<double> green2d_wave(double V, double X) {
  const cd F = exp_e1(cd(-V, X));
  const double eV = std::exp(-V);
  const cd e(eV * std::cos(X), eV * std::sin(X));
  return -2.0 * F.real() - cd(0.0, 2.0 * kPi) * e;
}

GreenPoint green2d(const Eigen::Vector2d& p, const Eigen::Vector2d& q, double K) {
  GreenPoint g;
  const double dy = p.x() - q.x();
  const double r1sq = dy * dy + (p.y() - q.y()) * (p.y() - q.y());
  const double r3sq = dy * dy + (p.y() + q.y()) * (p.y() + q.y());
  g.split.log_r1 = 0.5 * std::log(r1sq);
  g.split.log_r3 = 0.5 * std::log(r3sq);
  const double V = std::max(0.0, -K * (p.y() + q.y()));
  const double X = K * std::abs(dy);
  const WaveNode w = wave_node(V, X);
  g.split.regular = -2.0 * w.H.real() + 2.0 * std::log(K) - cd(0.0, 2.0 * kPi) * w.exp_mZ;
  const cd F = w.H - std::log(cd(-V, X));
  const double sx = dy >= 0.0 ? 1.0 : -1.0;
  // dG_reg/dxi = -2K s_x (Im F + pi e^{-Z}),  dG_reg/dzeta = -2K Re F - 2 pi i K e^{-Z}   (H' = -F)
  const cd dreg_dxi = -2.0 * K * sx * (F.imag() + kPi * w.exp_mZ);
  const cd dreg_dzeta = -2.0 * K * F.real() - cd(0.0, 2.0 * kPi * K) * w.exp_mZ;
  g.grad_q_regular << dreg_dxi, dreg_dzeta;
  // Singular parts: d/dq log r1 = (q - p)/r1^2; d/dxi log r3 = -(y - xi)/r3^2, d/dzeta log r3 = (z + zeta)/r3^2.
  g.grad_q << dreg_dxi - dy / r1sq - dy / r3sq, dreg_dzeta + (q.y() - p.y()) / r1sq + (p.y() + q.y()) / r3sq;
  // Field-point gradient: G depends on y - xi, z - zeta (r1) and z + zeta (r3, V).
  g.grad_p << -dreg_dxi + dy / r1sq + dy / r3sq, dreg_dzeta + (p.y() - q.y()) / r1sq + (p.y() + q.y()) / r3sq;
  return g;
}

namespace detail {

PolylineFrames make_frames(const std::vector<Eigen::Vector2d>& nodes, const std::vector<Eigen::Vector2d>& normals,
                           KernelIsa isa) {
  PolylineFrames pf;
  pf.nodes = nodes;
  pf.isa = resolve_isa(isa);
  for (const Eigen::Vector2d& q : nodes) {
    pf.qy.push_back(q.x());
    pf.qz.push_back(q.y());
  }
  const std::size_t m = nodes.size();
  pf.panels.resize(m > 0 ? m - 1 : 0);
  for (std::size_t j = 0; j + 1 < m; ++j) {
    PolylineFrames::Frame& f = pf.panels[j];
    const Eigen::Vector2d d = nodes[j + 1] - nodes[j];
    f.L = d.norm();
    f.a = nodes[j];
    f.t = d / f.L;
    f.n = normals[j];
    f.am = Eigen::Vector2d(f.a.x(), -f.a.y());
    f.tm = Eigen::Vector2d(f.t.x(), -f.t.y());
    f.nm = Eigen::Vector2d(f.n.x(), -f.n.y());
    pf.ty.push_back(f.t.x());
    pf.tz.push_back(f.t.y());
    pf.ny.push_back(f.n.x());
    pf.nz.push_back(f.n.y());
    pf.L.push_back(f.L);
  }
  return pf;
}

void complex_exp(int n, const double* a, const double* b, double* re, double* im, KernelIsa isa) {
#ifdef DRIFTSTRIP_HAVE_AVX2_KERNELS
  if (isa == KernelIsa::kAvx2) {
    avx2::complex_exp(n, a, b, re, im);
    return;
  }
#else
  (void)isa;
#endif
  for (int k = 0; k < n; ++k) {
    const double e = std::exp(a[k]);
    re[k] = e * std::cos(b[k]);
    im[k] = e * std::sin(b[k]);
  }
}

PolylineWave make_wave(const PolylineFrames& f, double K) {
  PolylineWave w;
  w.K = K;
  w.log_K = std::log(K);
  w.c_len = 2.0 * (1.0 + std::log(K));
  const std::size_t m = f.nodes.size();
  // e^{K zeta - i K xi} per node
  std::vector<double> a(m), b(m);
  for (std::size_t k = 0; k < m; ++k) {
    a[k] = K * f.nodes[k].y();
    b[k] = -K * f.nodes[k].x();
  }
  w.src_re.resize(m);
  w.src_im.resize(m);
  complex_exp(static_cast<int>(m), a.data(), b.data(), w.src_re.data(), w.src_im.data(), f.isa);
  return w;
}

void geometry_row(const PolylineFrames& pf, const Eigen::Vector2d& p, int self_panel, double* half_log_r3, double* arg_mZ,
                  double* sg, double* dg) {
  const int m = pf.node_count();
  const double y = p.x(), z = p.y();
#ifdef DRIFTSTRIP_HAVE_AVX2_KERNELS
  if (pf.isa == KernelIsa::kAvx2) {
    constexpr int kStackAvx = 768;
    double sbuf[kStackAvx];
    std::vector<double> sheap;
    double* scratch = sbuf;
    if (3 * m > kStackAvx) {
      sheap.resize(3 * static_cast<std::size_t>(m));
      scratch = sheap.data();
    }
    avx2::geometry_row(pf.kernel(), y, z, self_panel, half_log_r3, arg_mZ, sg, dg, scratch);
    return;
  }
#endif
  constexpr double kHalfPi = 0.5 * kPi;
  // Per node: log r1^2, log r3^2, the polar angle of q - p and that of q' - p (the latter from arg(-Z)).
  // Small fixed-size scratch on the stack for the usual sizes, heap beyond.
  constexpr int kStack = 256;
  double buf[3 * kStack];
  std::vector<double> heap;
  double* lr1 = buf;
  if (m > kStack) {
    heap.resize(3 * static_cast<std::size_t>(m));
    lr1 = heap.data();
  }
  double* phi1 = lr1 + (m > kStack ? m : kStack);
  double* phi3 = phi1 + (m > kStack ? m : kStack);
  for (int k = 0; k < m; ++k) {
    const Eigen::Vector2d& q = pf.nodes[k];
    const double dy = y - q.x();
    const double dz1 = z - q.y(), dz3 = std::min(0.0, z + q.y());
    const double r1sq = dy * dy + dz1 * dz1, r3sq = dy * dy + dz3 * dz3;
    lr1[k] = log_sq(r1sq);
    half_log_r3[k] = 0.5 * log_sq(r3sq);
    phi1[k] = atan2_cephes(-dz1, -dy);  // polar angle of q - p
    // arg(-Z) = atan2(X, -V) = atan2(|y - xi|, z + zeta) in [pi/2, pi]; the polar angle of q' - p,
    // atan2(-(z+zeta), xi - y) in [0, pi], follows from it without a second atan2.
    const double a = atan2_cephes(std::abs(dy), dz3);
    arg_mZ[k] = a;
    phi3[k] = dy <= 0.0 ? a - kHalfPi : 3.0 * kHalfPi - a;
  }
  for (int j = 0; j + 1 < m; ++j) {
    const PolylineFrames::Frame& f = pf.panels[j];
    const bool self = j == self_panel;
    // log r1 over the panel (subtended angle from the wrapped difference of polar angles, < pi off the
    // panel), log r3 over its mirror image (both image nodes lie in z >= 0, angles in [0, pi], no wrap).
    double dphi = phi1[j + 1] - phi1[j];
    if (dphi > kPi) dphi -= 2.0 * kPi;
    if (dphi < -kPi) dphi += 2.0 * kPi;
    double s1, d1, s3, d3;
    log_segment(p, f.a, f.t, f.n, f.L, lr1[j], lr1[j + 1], std::abs(dphi), self, s1, d1);
    // log r3^2 = 2 * (0.5 log r3^2) exactly (scaling by 2 is exact).
    log_segment(p, f.am, f.tm, f.nm, f.L, 2.0 * half_log_r3[j], 2.0 * half_log_r3[j + 1], std::abs(phi3[j + 1] - phi3[j]), false,
                s3, d3);
    sg[j] = s1 + s3;
    dg[j] = d1 + d3;
  }
}

#ifdef DRIFTSTRIP_HAVE_AVX2_KERNELS
/// wave_row through the AVX2 kernels: the vector node stage, the nodes it leaves (continued fraction,
/// asymptotic expansion, Z = 0) by the scalar make_wave_node, the vector panel stage, and the panels that
/// cross the vertical through p split in two by the scalar regular_piece, exactly as in wave_row.
static void wave_row_avx2(const PolylineFrames& pf, const PolylineWave& w, const Eigen::Vector2d& p, cd fld_plus,
                   const double* half_log_r3, const double* arg_mZ, const double* sg, const double* dg, double* g_re, double* g_im,
                   double* d_re, double* d_im) {
  const int m = pf.node_count();
  const double y = p.x(), z = p.y(), K = w.K;
  constexpr int kStack = 256;
  double dbuf[6 * kStack];
  int ibuf[2 * kStack];
  std::vector<double> dheap;
  std::vector<int> iheap;
  double* base = dbuf;
  int* rest = ibuf;
  if (m > kStack) {
    dheap.resize(6 * static_cast<std::size_t>(m));
    iheap.resize(2 * static_cast<std::size_t>(m));
    base = dheap.data();
    rest = iheap.data();
  }
  int* crossing = rest + m;
  KernelNodes nodes{base, base + m, base + 2 * m, base + 3 * m, base + 4 * m, base + 5 * m};
  const KernelPolyline poly = pf.kernel();
  const KernelWave kw = w.kernel();
  const int nrest = avx2::wave_nodes(poly, kw, y, z, fld_plus.real(), fld_plus.imag(), half_log_r3, arg_mZ, nodes, rest);
  for (int r = 0; r < nrest; ++r) {
    const int k = rest[r];
    const Eigen::Vector2d& q = pf.nodes[k];
    const double dy = y - q.x();
    const double V = -K * std::min(0.0, z + q.y()), X = K * std::abs(dy);
    const WaveNode node =
        make_wave_node(V, X, cd(nodes.E_re[k], nodes.E_im[k]), cd(w.log_K + half_log_r3[k], arg_mZ[k]));
    nodes.H_re[k] = node.H.real();
    nodes.H_im[k] = node.H.imag();
    nodes.ZL_re[k] = node.Z_log_mZ.real();
    nodes.ZL_im[k] = node.Z_log_mZ.imag();
  }
  const int ncross = avx2::wave_panels(poly, kw, y, nodes, sg, dg, g_re, g_im, d_re, d_im, crossing);
  auto node_at = [&](int k) {
    WaveNode n;
    n.H = cd(nodes.H_re[k], nodes.H_im[k]);
    n.exp_mZ = cd(nodes.E_re[k], nodes.E_im[k]);
    n.Z_log_mZ = cd(nodes.ZL_re[k], nodes.ZL_im[k]);
    return n;
  };
  for (int r = 0; r < ncross; ++r) {
    const int j = crossing[r];
    const PolylineFrames::Frame& f = pf.panels[j];
    PanelIntegral acc;
    acc.g = sg[j];
    acc.dg_dn = dg[j];
    crossing_panel(f, pf.nodes[j + 1].x(), p, node_at(j), node_at(j + 1), K, w.c_len, acc);
    g_re[j] = acc.g.real();
    g_im[j] = acc.g.imag();
    d_re[j] = acc.dg_dn.real();
    d_im[j] = acc.dg_dn.imag();
  }
}
#endif

void wave_row(const PolylineFrames& pf, const PolylineWave& w, const Eigen::Vector2d& p, const double* half_log_r3,
              const double* arg_mZ, const double* sg, const double* dg, double* g_re, double* g_im, double* d_re, double* d_im) {
  const int m = pf.node_count();
  const double y = p.x(), z = p.y();
  const double K = w.K;
  // Field factors of e^{-Z} = e^{K(z+zeta)} e^{iK|y-xi|}: e^{Kz +/- iKy}.
  const double ez = std::exp(K * z);
  const cd fld_plus(ez * std::cos(K * y), ez * std::sin(K * y));
  const cd fld_minus = std::conj(fld_plus);
#ifdef DRIFTSTRIP_HAVE_AVX2_KERNELS
  if (pf.isa == KernelIsa::kAvx2) {
    wave_row_avx2(pf, w, p, fld_plus, half_log_r3, arg_mZ, sg, dg, g_re, g_im, d_re, d_im);
    return;
  }
#endif
  constexpr int kStack = 256;
  WaveNode buf[kStack];
  std::vector<WaveNode> heap;
  WaveNode* nodes = buf;
  if (m > kStack) {
    heap.resize(m);
    nodes = heap.data();
  }
  for (int k = 0; k < m; ++k) {
    const Eigen::Vector2d& q = pf.nodes[k];
    const double dy = y - q.x();
    const double dz3 = std::min(0.0, z + q.y());
    const double V = -K * dz3, X = K * std::abs(dy);
    const cd& f = dy >= 0.0 ? fld_plus : fld_minus;
    const cd sq(w.src_re[k], dy >= 0.0 ? w.src_im[k] : -w.src_im[k]);
    const cd exp_mZ(f.real() * sq.real() - f.imag() * sq.imag(), f.real() * sq.imag() + f.imag() * sq.real());
    const cd log_mZ(w.log_K + half_log_r3[k], arg_mZ[k]);  // |Z| = K r3
    nodes[k] = make_wave_node(V, X, exp_mZ, log_mZ);
  }
  for (int j = 0; j + 1 < m; ++j) {
    const PolylineFrames::Frame& f = pf.panels[j];
    PanelIntegral acc;
    acc.g = sg[j];
    acc.dg_dn = dg[j];
    // Regular part, split where the panel crosses the vertical through p (s_x changes sign there).
    const double da = y - f.a.x(), db = y - pf.nodes[j + 1].x();
    if ((da > 0.0 && db < 0.0) || (da < 0.0 && db > 0.0)) {
      crossing_panel(f, pf.nodes[j + 1].x(), p, nodes[j], nodes[j + 1], K, w.c_len, acc);
    } else {
      const double sx = (da + db) < 0.0 ? -1.0 : 1.0;
      regular_piece(nodes[j], nodes[j + 1], f.t, f.n, sx, f.L, K, w.c_len, acc);
    }
    g_re[j] = acc.g.real();
    g_im[j] = acc.g.imag();
    d_re[j] = acc.dg_dn.real();
    d_im[j] = acc.dg_dn.imag();
  }
}

}  // namespace detail

PolylineGreenIntegrator::PolylineGreenIntegrator(double K, const std::vector<Eigen::Vector2d>& nodes,
                                                 const std::vector<Eigen::Vector2d>& normals)
    : frames_(detail::make_frames(nodes, normals)), wave_(detail::make_wave(frames_, K)) {
  const std::size_t m = nodes.size(), n = frames_.panels.size();
  scratch_.resize(2 * m + 6 * n);
}

void PolylineGreenIntegrator::integrate(const Eigen::Vector2d& p, int self_panel, PanelIntegral* out) {
  const std::size_t m = frames_.nodes.size(), n = frames_.panels.size();
  double* hl = scratch_.data();
  double* am = hl + m;
  double* sg = am + m;
  double* dg = sg + n;
  double* gr = dg + n;
  double* gi = gr + n;
  double* dr = gi + n;
  double* di = dr + n;
  detail::geometry_row(frames_, p, self_panel, hl, am, sg, dg);
  detail::wave_row(frames_, wave_, p, hl, am, sg, dg, gr, gi, dr, di);
  for (std::size_t j = 0; j < n; ++j) {
    out[j].g = cd(gr[j], gi[j]);
    out[j].dg_dn = cd(dr[j], di[j]);
  }
}

PanelIntegral integrate_green_panel(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                    const Eigen::Vector2d& n, double K, bool p_is_midpoint) {
  PolylineGreenIntegrator integ(K, {a, b}, {n});
  PanelIntegral out;
  integ.integrate(p, p_is_midpoint ? 0 : -1, &out);
  return out;
}

}  // namespace driftstrip
