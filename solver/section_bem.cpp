// SPDX-License-Identifier: GPL-3.0-or-later
// Close-fit 2D section panel method; see section_bem.h for the formulation and the conventions.
#include "solver/section_bem.h"

#include "solver/green2d.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace driftstrip {
namespace {

using cd = std::complex<double>;
using Eigen::Vector2d;
constexpr double kPi = 3.14159265358979323846264338327950288;
const cd kI(0.0, 1.0);

// ------------------------------------------------------------------------------------------------------
// Geometry validation

/// Twice the signed area of triangle (a, b, c): > 0 if a -> b -> c turns left (counter-clockwise).
double orient(const Vector2d& a, const Vector2d& b, const Vector2d& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

/// True if point c lies on segment [a, b] within distance tol.
bool on_segment(const Vector2d& a, const Vector2d& b, const Vector2d& c, double tol) {
  const Vector2d d = b - a;
  const double L2 = d.squaredNorm();
  const double s = L2 > 0.0 ? std::clamp((c - a).dot(d) / L2, 0.0, 1.0) : 0.0;
  return (a + s * d - c).norm() <= tol;
}

/// True if the closed segments [a, b] and [c, d] intersect or touch (within tol).
bool segments_intersect(const Vector2d& a, const Vector2d& b, const Vector2d& c, const Vector2d& d, double tol) {
  if (std::max(a.x(), b.x()) + tol < std::min(c.x(), d.x()) || std::max(c.x(), d.x()) + tol < std::min(a.x(), b.x()) ||
      std::max(a.y(), b.y()) + tol < std::min(c.y(), d.y()) || std::max(c.y(), d.y()) + tol < std::min(a.y(), b.y())) {
    return false;
  }
  const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) return true;
  return on_segment(a, b, c, tol) || on_segment(a, b, d, tol) || on_segment(c, d, a, tol) || on_segment(c, d, b, tol);
}

[[noreturn]] void fail(const std::string& msg) { throw std::invalid_argument("validate_section: " + msg); }

std::string pt(const Vector2d& p) {
  std::ostringstream s;
  s.precision(12);
  s << "(" << p.x() << ", " << p.y() << ")";
  return s.str();
}

/// Segments of a piece closed by its waterline lid: segment i joins point i and i+1, the last one (index n-1)
/// is the lid from the port waterline point back to the starboard one.
std::pair<Vector2d, Vector2d> closed_segment(const std::vector<Vector2d>& P, std::size_t i) {
  return {P[i], P[(i + 1) % P.size()]};
}

// ------------------------------------------------------------------------------------------------------
// Discretisation

/// Panels of all pieces plus, per piece, the node and normal arrays the Green integrator takes.
struct Discretisation {
  std::vector<Panel> panels;                      ///< all pieces, in order
  std::vector<std::vector<Vector2d>> nodes;       ///< per piece (waterline ends snapped to z = 0)
  std::vector<std::vector<Vector2d>> normals;     ///< per piece, per panel
  std::vector<int> first_panel;                   ///< per piece, index of its first panel in `panels`
  std::vector<Vector2d> lid;                      ///< interior waterline points of all pieces
};

/// Builds Frank's straight panels (one per pair of consecutive offset points) and the interior waterline
/// points. Lid points of a piece sit at the midpoints of M equal parts of its waterline [y_s, y_e], so that
/// none coincides with a waterline end (where the body panel meets z = 0) and they are symmetric for a
/// symmetric section.
/// @param[in] g    validated geometry.
/// @param[in] K    wave number (for the automatic lid point count).
/// @param[in] opt  options (removal switch, point count).
/// @return the discretisation.
Discretisation discretise(const SectionGeometry& g, double K, const BemOptions& opt) {
  Discretisation d;
  for (const SectionContour& piece : g.pieces) {
    std::vector<Vector2d> P = piece.points;
    P.front().y() = 0.0;  // validated to be within 1e-9 size of z = 0: make it exact
    P.back().y() = 0.0;
    d.first_panel.push_back(static_cast<int>(d.panels.size()));
    std::vector<Vector2d> normals;
    for (std::size_t i = 0; i + 1 < P.size(); ++i) {
      Panel p;
      p.start = P[i];
      p.end = P[i + 1];
      p.midpoint = 0.5 * (P[i] + P[i + 1]);
      const Vector2d t = P[i + 1] - P[i];
      p.length = t.norm();
      p.normal = Vector2d(t.y(), -t.x()) / p.length;  // right of travel: out of the body for starboard->port
      normals.push_back(p.normal);
      d.panels.push_back(p);
    }
    d.nodes.push_back(P);
    d.normals.push_back(normals);
    if (opt.remove_irregular_frequencies) {
      const double ys = std::min(P.front().x(), P.back().x()), ye = std::max(P.front().x(), P.back().x());
      const double beam = ye - ys;
      int M = opt.interior_points;
      if (M < 0) M = std::clamp(static_cast<int>(std::lround(4.0 * K * beam / kPi)), 4, 20);
      for (int i = 0; i < M; ++i) d.lid.emplace_back(ys + (i + 0.5) * beam / M, 0.0);
    }
  }
  return d;
}

/// Roll normal n_4 = (y - y_c) n_z - (z - z_c) n_y (theory-notes §2.1) at a point.
inline double roll_normal(const Vector2d& q, const Vector2d& n, const Vector2d& axis) {
  return (q.x() - axis.x()) * n.y() - (q.y() - axis.y()) * n.x();
}

/// Integrals over one straight panel of e^{alpha + beta s} and s e^{alpha + beta s}, s in [0, L]:
/// I0 = e^alpha L (e^x - 1)/x, I1 = e^alpha L^2 (e^x (x - 1) + 1)/x^2 with x = beta L; power series for
/// |x| < 0.05 (no cancellation; 10 terms reach 1e-17), closed form otherwise (cancellation <= 1/|x|^2 eps).
/// @param[in] alpha, beta  exponent coefficients.
/// @param[in] L            panel length.
/// @param[out] I0, I1      the two moments.
void exp_moments(cd alpha, cd beta, double L, cd& I0, cd& I1) {
  const cd x = beta * L;
  const cd ea = std::exp(alpha);
  cd f0, f1;
  if (std::norm(x) < 0.0025) {
    // (e^x - 1)/x = sum x^n/(n+1)!,  (e^x(x-1)+1)/x^2 = sum x^n/(n! (n+2))
    cd term = 1.0;  // x^n / n!
    f0 = 0.0;
    f1 = 0.0;
    for (int n = 0; n < 10; ++n) {
      f0 += term * (1.0 / (n + 1));
      f1 += term * (1.0 / (n + 2));
      term *= x * (1.0 / (n + 1));
    }
  } else {
    const cd ex = std::exp(x);
    const cd inv_x = 1.0 / x;
    f0 = (ex - 1.0) * inv_x;
    f1 = (ex * (x - 1.0) + 1.0) * inv_x * inv_x;
  }
  I0 = ea * L * f0;
  I1 = ea * L * L * f1;
}

/// Exact moments of the incident-wave exponential e^{K zeta + i s K xi} over every panel, s = +1 and -1:
/// used for the diffraction normal velocity, the Froude-Krylov force and the Kochin functions.
struct PanelMoments {
  cd I0[2], I1[2];  ///< index 0: s = +1 (e^{+iK xi}), index 1: s = -1
};

/// @param[in] panels  the panels.
/// @param[in] K       wave number.
/// @return the moments of every panel.
std::vector<PanelMoments> panel_moments(const std::vector<Panel>& panels, double K) {
  std::vector<PanelMoments> m(panels.size());
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const Panel& p = panels[i];
    const Vector2d t = (p.end - p.start) / p.length;
    for (int k = 0; k < 2; ++k) {
      const double s = k == 0 ? 1.0 : -1.0;
      exp_moments(cd(K * p.start.y(), s * K * p.start.x()), cd(K * t.y(), s * K * t.x()), p.length, m[i].I0[k],
                  m[i].I1[k]);
    }
  }
  return m;
}

