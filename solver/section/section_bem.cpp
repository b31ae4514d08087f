// SPDX-License-Identifier: GPL-3.0-or-later
// Close-fit 2D section panel method; see section_bem.h for the formulation and the conventions.
#include "solver/section/section_bem.h"

#include "solver/section/green2d.h"
#include "solver/section/green_function.h"
#include "geometry/segment_sweep.h"
#include "solver/section/detail/exp_moments.h"
#include "solver/section/detail/panel_rows.h"
#include "solver/section/detail/dense_kernels.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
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

/// True if two non-adjacent segments of the closed polygon P (closed_segment) intersect or touch, by the
/// y-overlap sweep (geometry/segment_sweep.h); the caller then names the first pair by the full loop.
/// @param[in] P    polygon points (contour and its closing lid).
/// @param[in] tol  touching tolerance.
/// @return whether any such pair exists.
bool any_non_adjacent_intersection(const std::vector<Vector2d>& P, double tol) {
  const std::size_t ns = P.size();
  return any_segment_pair(P, ns, tol, [&](std::size_t a, std::size_t b) {
    if (b == a + 1 || (a == 0 && b == ns - 1)) return false;  // adjacent (the fold-back test handles those)
    const auto [p0, p1] = closed_segment(P, a);
    const auto [q0, q1] = closed_segment(P, b);
    return segments_intersect(p0, p1, q0, q1, tol);
  });
}

// ------------------------------------------------------------------------------------------------------
// Discretisation

/// Panels of all pieces plus, per piece, the node and normal arrays the Green integrator takes.
/// Frequency-independent; the interior waterline points (whose number may depend on K) come from lid_points.
struct Discretisation {
  std::vector<Panel> panels;                   ///< all pieces, in order
  std::vector<std::vector<Vector2d>> nodes;    ///< per piece (waterline ends snapped to z = 0)
  std::vector<std::vector<Vector2d>> normals;  ///< per piece, per panel
  std::vector<int> first_panel;                ///< per piece, index of its first panel in `panels`
  std::vector<double> wl_start, wl_beam;       ///< per piece, waterline [y_s, y_s + beam]
  std::vector<bool> closed;                    ///< per piece, fully submerged closed contour
};

}  // namespace

std::vector<Panel> piece_panels(const SectionContour& piece, std::vector<Vector2d>* nodes) {
  std::vector<Vector2d> P = piece.points;
  if (piece.submerged) {
    P.push_back(P.front());  // the closing panel: the node polyline ends where it starts
  } else {
    P.front().y() = 0.0;  // validated to be within 1e-9 size of z = 0: make it exact
    P.back().y() = 0.0;
  }
  std::vector<Panel> panels;
  for (std::size_t i = 0; i + 1 < P.size(); ++i) {
    Panel p;
    p.start = P[i];
    p.end = P[i + 1];
    p.midpoint = 0.5 * (P[i] + P[i + 1]);
    const Vector2d t = P[i + 1] - P[i];
    p.length = t.norm();
    p.normal = Vector2d(t.y(), -t.x()) / p.length;  // right of travel: out of the body for starboard->port
    panels.push_back(p);
  }
  if (nodes) *nodes = std::move(P);
  return panels;
}

