// SPDX-License-Identifier: GPL-3.0-or-later
// Radiation of a section in a uniform cross-flow; see cross_flow_section.h for the formulation.
#include "solver/section/cross_flow_section.h"

#include <Eigen/LU>
#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace driftstrip {
namespace {

using cd = std::complex<double>;
using Eigen::Vector2d;
constexpr double kPi = 3.14159265358979323846264338327950288;
const cd kI(0.0, 1.0);

/// The panels of one piece in the section's order, with the arc length of their midpoints along the contour.
struct PiecePanels {
  int first = 0, count = 0;
  bool closed = false;
  std::vector<double> arc;  ///< midpoint arc lengths
};

/// The panels of every piece (piece_panels, section_bem.h) and each piece's midpoint arc lengths.
void build_panels(const SectionGeometry& g, std::vector<Panel>& panels, std::vector<PiecePanels>& pieces) {
  for (const SectionContour& c : g.pieces) {
    PiecePanels pp;
    pp.first = static_cast<int>(panels.size());
    pp.closed = c.submerged;
    double s = 0.0;
    for (const Panel& p : piece_panels(c)) {
      pp.arc.push_back(s + 0.5 * p.length);
      s += p.length;
      panels.push_back(p);
    }
    pp.count = static_cast<int>(panels.size()) - pp.first;
    pieces.push_back(pp);
  }
}

/// d(phi)/ds at the midpoints of a piece: the derivative of the parabola through each midpoint and its two
/// neighbours in arc length (one-sided at open ends, wrapped on a closed piece).
/// @param[in] pp the piece @param[in] phi all panels' values @param[out] out all panels' derivatives
void tangential_derivative(const PiecePanels& pp, const Eigen::VectorXcd& phi, double perimeter, Eigen::VectorXcd& out) {
  const int n = pp.count;
  auto value = [&](int k) { return phi(pp.first + ((k % n) + n) % n); };
  auto arc = [&](int k) {
    const int w = ((k % n) + n) % n;
    return pp.arc[w] + perimeter * ((k - w) / n);
  };
  for (int j = 0; j < n; ++j) {
    int c = j;  // the centre of the three points
    if (!pp.closed) c = std::clamp(j, 1, n - 2);
    const double s0 = arc(c - 1), s1 = arc(c), s2 = arc(c + 1), s = arc(j);
    const cd f0 = value(c - 1), f1 = value(c), f2 = value(c + 1);
    // derivative of the Lagrange parabola at s
    const cd d = f0 * ((s - s1) + (s - s2)) / ((s0 - s1) * (s0 - s2)) + f1 * ((s - s0) + (s - s2)) / ((s1 - s0) * (s1 - s2)) +
                 f2 * ((s - s0) + (s - s1)) / ((s2 - s0) * (s2 - s1));
    out(pp.first + j) = d;
  }
}

/// A waterline end of a piece and the linear continuation of the panel values to it: phi(corner) = alpha phi_j1 +
/// beta phi_j2, d(phi)/ds = (phi_j2 - phi_j1) ds along `into` (the contour's direction away from the corner), and
/// phi_xi = V_n n_y + d(phi)/ds into_y with the corner panel's normal.
struct Corner {
  Vector2d node, into;
  int j1 = 0, j2 = 0;
  double alpha = 1.0, beta = 0.0, ds = 0.0;
  double sign = 1.0;  ///< + starboard end (the free surface on its left), - port end
};

std::vector<Corner> waterline_corners(const std::vector<Panel>& panels, const std::vector<PiecePanels>& pieces) {
  std::vector<Corner> out;
  for (const PiecePanels& pp : pieces) {
    if (pp.closed || pp.count < 2) continue;
    for (int end = 0; end < 2; ++end) {
      Corner c;
      c.j1 = end == 0 ? pp.first : pp.first + pp.count - 1;
      c.j2 = end == 0 ? c.j1 + 1 : c.j1 - 1;
      const Panel& p1 = panels[c.j1];
      const Panel& p2 = panels[c.j2];
      c.node = end == 0 ? p1.start : p1.end;
      c.into = (end == 0 ? (p1.end - p1.start) : (p1.start - p1.end)) / p1.length;
      const double s1 = 0.5 * p1.length, s2 = p1.length + 0.5 * p2.length;
      c.alpha = 1.0 + s1 / (s2 - s1);
      c.beta = -s1 / (s2 - s1);
      c.ds = 1.0 / (s2 - s1);
      c.sign = end == 0 ? 1.0 : -1.0;
      out.push_back(c);
    }
  }
  return out;
}

/// int over a straight panel of e^{a zeta - i t a xi} (exact: the exponent is linear along the panel).
cd exp_panel_integral(const Panel& p, double a, double t) {
  const cd b0(a * p.start.y(), -t * a * p.start.x()), b1(a * p.end.y(), -t * a * p.end.x());
  const cd d = b1 - b0;
  // both ends' exponentials are bounded (zeta <= 0); e^{b0} (e^d - 1) / d would overflow times underflow for a short wave
  if (std::abs(d) < 1e-8) return std::exp(b0) * p.length * (1.0 + 0.5 * d);
  return (std::exp(b1) - std::exp(b0)) / d * p.length;
}


}  // namespace