/// Index into PanelMoments for wave direction s = +1 / -1.
inline int moment_index(double s) { return s > 0.0 ? 0 : 1; }

/// Solves G X = Y for Hermitian positive definite G by an unblocked Cholesky factorisation G = L L^H
/// (Golub & Van Loan, Alg. 4.2.1), in place. For the small dense normal matrices here (N <= a few hundred)
/// this is about twice as fast as Eigen's blocked complex LLT at -O2 without AVX; real arithmetic is written
/// out on the interleaved (re, im) storage.
/// @param[in,out] G  N x N, lower triangle used; overwritten by L (lower triangle).
/// @param[in,out] X  N x r right-hand sides on input, solution on output.
/// @throws std::runtime_error if G is not numerically positive definite.
void cholesky_solve_in_place(Eigen::MatrixXcd& G, Eigen::MatrixXcd& X) {
  const int n = static_cast<int>(G.rows());
  // Row-major copy of the lower triangle so that the inner products run over contiguous memory.
  std::vector<double> L(2 * static_cast<std::size_t>(n) * n, 0.0);
  auto at = [&](int i, int k) -> double* { return &L[2 * (static_cast<std::size_t>(i) * n + k)]; };
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k <= i; ++k) {
      at(i, k)[0] = G(i, k).real();
      at(i, k)[1] = G(i, k).imag();
    }
  }
  std::vector<double> inv_diag(n);
  for (int j = 0; j < n; ++j) {
    const double* lj = at(j, 0);
    double d = lj[2 * j];
    for (int k = 0; k < j; ++k) d -= lj[2 * k] * lj[2 * k] + lj[2 * k + 1] * lj[2 * k + 1];
    if (!(d > 0.0)) throw std::runtime_error("section_bem: normal matrix not positive definite");
    const double ljj = std::sqrt(d);
    inv_diag[j] = 1.0 / ljj;
    at(j, j)[0] = ljj;
    at(j, j)[1] = 0.0;
    for (int i = j + 1; i < n; ++i) {
      double* li = at(i, 0);
      double sr = li[2 * j], si = li[2 * j + 1];
      for (int k = 0; k < j; ++k) {  // s -= L_ik conj(L_jk)
        const double ar = li[2 * k], ai = li[2 * k + 1], br = lj[2 * k], bi = lj[2 * k + 1];
        sr -= ar * br + ai * bi;
        si -= ai * br - ar * bi;
      }
      li[2 * j] = sr * inv_diag[j];
      li[2 * j + 1] = si * inv_diag[j];
    }
  }
  for (int c = 0; c < X.cols(); ++c) {
    cd* x = X.col(c).data();
    for (int i = 0; i < n; ++i) {  // L y = x
      const double* li = at(i, 0);
      double sr = x[i].real(), si = x[i].imag();
      for (int k = 0; k < i; ++k) {
        sr -= li[2 * k] * x[k].real() - li[2 * k + 1] * x[k].imag();
        si -= li[2 * k] * x[k].imag() + li[2 * k + 1] * x[k].real();
      }
      x[i] = cd(sr * inv_diag[i], si * inv_diag[i]);
    }
    for (int i = n - 1; i >= 0; --i) {  // L^H x = y
      double sr = x[i].real(), si = x[i].imag();
      for (int k = i + 1; k < n; ++k) {  // s -= conj(L_ki) x_k
        const double* lk = at(k, i);
        sr -= lk[0] * x[k].real() + lk[1] * x[k].imag();
        si -= lk[0] * x[k].imag() - lk[1] * x[k].real();
      }
      x[i] = cd(sr * inv_diag[i], si * inv_diag[i]);
    }
  }
}