namespace {

/// Frank's straight panels of every piece (piece_panels) with the per-piece data the Green function and the interior
/// points need. @param[in] g validated geometry @return the discretisation
Discretisation discretise(const SectionGeometry& g) {
  Discretisation d;
  for (const SectionContour& piece : g.pieces) {
    std::vector<Vector2d> P;
    const std::vector<Panel> panels = piece_panels(piece, &P);
    d.first_panel.push_back(static_cast<int>(d.panels.size()));
    std::vector<Vector2d> normals;
    for (const Panel& p : panels) {
      normals.push_back(p.normal);
      d.panels.push_back(p);
    }
    const double ys = std::min(P.front().x(), P.back().x()), ye = std::max(P.front().x(), P.back().x());
    d.wl_start.push_back(ys);
    d.wl_beam.push_back(piece.submerged ? 0.0 : ye - ys);
    d.closed.push_back(piece.submerged);
    d.nodes.push_back(P);
    d.normals.push_back(normals);
  }
  return d;
}

/// Number of interior waterline points of piece pc at wave number K (0 if the removal is off).
/// @param[in] d    discretisation.
/// @param[in] pc   piece index.
/// @param[in] K    wave number (for the automatic count).
/// @param[in] opt  options (removal switch, point count).
/// @return M.
int lid_count(const Discretisation& d, std::size_t pc, double K, const BemOptions& opt) {
  if (!opt.remove_irregular_frequencies || d.closed[pc]) return 0;
  int M = opt.interior_points;
  if (M < 0) M = std::clamp(static_cast<int>(std::lround(4.0 * K * d.wl_beam[pc] / kPi)), 4, 20);
  return M;
}

/// Interior waterline points of piece pc: the midpoints of M equal parts of its waterline [y_s, y_e], so
/// that none coincides with a waterline end (where the body panel meets z = 0) and they are symmetric for a
/// symmetric section.
/// @param[in] d   discretisation.
/// @param[in] pc  piece index.
/// @param[in] M   number of points.
/// @return the points.
std::vector<Vector2d> lid_points(const Discretisation& d, std::size_t pc, int M) {
  std::vector<Vector2d> lid;
  const double ys = d.wl_start[pc], beam = d.wl_beam[pc];
  for (int i = 0; i < M; ++i) lid.emplace_back(ys + (i + 0.5) * beam / M, 0.0);
  return lid;
}


/// Exact moments of the incident-wave exponential e^{K zeta + i s K xi} over every panel, s = +1 and -1:
/// used for the diffraction normal velocity, the Froude-Krylov force and the Kochin functions.
struct PanelMoments {
  cd I0[2], I1[2];  ///< index 0: s = +1 (e^{+iK xi}), index 1: s = -1
};

/// @param[in] panels  the panels.
/// @param[in] K       wave number.
/// @param[in] isa     resolved instruction set (detail::complex_exp).
/// @return the moments of every panel.
std::vector<PanelMoments> panel_moments(const std::vector<Panel>& panels, double K, KernelIsa isa) {
  const std::size_t n = panels.size();
  // e^{K zeta + i K xi} at both ends of every panel in one detail::complex_exp call
  std::vector<double> buf(8 * n);
  double *a = buf.data(), *b = a + 2 * n, *re = b + 2 * n, *im = re + 2 * n;
  for (std::size_t i = 0; i < n; ++i) {
    a[i] = K * panels[i].start.y();
    b[i] = K * panels[i].start.x();
    a[n + i] = K * panels[i].end.y();
    b[n + i] = K * panels[i].end.x();
  }
  detail::complex_exp(static_cast<int>(2 * n), a, b, re, im, isa);
  std::vector<PanelMoments> m(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Panel& p = panels[i];
    const Vector2d d = p.end - p.start;
    detail::exp_moments_from_ends(cd(re[i], im[i]), cd(re[n + i], im[n + i]), cd(K * d.y(), K * d.x()), p.length, m[i].I0[0],
                                  m[i].I1[0]);
    // s = -1: the exponent is the conjugate, and so are its moments (L is real)
    m[i].I0[1] = std::conj(m[i].I0[0]);
    m[i].I1[1] = std::conj(m[i].I1[0]);
  }
  return m;
}

/// Index into PanelMoments for wave direction s = +1 / -1.
inline int moment_index(double s) { return s > 0.0 ? 0 : 1; }

using detail::SplitCols;
using detail::SplitRows;

/// Number of right-hand sides: 3 radiation modes, then diffraction towards +y and towards -y.
constexpr int kRad = 3;

/// The least-squares solution X of A X = B (A m x n, m >= n, full column rank) by the normal equations
/// A^H A X = A^H B and Cholesky (A is well conditioned once the lid rows are in, as in Kashiwagi's code).
SplitCols least_squares_by_normal_equations(const SplitRows& A, const SplitCols& B, KernelIsa isa) {
  const int n = A.cols;
  std::vector<double> Gr, Gi, inv_diag(static_cast<std::size_t>(n));
  detail::normal_matrix(A, Gr, Gi, isa);
  SplitCols X;
  detail::adjoint_times(A, B, X, isa);
  detail::cholesky_in_place(n, Gr.data(), Gi.data(), inv_diag.data(), isa);
  detail::cholesky_solve(n, Gr.data(), Gi.data(), inv_diag.data(), X, isa);
  return X;
}

/// Everything computed at one frequency, internal e^{-i omega t} convention.
struct InternalSolution {
  const Discretisation* disc = nullptr;
  std::vector<Vector2d> lid;  ///< interior waterline points used
  double K = 0.0;
  Eigen::MatrixXd normal_velocity;    ///< N x 3, n_j at midpoints
  Eigen::MatrixXcd phi;               ///< N x (3 + number of diffraction problems)
  std::vector<PanelMoments> moments;  ///< exact panel integrals of e^{K zeta +/- i K xi}
  std::vector<int> directions;        ///< direction of each diffraction column
};

}  // namespace