CrossFlowRadiation solve_cross_flow_radiation(const SectionGeometry& g, double omega, double W, const BemOptions& opt,
                                              const std::vector<CrossFlowIncidentWave>& incident, ConvectivePressure convective) {
  validate_section(g);
  if (!std::isfinite(omega) || omega <= 0.0)
    throw std::invalid_argument("cross-flow section: omega must be finite and > 0, got " + std::to_string(omega));
  if (!std::isfinite(W)) throw std::invalid_argument("cross-flow section: the cross-flow must be finite");
  for (const SectionContour& c : g.pieces)
    if (c.points.size() < 4) throw std::invalid_argument("cross-flow section: a piece needs at least 3 panels");
  const double grav = opt.g_m_s2;
  const UniformStreamGreen green(omega, W, grav);
  std::vector<Panel> panels;
  std::vector<PiecePanels> pieces;
  build_panels(g, panels, pieces);
  const int N = static_cast<int>(panels.size());

  // interior waterline points (section_bem.h's rule and count). In a stream they sit a little below z = 0 (2 % of the
  // waterline beam), still inside the body: on z = 0 the short wave 2 pi W^2 / g does not decay, and the lid rows took
  // O(1) terms of it that cancel only to the panels' accuracy (a_12 changed sign at W = 1e-6 m/s on a semicircle); a
  // point anywhere inside the body gives the same identity 0 = ... In still water they stay on z = 0 as in section_bem.
  std::vector<Vector2d> lid;
  const double K = omega * omega / grav;
  for (std::size_t pc = 0; pc < pieces.size(); ++pc) {
    if (!opt.remove_irregular_frequencies || pieces[pc].closed) continue;
    const double ys = std::min(panels[pieces[pc].first].start.x(), panels[pieces[pc].first + pieces[pc].count - 1].end.x());
    const double ye = std::max(panels[pieces[pc].first].start.x(), panels[pieces[pc].first + pieces[pc].count - 1].end.x());
    int M = opt.interior_points;
    if (M < 0) M = std::clamp(static_cast<int>(std::lround(4.0 * K * (ye - ys) / kPi)), 4, 20);
    const double z_lid = -0.02 * (ye - ys);
    for (int i = 0; i < M; ++i) lid.emplace_back(ys + (i + 0.5) * (ye - ys) / M, z_lid);
  }
  const int M = static_cast<int>(lid.size());

  for (const CrossFlowIncidentWave& w : incident)
    if (!(w.wave_number_1_m > 0) || !(w.omega_rad_s != 0) || !std::isfinite(w.sin_heading) || std::abs(w.sin_heading) > 1.0)
      throw std::invalid_argument("cross-flow section: an incident wave needs k > 0, omega != 0 and |sin chi| <= 1");
  const int nw_in = static_cast<int>(incident.size()), nc = 3 + nw_in;
  // normal velocities: radiation per unit velocity n_j + i m_j / omega, m_roll = W n_z; diffraction -d(phi_0)/dn of the
  // incident wave phi_0 = -i (g / omega_0) e^{k z + i k y sin chi} (internal; API (i g / omega_0) e^{k z - i k y sin chi},
  // strip.cpp), averaged exactly over each panel
  Eigen::MatrixXcd Vn(N, nc);
  Eigen::MatrixXd nk(N, 3);
  for (int j = 0; j < N; ++j) {
    const Panel& p = panels[j];
    nk(j, 0) = p.normal.x();
    nk(j, 1) = p.normal.y();
    nk(j, 2) = roll_normal(p.midpoint, p.normal, opt.roll_axis_m);
    for (int c = 0; c < 3; ++c) Vn(j, c) = nk(j, c);
    Vn(j, 2) += kI * W * p.normal.y() / omega;
    for (int q = 0; q < nw_in; ++q) {
      const CrossFlowIncidentWave& w = incident[q];
      const double k = w.wave_number_1_m, sc = w.sin_heading;
      const cd mean = -kI * (grav / w.omega_rad_s) * exp_panel_integral(p, k, -sc) / p.length;
      Vn(j, 3 + q) = -k * cd(p.normal.y(), sc * p.normal.x()) * mean;
    }
  }

  Eigen::MatrixXcd A = Eigen::MatrixXcd::Zero(N + M, N), S(N + M, N);
  for (int i = 0; i < N + M; ++i) {
    const Vector2d& x = i < N ? panels[i].midpoint : lid[i - N];
    // the node terms once per node: consecutive panels of a piece share their common node
    for (const PiecePanels& pp : pieces) {
      UniformStreamGreen::NodeTerms start = green.node_terms(x, panels[pp.first].start);
      for (int j = pp.first; j < pp.first + pp.count; ++j) {
        const UniformStreamGreen::NodeTerms end = green.node_terms(x, panels[j].end);
        const auto [gi, dgi] = green.panel_with(x, panels[j].start, panels[j].end, panels[j].normal, i == j, start, end);
        S(i, j) = gi;
        A(i, j) = dgi;
        start = end;
      }
    }
    if (i < N) A(i, i) += kPi;
  }
  Eigen::MatrixXcd B = S * Vn;

  // Waterline terms of the free-surface integral: E(x) = (1/g) sum over the waterline ends of sign Q, Q = -2 i omega W
  // phi G + W^2 (G phi_xi - phi G_xi), + at a starboard end (the free surface on its left), - at a port end; the
  // identity reads c phi + int phi dG/dn - E = int V_n G.
  const std::vector<Corner> corners = waterline_corners(panels, pieces);
  for (const Corner& c : corners) {
    if (W == 0.0) break;
    for (int i = 0; i < N + M; ++i) {
      const Vector2d& x = i < N ? panels[i].midpoint : lid[i - N];
      const UniformStreamGreen::Point gp = green.at(x, c.node);
      const cd G = gp.value, Gxi = gp.grad_q(0);
      const cd cphi = c.sign / grav * (-2.0 * kI * omega * W * G - W * W * Gxi);  // times phi(corner)
      const cd cphis = c.sign / grav * W * W * G * c.into.x();                     // times d(phi)/ds
      A(i, c.j1) -= cphi * c.alpha - cphis * c.ds;
      A(i, c.j2) -= cphi * c.beta + cphis * c.ds;
      for (int m = 0; m < nc; ++m) B(i, m) += c.sign / grav * W * W * G * Vn(c.j1, m) * panels[c.j1].normal.x();
    }
  }

  Eigen::MatrixXcd phi;
  if (M > 0) {
    phi = A.colPivHouseholderQr().solve(B);
  } else {
    phi = A.partialPivLu().solve(B);
  }
  if (!phi.allFinite()) throw std::runtime_error("cross-flow section: the panel system is singular");

  // the pressure's convective term: d(phi)/dy = V_n n_y + d(phi)/ds t_y at the midpoints
  CrossFlowRadiation r;
  r.omega_rad_s = omega;
  r.cross_flow_m_s = W;
  r.tau = green.tau();
  r.waves = green.waves();
  Eigen::Matrix3cd T = Eigen::Matrix3cd::Zero();
  Eigen::MatrixXcd pressure(N, nc);  // phi + (i W / omega) d(phi)/dy, internal
  std::vector<cd> tuck_roll;         // Tuck's form of int n_4 (i W / omega) d(phi_j)/dy ds per column
  for (int j = 0; j < nc; ++j) {
    Eigen::VectorXcd col = phi.col(j), dphids(N);
    for (const PiecePanels& pp : pieces) {
      double perimeter = 0.0;
      for (int k = 0; k < pp.count; ++k) perimeter += panels[pp.first + k].length;
      tangential_derivative(pp, col, perimeter, dphids);
    }
    for (int p = 0; p < N; ++p) {
      const Vector2d t = (panels[p].end - panels[p].start) / panels[p].length;
      const cd dphidy = Vn(p, j) * panels[p].normal.x() + dphids(p) * t.x();
      pressure(p, j) = col(p) + kI * W / omega * dphidy;
    }
  }
  if (convective == ConvectivePressure::Tuck) {
    // int n_k (i W / omega) d(phi)/dy ds = -(i / omega) int m_k phi ds with m = (0, 0, W n_z): the convective part of
    // each column moves from the pressure to its m-term integral (the roll row only)
    for (int j = 0; j < nc; ++j) {
      cd m_phi = 0.0;
      for (int p = 0; p < N; ++p) m_phi += W * panels[p].normal.y() * phi(p, j) * panels[p].length;
      tuck_roll.push_back(-kI / omega * m_phi);  // Tuck's form of int n_4 (i W / omega) d(phi_j)/dy ds (exact for a tangent stream)
      for (int p = 0; p < N; ++p) pressure(p, j) = phi(p, j);
    }
  }
  for (int j = 0; j < 3; ++j) {
    for (int p = 0; p < N; ++p)
      for (int k = 0; k < 3; ++k) T(k, j) -= pressure(p, j) * nk(p, k) * panels[p].length;
    if (convective == ConvectivePressure::Tuck) T(2, j) -= tuck_roll[j];
  }
  for (int q = 0; q < nw_in; ++q) {
    Eigen::Vector3cd d = Eigen::Vector3cd::Zero(), dc = Eigen::Vector3cd::Zero();
    for (int p = 0; p < N; ++p)
      for (int k = 0; k < 3; ++k) {
        d(k) += phi(p, 3 + q) * nk(p, k) * panels[p].length;
        dc(k) += (pressure(p, 3 + q) - phi(p, 3 + q)) * nk(p, k) * panels[p].length;
      }
    if (convective == ConvectivePressure::Tuck) dc(2) = tuck_roll[3 + q];
    r.diffraction.push_back(d.conjugate());
    r.convective_diffraction.push_back(dc.conjugate());
  }
  r.added_mass = opt.rho_kg_m3 * T.real();
  r.damping = opt.rho_kg_m3 * omega * T.imag();
  r.panels = panels;
  r.normal_velocity = nk;
  r.potential = phi.leftCols(3).conjugate();

  r.corner_potential.resize(static_cast<Eigen::Index>(corners.size()), 3);
  r.corner_slope.resize(static_cast<Eigen::Index>(corners.size()), 3);
  for (std::size_t ci = 0; ci < corners.size(); ++ci) {
    const Corner& c = corners[ci];
    r.corner_y.push_back(c.node.x());
    for (int j = 0; j < 3; ++j) {
      r.corner_potential(ci, j) = c.alpha * phi(c.j1, j) + c.beta * phi(c.j2, j);
      r.corner_slope(ci, j) = Vn(c.j1, j) * panels[c.j1].normal.x() + (phi(c.j2, j) - phi(c.j1, j)) * c.ds * c.into.x();
    }
  }
  // Far field of each wave: G -> -w pole 2 pi i e^{-aZ} on the wave's side (uniform_stream_green.h), so in
  // phi = (1/2 pi)[-int phi dG/dn + int G V_n + E] the wave e^{a z + i s a y} has the coefficient
  // C = -i w pole [sum (V_n - phi (a n_z - i s a n_y)) int e ds + (1/g) sum_corners sign (-2 i omega W phi_c
  //     + W^2 (phi_xi + i s a phi_c)) e_c],  e = e^{a zeta - i s a xi}
  int nw = 0;
  for (const StreamWaveTerm& t : green.terms()) nw += t.pole != 0;
  r.wave_potential.resize(nw, 3);
  int row = 0;
  for (const StreamWaveTerm& t : green.terms()) {
    if (t.pole == 0) continue;
    const double a = t.a.real();
    const int s = t.side;
    const cd pref = -kI * t.w * double(t.pole);
    for (int j = 0; j < 3; ++j) {
      cd sum = 0.0;
      for (int p = 0; p < N; ++p) {
        const Panel& pn = panels[p];
        sum += (Vn(p, j) - phi(p, j) * cd(a * pn.normal.y(), -s * a * pn.normal.x())) * exp_panel_integral(pn, a, double(s));
      }
      for (std::size_t ci = 0; ci < corners.size(); ++ci) {
        const Corner& c = corners[ci];
        const cd phic = r.corner_potential(ci, j), phixi = r.corner_slope(ci, j);
        const cd ec = std::exp(cd(0.0, -s * a * c.node.x()));
        sum += c.sign / grav * (-2.0 * kI * omega * W * phic + W * W * (phixi + kI * double(s) * a * phic)) * ec;
      }
      r.wave_potential(row, j) = std::conj(pref * sum);
    }
    ++row;
  }
  // the corner values in the API convention
  r.corner_potential = r.corner_potential.conjugate().eval();
  r.corner_slope = r.corner_slope.conjugate().eval();
  return r;
}

}  // namespace driftstrip