/// Number of right-hand sides: 3 radiation modes, then diffraction towards +y and towards -y.
constexpr int kRad = 3;

/// Everything computed at one frequency, internal e^{-i omega t} convention.
struct InternalSolution {
  Discretisation disc;
  double K = 0.0;
  Eigen::MatrixXd normal_velocity;  ///< N x 3, n_j at midpoints
  Eigen::MatrixXcd phi;             ///< N x (3 + number of diffraction problems)
  std::vector<PanelMoments> moments;  ///< exact panel integrals of e^{K zeta +/- i K xi}
  std::vector<int> directions;      ///< direction of each diffraction column
};

/// Assembles the influence matrices and solves all problems at once.
/// Rows: N body collocation points (c = pi) then the lid points (c = 0); columns: panels.
/// A_ij = c_i delta_ij + int_j dG/dn_q ds,  B = S V with S_ij = int_j G ds (both in closed form).
/// With lid rows the (N+M) x N system is solved in the least-squares sense through the normal equations
/// A^H A phi = A^H B (Cholesky; A is well conditioned once the lid rows are in, as in Kashiwagi's code;
/// checked against ColPivHouseholderQR at an irregular frequency in the tests), without them by LU.
/// @param[in] g           geometry.
/// @param[in] omega       frequency.
/// @param[in] opt         options.
/// @param[in] directions  diffraction problems to add (+1 / -1), possibly none.
/// @return the internal solution.
InternalSolution solve_internal(const SectionGeometry& g, double omega, const BemOptions& opt,
                                const std::vector<int>& directions) {
  validate_section(g);
  if (!std::isfinite(omega) || omega <= 0.0) {
    throw std::invalid_argument("section_bem: omega must be finite and > 0, got " + std::to_string(omega));
  }
  if (!std::isfinite(opt.g_m_s2) || opt.g_m_s2 <= 0.0 || !std::isfinite(opt.rho_kg_m3) || opt.rho_kg_m3 <= 0.0) {
    throw std::invalid_argument("section_bem: rho and g must be finite and > 0");
  }
  for (int dir : directions) {
    if (dir != 1 && dir != -1) throw std::invalid_argument("section_bem: direction must be +1 or -1");
  }
  InternalSolution sol;
  sol.K = omega * omega / opt.g_m_s2;
  const double K = sol.K;
  sol.disc = discretise(g, K, opt);
  sol.directions = directions;
  const Discretisation& d = sol.disc;
  const int N = static_cast<int>(d.panels.size());
  const int M = static_cast<int>(d.lid.size());
  const int nrhs = kRad + static_cast<int>(directions.size());

  // Normal velocities: radiation n_j at midpoints (exact panel averages: n is constant on a panel and n_4 is
  // linear); diffraction -d(phi_0)/dn averaged exactly over each panel, with phi_0 = -i (g/omega)
  // e^{Kz + i s K y} (theory-notes §2.5), so d(phi_0)/dn = K (n_z + i s n_y) phi_0.
  sol.moments = panel_moments(d.panels, K);
  sol.normal_velocity.resize(N, 3);
  Eigen::MatrixXcd Vn(N, nrhs);
  for (int j = 0; j < N; ++j) {
    const Panel& p = d.panels[j];
    sol.normal_velocity(j, 0) = p.normal.x();
    sol.normal_velocity(j, 1) = p.normal.y();
    sol.normal_velocity(j, 2) = roll_normal(p.midpoint, p.normal, opt.roll_axis_m);
    for (int c = 0; c < kRad; ++c) Vn(j, c) = sol.normal_velocity(j, c);
    for (std::size_t k = 0; k < directions.size(); ++k) {
      const double s = directions[k];
      // Panel average of -d(phi_0)/dn (exact integral of the exponential over the straight panel).
      const cd phi0_mean = -kI * (opt.g_m_s2 / omega) * sol.moments[j].I0[moment_index(s)] / p.length;
      Vn(j, kRad + static_cast<int>(k)) = -K * cd(p.normal.y(), s * p.normal.x()) * phi0_mean;
    }
  }

  // Influence coefficients, one field point (row) at a time; E1 is evaluated once per (row, node).
  Eigen::MatrixXcd A(N + M, N);
  Eigen::MatrixXcd S(N + M, N);
  std::vector<PolylineGreenIntegrator> integ;
  integ.reserve(d.nodes.size());
  for (std::size_t pc = 0; pc < d.nodes.size(); ++pc) integ.emplace_back(K, d.nodes[pc], d.normals[pc]);
  std::vector<PanelIntegral> row(N);
  for (int i = 0; i < N + M; ++i) {
    const Vector2d p = i < N ? d.panels[i].midpoint : d.lid[i - N];
    for (std::size_t pc = 0; pc < d.nodes.size(); ++pc) {
      const int j0 = d.first_panel[pc];
      const int self = (i < N && i >= j0 && i < j0 + integ[pc].number_of_panels()) ? i - j0 : -1;
      integ[pc].integrate(p, self, row.data() + j0);
    }
    for (int j = 0; j < N; ++j) {
      A(i, j) = row[j].dg_dn;
      S(i, j) = row[j].g;
    }
    if (i < N) A(i, i) += kPi;
  }
  const Eigen::MatrixXcd B = S * Vn;

  if (M > 0 && opt.least_squares_by_qr) {
    sol.phi = A.colPivHouseholderQr().solve(B);
  } else if (M > 0) {
    Eigen::MatrixXcd AhA(N, N);
    AhA.setZero();
    AhA.selfadjointView<Eigen::Lower>().rankUpdate(A.adjoint());
    sol.phi = A.adjoint() * B;
    cholesky_solve_in_place(AhA, sol.phi);
  } else {
    sol.phi = A.partialPivLu().solve(B);
  }
  return sol;
}