// ------------------------------------------------------------------------------------------------------
// SectionSolver: geometry-only (frequency-independent) data cached per section

struct SectionSolver::Impl {
  BemOptions opt;
  Discretisation disc;
  std::unique_ptr<GreenFunction> green;                 ///< the kernel seam (green_function.h)
  std::unique_ptr<GreenFunction::Rows> body;            ///< panel midpoints (self panels set)
  /// Mirror symmetry (BemOptions::use_symmetry): the rows of the starboard half's midpoints, and per lid count M
  /// those of the first ceil(M / 2) lid points; null when the section is not symmetric.
  std::unique_ptr<GreenFunction::Rows> half_body;
  std::map<int, std::unique_ptr<GreenFunction::Rows>> half_lid;
  std::map<std::pair<std::size_t, int>, std::unique_ptr<GreenFunction::Rows>> lid;  ///< (piece, M) -> lid rows
  detail::SplitRows scratch_A, scratch_S;               ///< influence matrices of the last solve (reused storage)

  /// @return the cached lid rows of piece pc with M points (computed on first use).
  const GreenFunction::Rows& lid_rows(std::size_t pc, int M) {
    const auto key = std::make_pair(pc, M);
    auto it = lid.find(key);
    if (it == lid.end()) it = lid.emplace(key, green->rows(lid_points(disc, pc, M), std::vector<int>(M, -1))).first;
    return *it->second;
  }

  InternalSolution solve(double omega, const std::vector<int>& directions);
  /// The even / odd solve of a mirror-symmetric section into sol.phi (solve's normal-equation path).
  void solve_symmetric(InternalSolution& sol, const SplitCols& Vn, int nrhs, int M);
};

/// Assembles the influence matrices and solves all problems at once.
/// Rows: N body collocation points (c = pi) then the lid points (c = 0); columns: panels.
/// A_ij = c_i delta_ij + int_j dG/dn_q ds,  B = S V with S_ij = int_j G ds (both in closed form).
/// With lid rows the (N+M) x N system is solved in the least-squares sense through the normal equations
/// A^H A phi = A^H B (Cholesky; A is well conditioned once the lid rows are in, as in Kashiwagi's code;
/// checked against ColPivHouseholderQR at an irregular frequency in the tests), without them by LU.
/// @param[in] omega       frequency.
/// @param[in] directions  diffraction problems to add (+1 / -1), possibly none.
/// @return the internal solution.
InternalSolution SectionSolver::Impl::solve(double omega, const std::vector<int>& directions) {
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
  sol.K = wave_number(omega, opt);
  const double K = sol.K;
  sol.disc = &disc;
  sol.directions = directions;
  const Discretisation& d = disc;
  std::vector<const GreenFunction::Rows*> lid_blocks;
  for (std::size_t pc = 0; pc < d.nodes.size(); ++pc) {
    const int Mp = lid_count(d, pc, K, opt);
    if (Mp > 0) {
      lid_blocks.push_back(&lid_rows(pc, Mp));
      sol.lid.insert(sol.lid.end(), lid_blocks.back()->points.begin(), lid_blocks.back()->points.end());
    }
  }
  const int N = static_cast<int>(d.panels.size());
  const int M = static_cast<int>(sol.lid.size());
  const int nrhs = kRad + static_cast<int>(directions.size());

  // Normal velocities: radiation n_j at midpoints (exact panel averages: n is constant on a panel and n_4 is
  // linear); diffraction -d(phi_0)/dn averaged exactly over each panel, with phi_0 = -i (g/omega)
  // e^{Kz + i s K y} (docs/theory.md §2), so d(phi_0)/dn = K (n_z + i s n_y) phi_0.
  const KernelIsa isa = green->isa();
  sol.moments = panel_moments(d.panels, K, isa);
  sol.normal_velocity.resize(N, 3);
  SplitCols Vn;
  Vn.resize(N, nrhs);
  for (int j = 0; j < N; ++j) {
    const Panel& p = d.panels[j];
    sol.normal_velocity(j, 0) = p.normal.x();
    sol.normal_velocity(j, 1) = p.normal.y();
    sol.normal_velocity(j, 2) = roll_normal(p.midpoint, p.normal, opt.roll_axis_m);
    for (int c = 0; c < kRad; ++c) Vn.col_re(c)[j] = sol.normal_velocity(j, c);
    for (std::size_t k = 0; k < directions.size(); ++k) {
      const double s = directions[k];
      // Panel average of -d(phi_0)/dn (exact integral of the exponential over the straight panel).
      const cd phi0_mean = -kI * (opt.g_m_s2 / omega) * sol.moments[j].I0[moment_index(s)] / p.length;
      const cd v = -K * cd(p.normal.y(), s * p.normal.x()) * phi0_mean;
      Vn.col_re(kRad + static_cast<int>(k))[j] = v.real();
      Vn.col_im(kRad + static_cast<int>(k))[j] = v.imag();
    }
  }

  if (half_body && M > 0 && !opt.least_squares_by_qr && d.nodes.size() == 1) {
    sol.phi.resize(N, nrhs);
    solve_symmetric(sol, Vn, nrhs, M);
    return sol;
  }
  if (!body) {  // a symmetric section solved in full (no lid points, or by QR): its rows on first use
    std::vector<Vector2d> mid;
    std::vector<int> self;
    for (std::size_t j = 0; j < d.panels.size(); ++j) mid.push_back(d.panels[j].midpoint), self.push_back(static_cast<int>(j));
    body = green->rows(std::move(mid), self);
  }
  // Influence coefficients: the cached frequency-independent stage plus the wave stage of the Green function,
  // one field point (row) at a time (for the deep-water kernel E1 is evaluated once per (row, node)).
  green->set_wave_number(K);
  // Every entry is written below (each row, every piece's panels): the solver's scratch is reused.
  SplitRows& A = scratch_A;
  SplitRows& S = scratch_S;
  A.reshape_for_overwrite(N + M, N);
  S.reshape_for_overwrite(N + M, N);
  green->wave_rows(*body, 0, A, S);
  int row0 = N;
  for (const GreenFunction::Rows* b : lid_blocks) {
    green->wave_rows(*b, row0, A, S);
    row0 += static_cast<int>(b->points.size());
  }
  for (int i = 0; i < N; ++i) A.row_re(i)[i] += kPi;
  SplitCols B;
  detail::times(S, Vn, kRad, B, isa);

  sol.phi.resize(N, nrhs);
  if (M > 0 && !opt.least_squares_by_qr) {
    const SplitCols X = least_squares_by_normal_equations(A, B, isa);
    for (int c = 0; c < nrhs; ++c) {
      for (int j = 0; j < N; ++j) sol.phi(j, c) = cd(X.col_re(c)[j], X.col_im(c)[j]);
    }
  } else {
    Eigen::MatrixXcd Be(N + M, nrhs);
    for (int c = 0; c < nrhs; ++c) {
      for (int i = 0; i < N + M; ++i) Be(i, c) = cd(B.col_re(c)[i], B.col_im(c)[i]);
    }
    const Eigen::MatrixXcd Ae = A.to_eigen();
    if (M > 0) {
      sol.phi = Ae.colPivHouseholderQr().solve(Be);
    } else {
      sol.phi = Ae.partialPivLu().solve(Be);
    }
  }
  return sol;
}

void coefficients_from_potentials(const RadiationSolution& r, double rho, Eigen::Matrix3d& a, Eigen::Matrix3d& b) {
  Eigen::Matrix3cd T = Eigen::Matrix3cd::Zero();
  for (std::size_t p = 0; p < r.panels.size(); ++p)
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j)
        T(k, j) -= r.potential(static_cast<Eigen::Index>(p), j) * r.normal_velocity(static_cast<Eigen::Index>(p), k) * r.panels[p].length;
  a = rho * T.real();
  b = -rho * r.omega_rad_s * T.imag();
}

namespace {

/// Radiation post-processing in the internal convention, then conjugation to the API convention.
/// T_kj = -int phi_j n_k ds, a_kj = rho Re T_kj, b_kj = rho omega Im T_kj (docs/theory.md §2);
/// H_j^{+/-} = int (n_j - phi_j d/dn) e^{K zeta -/+ i K y} ds (docs/theory.md §2), with the exact panel
/// integral of the exponential and n_j, phi_j constant per panel.
/// @param[in] sol    internal solution.
/// @param[in] omega  frequency.
/// @param[in] opt    options.
/// @return the API radiation solution.
RadiationSolution radiation_result(const InternalSolution& sol, double omega, const BemOptions& opt) {
  const Discretisation& d = *sol.disc;
  const int N = static_cast<int>(d.panels.size());
  const double K = sol.K;
  RadiationSolution r;
  r.omega_rad_s = omega;
  r.wave_number_1_m = K;
  r.panels = d.panels;
  r.interior_points = sol.lid;
  r.normal_velocity = sol.normal_velocity;
  r.potential = sol.phi.leftCols(kRad).conjugate();
  coefficients_from_potentials(r, opt.rho_kg_m3, r.added_mass, r.damping);
  Eigen::Vector3cd Hp = Eigen::Vector3cd::Zero(), Hm = Eigen::Vector3cd::Zero();
  for (int i = 0; i < N; ++i) {
    const Panel& p = d.panels[i];
    for (int sgn = -1; sgn <= 1; sgn += 2) {  // sgn = -1: H^+ (e^{-iKy}), +1: H^- (e^{+iKy})
      const cd I0 = sol.moments[i].I0[moment_index(sgn)];
      const cd dn = K * cd(p.normal.y(), sgn * p.normal.x());  // d/dn e^{K zeta + i sgn K xi} / e^{...}
      for (int j = 0; j < 3; ++j) {
        const cd h = (sol.normal_velocity(i, j) - sol.phi(i, j) * dn) * I0;
        (sgn < 0 ? Hp : Hm)(j) += h;
      }
    }
  }
  r.kochin_plus = Hp.conjugate();
  r.kochin_minus = Hm.conjugate();
  r.wave_amplitude_plus = K * Hp.cwiseAbs();
  r.wave_amplitude_minus = K * Hm.cwiseAbs();
  return r;
}

/// Excitation for diffraction column `col` (internal), conjugated to the API convention.
/// X_k = -i omega rho int (phi_0 + phi_7) n_k ds (docs/theory.md §2): Froude-Krylov with phi_0 integrated
/// exactly over each panel (n_4 is linear along a panel: n_4(s) = n_4(start) - s), diffraction with the
/// panel-constant phi_7.
/// @param[in] sol    internal solution.
/// @param[in] col    column of sol.phi.
/// @param[in] dir    wave direction of that column.
/// @param[in] omega  frequency.
/// @param[in] opt    options.
/// @return the excitation.
SectionExcitation excitation_result(const InternalSolution& sol, int col, int dir, double omega, const BemOptions& opt) {
  const Discretisation& d = *sol.disc;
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
  // Kochin functions of phi_7 as radiation_result's, with its body normal velocity -d(phi_0)/dn (the panel
  // averages of the right-hand side): H^{+/-} = int (V_n - phi_7 d/dn) e^{K zeta -/+ i K y} ds (internal)
  const double K = sol.K;
  cd hp = 0.0, hm = 0.0;
  for (int i = 0; i < N; ++i) {
    const Panel& p = d.panels[i];
    const cd phi0_mean = phi0_amp * sol.moments[i].I0[moment_index(dir)] / p.length;
    const cd vn = -K * cd(p.normal.y(), dir * p.normal.x()) * phi0_mean;
    for (int sgn = -1; sgn <= 1; sgn += 2) {
      const cd I0 = sol.moments[i].I0[moment_index(sgn)];
      const cd dn = K * cd(p.normal.y(), sgn * p.normal.x());
      (sgn < 0 ? hp : hm) += (vn - sol.phi(i, col) * dn) * I0;
    }
  }
  e.kochin_plus = std::conj(hp);
  e.kochin_minus = std::conj(hm);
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
    const bool closed = g.pieces[pc].submerged;
    for (std::size_t i : {std::size_t(0), P.size() - 1}) {
      if (closed) break;
      if (std::abs(P[i].y()) > tol) {
        fail(where + ", point " + std::to_string(i) + (i == 0 ? " (first, starboard waterline)" : " (last, port waterline)") +
             " is " + pt(P[i]) + ": it must lie on the waterline z = 0 (tolerance " + std::to_string(tol) + " m)");
      }
    }
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (P[i].y() > tol) {
        fail(where + ", point " + std::to_string(i) + " is " + pt(P[i]) + ": above the waterline; z must be <= 0");
      }
      if (closed && P[i].y() > -tol) {
        fail(where + ", point " + std::to_string(i) + " is " + pt(P[i]) +
             ": a submerged (closed) piece must lie below the waterline; a piece that reaches z = 0 is a waterline piece");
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
    const bool crossing = any_non_adjacent_intersection(P, tol);
    for (std::size_t i = 0; i < ns; ++i) {
      const auto [a, b] = closed_segment(P, i);
      const auto [c, dd] = closed_segment(P, (i + 1) % ns);
      const Vector2d u = b - a, v = dd - c;
      if (std::abs(u.x() * v.y() - u.y() * v.x()) <= 1e-12 * u.norm() * v.norm() && u.dot(v) < 0.0) {
        fail(where + ": the contour folds back on itself at point " + std::to_string((i + 1) % ns) + " " + pt(b));
      }
      for (std::size_t j = i + 2; crossing && j < ns; ++j) {  // only to name the first pair
        if (i == 0 && j == ns - 1) continue;  // adjacent through the closing lid
        const auto [e, f] = closed_segment(P, j);
        if (segments_intersect(a, b, e, f, tol)) {
          const bool lid = (j == ns - 1) && !closed;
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
    if (area2 <= 0.0 && closed) {
      fail(where + ": a submerged piece must run counter-clockwise in (y, z) (y to port to the right, z up)");
    }
    if (area2 <= 0.0) {
      fail(where +
           ": the contour runs from port to starboard (or encloses no area); points must be ordered "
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
                 std::to_string(i) + " of piece " + std::to_string(p1) + " and segment " + std::to_string(j) + " of piece " +
                 std::to_string(p2) + ")");
          }
        }
      }
    }
  }
}

void SectionSolver::Impl::solve_symmetric(InternalSolution& sol, const SplitCols& Vn, int nrhs, int M) {
  // Panel j's mirror is N - 1 - j, lid point i's is M - 1 - i. The influence of the mirror panel at a point equals
  // that of the panel at the point's mirror (G depends on |y - eta|), so on an even potential (phi_m(j) = phi_j) the
  // rows of the starboard half act through A(i, j) + A(i, m(j)) and on an odd one through A(i, j) - A(i, m(j)); the
  // mirrored rows repeat them. The least squares over the half rows has the full one's minimiser when the one lid row
  // on the centreline (M odd), which the full system holds once, weighs 1 / sqrt(2) in the even system; in the odd
  // system that row vanishes identically and is left out.
  const int N = static_cast<int>(disc.panels.size()), Nh = N / 2, Mh = (M + 1) / 2;
  const bool centre = M % 2 == 1;
  const KernelIsa isa = green->isa();
  const GreenFunction::Rows* lid_block = nullptr;
  {
    auto it = half_lid.find(M);
    if (it == half_lid.end()) {
      const std::vector<Vector2d> all = lid_points(disc, 0, M);
      it = half_lid.emplace(M, green->rows(std::vector<Vector2d>(all.begin(), all.begin() + Mh), std::vector<int>(Mh, -1))).first;
    }
    lid_block = it->second.get();
  }
  green->set_wave_number(sol.K);
  SplitRows& A = scratch_A;
  SplitRows& S = scratch_S;
  A.reshape_for_overwrite(Nh + Mh, N);
  S.reshape_for_overwrite(Nh + Mh, N);
  green->wave_rows(*half_body, 0, A, S);
  green->wave_rows(*lid_block, Nh, A, S);
  for (int i = 0; i < Nh; ++i) A.row_re(i)[i] += kPi;
  for (int parity = 0; parity < 2; ++parity) {  // 0: even, 1: odd
    const double sgn = parity == 0 ? 1.0 : -1.0;
    const int rows = Nh + Mh - (parity == 1 && centre ? 1 : 0);
    SplitRows Af, Sf;
    Af.reshape_for_overwrite(rows, Nh);
    Sf.reshape_for_overwrite(rows, Nh);
    for (int i = 0; i < rows; ++i) {
      const double w = parity == 0 && centre && i == Nh + Mh - 1 ? std::sqrt(0.5) : 1.0;
      for (int j = 0; j < Nh; ++j) {
        Af.row_re(i)[j] = w * (A.row_re(i)[j] + sgn * A.row_re(i)[N - 1 - j]);
        Af.row_im(i)[j] = w * (A.row_im(i)[j] + sgn * A.row_im(i)[N - 1 - j]);
        Sf.row_re(i)[j] = w * (S.row_re(i)[j] + sgn * S.row_re(i)[N - 1 - j]);
        Sf.row_im(i)[j] = w * (S.row_im(i)[j] + sgn * S.row_im(i)[N - 1 - j]);
      }
    }
    // the parity's part of every right-hand side on the starboard half: (V_j +/- V_m(j)) / 2
    SplitCols Vf;
    Vf.resize(Nh, nrhs);
    for (int c = 0; c < nrhs; ++c)
      for (int j = 0; j < Nh; ++j) {
        Vf.col_re(c)[j] = 0.5 * (Vn.col_re(c)[j] + sgn * Vn.col_re(c)[N - 1 - j]);
        Vf.col_im(c)[j] = 0.5 * (Vn.col_im(c)[j] + sgn * Vn.col_im(c)[N - 1 - j]);
      }
    SplitCols B;
    detail::times(Sf, Vf, kRad, B, isa);
    const SplitCols X = least_squares_by_normal_equations(Af, B, isa);
    for (int c = 0; c < nrhs; ++c)
      for (int j = 0; j < Nh; ++j) {
        const cd x(X.col_re(c)[j], X.col_im(c)[j]);
        if (parity == 0) {
          sol.phi(j, c) = x;
          sol.phi(N - 1 - j, c) = x;
        } else {
          sol.phi(j, c) += x;
          sol.phi(N - 1 - j, c) -= x;
        }
      }
  }
}

SectionSolver::SectionSolver(const SectionGeometry& g, const BemOptions& opt) : impl_(std::make_unique<Impl>()) {
  validate_section(g);
  Impl& s = *impl_;
  s.opt = opt;
  s.disc = discretise(g);
  PanelledPieces pieces;
  pieces.nodes = s.disc.nodes;
  pieces.normals = s.disc.normals;
  pieces.first_panel = s.disc.first_panel;
  pieces.panel_count = static_cast<int>(s.disc.panels.size());
  s.green = make_green_function(opt.green_function, pieces, opt.kernels);
  std::vector<Vector2d> mid;
  std::vector<int> self;
  for (std::size_t j = 0; j < s.disc.panels.size(); ++j) {
    mid.push_back(s.disc.panels[j].midpoint);
    self.push_back(static_cast<int>(j));
  }
  // Mirror symmetry: one waterline-piercing piece whose node k mirrors node P - k (y -> -y) to round-off, an even
  // number of panels (none straddles the centreline) and the roll axis on it.
  const auto& nodes = s.disc.nodes;
  if (opt.use_symmetry && nodes.size() == 1 && !s.disc.closed[0] && (nodes[0].size() - 1) % 2 == 0 && opt.roll_axis_m.x() == 0.0) {
    const auto& P = nodes[0];
    const std::size_t n = P.size() - 1;
    double size = 0;
    for (const auto& q : P) size = std::max({size, std::abs(q.x()), std::abs(q.y())});
    bool mirror = true;
    for (std::size_t k = 0; k <= n && mirror; ++k)
      mirror = std::abs(P[k].x() + P[n - k].x()) <= 1e-12 * size && std::abs(P[k].y() - P[n - k].y()) <= 1e-12 * size;
    if (mirror) {
      std::vector<Vector2d> half(mid.begin(), mid.begin() + static_cast<std::ptrdiff_t>(n / 2));
      std::vector<int> half_self(self.begin(), self.begin() + static_cast<std::ptrdiff_t>(n / 2));
      s.half_body = s.green->rows(std::move(half), half_self);
    }
  }
  if (!s.half_body) s.body = s.green->rows(std::move(mid), self);  // else on first use (a full solve without lid points)
}

SectionSolver::~SectionSolver() = default;
SectionSolver::SectionSolver(SectionSolver&&) noexcept = default;
SectionSolver& SectionSolver::operator=(SectionSolver&&) noexcept = default;

const std::vector<Panel>& SectionSolver::panels() const { return impl_->disc.panels; }

RadiationSolution SectionSolver::radiation(double omega_rad_s) {
  const InternalSolution sol = impl_->solve(omega_rad_s, {});
  return radiation_result(sol, omega_rad_s, impl_->opt);
}

SectionExcitation SectionSolver::diffraction(double omega_rad_s, int direction) {
  const InternalSolution sol = impl_->solve(omega_rad_s, {direction});
  return excitation_result(sol, kRad, direction, omega_rad_s, impl_->opt);
}

RadiationSolution SectionSolver::solve_with_far_field(double omega_rad_s) {
  const InternalSolution sol = impl_->solve(omega_rad_s, {1, -1});
  RadiationSolution r = radiation_result(sol, omega_rad_s, impl_->opt);
  for (int c = 0; c < 2; ++c) {
    const SectionExcitation e = excitation_result(sol, kRad + c, c == 0 ? 1 : -1, omega_rad_s, impl_->opt);
    r.diffraction_kochin(0, c) = e.kochin_plus;
    r.diffraction_kochin(1, c) = e.kochin_minus;
  }
  // Psi^+ = (phi_0 + phi_7) / phi_0's amplitude of the wave towards -y (column kRad + 1), Psi^- of the wave towards +y
  // (column kRad), internal convention, then conjugated to the API's
  const double K = sol.K;
  const cd amp0 = -kI * (impl_->opt.g_m_s2 / omega_rad_s);
  const auto& panels = impl_->disc.panels;
  r.beam_total_potential.resize(static_cast<Eigen::Index>(panels.size()), 2);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const Eigen::Index j = static_cast<Eigen::Index>(i);
    const double eta = panels[i].midpoint.x(), zeta = panels[i].midpoint.y();
    const cd plus = std::exp(cd(K * zeta, -K * eta)) + sol.phi(j, kRad + 1) / amp0;
    const cd minus = std::exp(cd(K * zeta, K * eta)) + sol.phi(j, kRad) / amp0;
    r.beam_total_potential(j, 0) = std::conj(plus);
    r.beam_total_potential(j, 1) = std::conj(minus);
  }
  r.has_diffraction_far_field = true;
  return r;
}