/// Radiation post-processing in the internal convention, then conjugation to the API convention.
/// T_kj = -int phi_j n_k ds, a_kj = rho Re T_kj, b_kj = rho omega Im T_kj (theory-notes §2.5);
/// H_j^{+/-} = int (n_j - phi_j d/dn) e^{K zeta -/+ i K y} ds (theory-notes §2.5), with the exact panel
/// integral of the exponential and n_j, phi_j constant per panel.
/// @param[in] sol    internal solution.
/// @param[in] omega  frequency.
/// @param[in] opt    options.
/// @return the API radiation solution.
RadiationSolution radiation_result(const InternalSolution& sol, double omega, const BemOptions& opt) {
  const Discretisation& d = sol.disc;
  const int N = static_cast<int>(d.panels.size());
  const double K = sol.K;
  RadiationSolution r;
  r.omega_rad_s = omega;
  r.wave_number_1_m = K;
  r.panels = d.panels;
  r.interior_points = d.lid;
  r.normal_velocity = sol.normal_velocity;
  r.potential = sol.phi.leftCols(kRad).conjugate();
  Eigen::Matrix3cd T = Eigen::Matrix3cd::Zero();
  Eigen::Vector3cd Hp = Eigen::Vector3cd::Zero(), Hm = Eigen::Vector3cd::Zero();
  for (int i = 0; i < N; ++i) {
    const Panel& p = d.panels[i];
    for (int k = 0; k < 3; ++k) {
      for (int j = 0; j < 3; ++j) T(k, j) -= sol.phi(i, j) * sol.normal_velocity(i, k) * p.length;
    }
    for (int sgn = -1; sgn <= 1; sgn += 2) {  // sgn = -1: H^+ (e^{-iKy}), +1: H^- (e^{+iKy})
      const cd I0 = sol.moments[i].I0[moment_index(sgn)];
      const cd dn = K * cd(p.normal.y(), sgn * p.normal.x());  // d/dn e^{K zeta + i sgn K xi} / e^{...}
      for (int j = 0; j < 3; ++j) {
        const cd h = (sol.normal_velocity(i, j) - sol.phi(i, j) * dn) * I0;
        (sgn < 0 ? Hp : Hm)(j) += h;
      }
    }
  }
  r.added_mass = opt.rho_kg_m3 * T.real();
  r.damping = opt.rho_kg_m3 * omega * T.imag();
  r.kochin_plus = Hp.conjugate();
  r.kochin_minus = Hm.conjugate();
  r.wave_amplitude_plus = K * Hp.cwiseAbs();
  r.wave_amplitude_minus = K * Hm.cwiseAbs();
  return r;
}