Eigen::Vector2cd oblique_diffraction_kochin(const RadiationSolution& r, double s, double k_incident, double omega_incident,
                                           double g_m_s2) {
  if (!r.has_diffraction_far_field || r.beam_total_potential.rows() != static_cast<Eigen::Index>(r.panels.size()))
    throw std::invalid_argument("oblique_diffraction_kochin: the section was solved without its beam-sea diffraction");
  // internal (e^{-i omega t}) convention throughout, as excitation_result; conjugated at the end
  const double k = k_incident;
  const cd ampI = -kI * (g_m_s2 / omega_incident);
  cd hp = 0.0, hm = 0.0;
  // e^{k (zeta + i s eta)} at the panel ends, each node's once when the panels join
  auto node = [&](const Vector2d& q) { return std::exp(cd(k * q.y(), k * s * q.x())); };
  Vector2d last_end(NAN, NAN);
  cd e_end = 0.0;
  for (std::size_t i = 0; i < r.panels.size(); ++i) {
    const Panel& p = r.panels[i];
    const cd e0 = p.start == last_end ? e_end : node(p.start);
    e_end = node(p.end);
    last_end = p.end;
    // panel average of e^{k (zeta + i s eta)}, exact on the straight panel
    const cd dw(k * (p.end.y() - p.start.y()), k * s * (p.end.x() - p.start.x()));
    const cd mean = std::abs(dw) < 1e-6 ? e0 * (1.0 + 0.5 * dw + dw * dw / 6.0) : (e_end - e0) / dw;
    const cd vn = -k * cd(p.normal.y(), s * p.normal.x()) * ampI * mean;
    const Eigen::Index j = static_cast<Eigen::Index>(i);
    hp += vn * std::conj(r.beam_total_potential(j, 0)) * p.length;
    hm += vn * std::conj(r.beam_total_potential(j, 1)) * p.length;
  }
  return {std::conj(hp), std::conj(hm)};
}