/// Excitation for diffraction column `col` (internal), conjugated to the API convention.
/// X_k = -i omega rho int (phi_0 + phi_7) n_k ds (theory-notes §2.5): Froude-Krylov with phi_0 integrated
/// exactly over each panel (n_4 is linear along a panel: n_4(s) = n_4(start) - s), diffraction with the
/// panel-constant phi_7.
/// @param[in] sol    internal solution.
/// @param[in] col    column of sol.phi.
/// @param[in] dir    wave direction of that column.
/// @param[in] omega  frequency.
/// @param[in] opt    options.
/// @return the excitation.
SectionExcitation excitation_result(const InternalSolution& sol, int col, int dir, double omega,
                                    const BemOptions& opt) {
  const Discretisation& d = sol.disc;
  const int N = static_cast<int>(d.panels.size());
  const cd pref = -kI * omega * opt.rho_kg_m3;
  const cd phi0_amp = -kI * (opt.g_m_s2 / omega);
  Eigen::Vector3cd fk = Eigen::Vector3cd::Zero(), dif = Eigen::Vector3cd::Zero();
  for (int i = 0; i < N; ++i) {
    const Panel& p = d.panels[i];
    const cd I0 = sol.moments[i].I0[moment_index(dir)], I1 = sol.moments[i].I1[moment_index(dir)];
    const double n4a = roll_normal(p.start, p.normal, opt.roll_axis_m);
    fk(0) += phi0_amp * p.normal.x() * I0;
    fk(1) += phi0_amp * p.normal.y() * I0;
    fk(2) += phi0_amp * (n4a * I0 - I1);
    for (int k = 0; k < 3; ++k) dif(k) += sol.phi(i, col) * sol.normal_velocity(i, k) * p.length;
  }
  SectionExcitation e;
  e.froude_krylov = (pref * fk).conjugate();
  e.diffraction = (pref * dif).conjugate();
  e.total = e.froude_krylov + e.diffraction;
  return e;
}

}  // namespace

void validate_section(const SectionGeometry& g) {
  if (g.pieces.empty()) fail("the section has no wetted pieces");
  for (std::size_t pc = 0; pc < g.pieces.size(); ++pc) {
    const auto& P = g.pieces[pc].points;
    if (P.size() < 4) {
      fail("piece " + std::to_string(pc) + " has " + std::to_string(P.size()) + " points; at least 4 are needed");
    }
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (!std::isfinite(P[i].x()) || !std::isfinite(P[i].y())) {
        fail("piece " + std::to_string(pc) + ", point " + std::to_string(i) + ": non-finite coordinate " + pt(P[i]));
      }
    }
  }
  double ymin = 1e300, ymax = -1e300, zmin = 1e300, zmax = -1e300;
  for (const auto& piece : g.pieces) {
    for (const auto& p : piece.points) {
      ymin = std::min(ymin, p.x());
      ymax = std::max(ymax, p.x());
      zmin = std::min(zmin, p.y());
      zmax = std::max(zmax, p.y());
    }
  }
  const double size = std::max(ymax - ymin, zmax - zmin);
  if (!(size > 0.0)) fail("all points coincide");
  const double tol = 1e-9 * size;
  for (std::size_t pc = 0; pc < g.pieces.size(); ++pc) {
    const auto& P = g.pieces[pc].points;
    const std::string where = "piece " + std::to_string(pc);
    for (std::size_t i : {std::size_t(0), P.size() - 1}) {
      if (std::abs(P[i].y()) > tol) {
        fail(where + ", point " + std::to_string(i) + (i == 0 ? " (first, starboard waterline)" : " (last, port waterline)") +
             " is " + pt(P[i]) + ": it must lie on the waterline z = 0 (tolerance " + std::to_string(tol) + " m)");
      }
    }
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (P[i].y() > tol) {
        fail(where + ", point " + std::to_string(i) + " is " + pt(P[i]) + ": above the waterline; z must be <= 0");
      }
    }
    for (std::size_t i = 0; i + 1 < P.size(); ++i) {
      if ((P[i + 1] - P[i]).norm() <= tol) {
        fail(where + ", points " + std::to_string(i) + " and " + std::to_string(i + 1) + " coincide at " + pt(P[i]) +
             ": consecutive points must be distinct");
      }
    }
    // Self-intersection of the closed polygon (contour + waterline lid): non-adjacent segments must not meet,
    // adjacent ones must not fold back onto each other.
    const std::size_t ns = P.size();  // number of closed segments
    for (std::size_t i = 0; i < ns; ++i) {
      const auto [a, b] = closed_segment(P, i);
      const auto [c, dd] = closed_segment(P, (i + 1) % ns);
      const Vector2d u = b - a, v = dd - c;
      if (std::abs(u.x() * v.y() - u.y() * v.x()) <= 1e-12 * u.norm() * v.norm() && u.dot(v) < 0.0) {
        fail(where + ": the contour folds back on itself at point " + std::to_string((i + 1) % ns) + " " + pt(b));
      }
      for (std::size_t j = i + 2; j < ns; ++j) {
        if (i == 0 && j == ns - 1) continue;  // adjacent through the closing lid
        const auto [e, f] = closed_segment(P, j);
        if (segments_intersect(a, b, e, f, tol)) {
          const bool lid = (j == ns - 1);
          fail(where + ": self-intersecting contour: segment " + std::to_string(i) + " " + pt(a) + "-" + pt(b) +
               (lid ? " touches or crosses the waterline z = 0 between the waterline points (split the contour "
                      "into separate pieces)"
                    : " meets segment " + std::to_string(j) + " " + pt(e) + "-" + pt(f)));
        }
      }
    }
    // Orientation (checked after self-intersection, so the polygon is simple): contour + lid must be
    // counter-clockwise in (y, z) (starboard, down round the keel, up to port, back along the waterline),
    // so that right-of-travel normals point into the fluid.
    double area2 = 0.0;
    for (std::size_t i = 0; i < P.size(); ++i) {
      const auto [a, b] = closed_segment(P, i);
      area2 += a.x() * b.y() - b.x() * a.y();
    }
    if (area2 <= 0.0) {
      fail(where + ": the contour runs from port to starboard (or encloses no area); points must be ordered "
                   "from the starboard waterline point (smaller y) round the keel to the port waterline point");
    }
  }
  for (std::size_t p1 = 0; p1 < g.pieces.size(); ++p1) {
    for (std::size_t p2 = p1 + 1; p2 < g.pieces.size(); ++p2) {
      const auto& P = g.pieces[p1].points;
      const auto& Q = g.pieces[p2].points;
      for (std::size_t i = 0; i < P.size(); ++i) {
        for (std::size_t j = 0; j < Q.size(); ++j) {
          const auto [a, b] = closed_segment(P, i);
          const auto [c, dd] = closed_segment(Q, j);
          if (segments_intersect(a, b, c, dd, tol)) {
            fail("pieces " + std::to_string(p1) + " and " + std::to_string(p2) + " intersect or touch (segment " +
                 std::to_string(i) + " of piece " + std::to_string(p1) + " and segment " + std::to_string(j) +
                 " of piece " + std::to_string(p2) + ")");
          }
        }
      }
    }
  }
}

RadiationSolution solve_radiation(const SectionGeometry& g, double omega_rad_s, const BemOptions& opt) {
  const InternalSolution sol = solve_internal(g, omega_rad_s, opt, {});
  return radiation_result(sol, omega_rad_s, opt);
}

SectionExcitation solve_beam_diffraction(const SectionGeometry& g, double omega_rad_s, int direction,
                                         const BemOptions& opt) {
  const InternalSolution sol = solve_internal(g, omega_rad_s, opt, {direction});
  return excitation_result(sol, kRad, direction, omega_rad_s, opt);
}

SectionHydrodynamics solve_section(const SectionGeometry& g, double omega_rad_s, const BemOptions& opt) {
  const InternalSolution sol = solve_internal(g, omega_rad_s, opt, {1, -1});
  SectionHydrodynamics h;
  h.radiation = radiation_result(sol, omega_rad_s, opt);
  h.excitation_plus = excitation_result(sol, kRad, 1, omega_rad_s, opt);
  h.excitation_minus = excitation_result(sol, kRad + 1, -1, omega_rad_s, opt);
  return h;
}

}  // namespace driftstrip