SectionHydrodynamics SectionSolver::solve(double omega_rad_s) {
  const InternalSolution sol = impl_->solve(omega_rad_s, {1, -1});
  SectionHydrodynamics h;
  h.radiation = radiation_result(sol, omega_rad_s, impl_->opt);
  h.excitation_plus = excitation_result(sol, kRad, 1, omega_rad_s, impl_->opt);
  h.excitation_minus = excitation_result(sol, kRad + 1, -1, omega_rad_s, impl_->opt);
  return h;
}

RadiationSolution solve_radiation(const SectionGeometry& g, double omega_rad_s, const BemOptions& opt) {
  return SectionSolver(g, opt).radiation(omega_rad_s);
}

BeamSeaScattering beam_sea_scattering(const RadiationSolution& rad, const SectionExcitation& exc, int direction,
                                      const Eigen::Vector3cd& motion, double omega, double g) {
  const cd hd_t = direction > 0 ? exc.kochin_plus : exc.kochin_minus;  // towards the transmitted side
  const cd hd_r = direction > 0 ? exc.kochin_minus : exc.kochin_plus;  // towards the side the wave came from
  const Eigen::Vector3cd& hr_t = direction > 0 ? rad.kochin_plus : rad.kochin_minus;
  const Eigen::Vector3cd& hr_r = direction > 0 ? rad.kochin_minus : rad.kochin_plus;
  BeamSeaScattering s;
  s.reflected = omega / g * hd_r + kI * (omega * omega / g) * (motion.array() * hr_r.array()).sum();
  s.transmitted = 1.0 + omega / g * hd_t + kI * (omega * omega / g) * (motion.array() * hr_t.array()).sum();
  return s;
}

double beam_sea_drift_force(const BeamSeaScattering& s, int direction, double rho, double g) {
  return direction * 0.25 * rho * g * (1.0 + std::norm(s.reflected) - std::norm(s.transmitted));
}

SectionExcitation solve_beam_diffraction(const SectionGeometry& g, double omega_rad_s, int direction, const BemOptions& opt) {
  return SectionSolver(g, opt).diffraction(omega_rad_s, direction);
}

SectionHydrodynamics solve_section(const SectionGeometry& g, double omega_rad_s, const BemOptions& opt) {
  return SectionSolver(g, opt).solve(omega_rad_s);
}

}  // namespace driftstrip
