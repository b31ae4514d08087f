// SPDX-License-Identifier: GPL-3.0-or-later
/// @file strip.cpp
/// STF (1970) strip theory in the project's e^{+i omega_e t} convention.
///
/// ============================ Derivation (written out once) ==================================
/// References: Salvesen, Tuck & Faltinsen (1970), Trans. SNAME 78:250-287 ("STF"): body condition
/// with the m_j terms (their eq. for d phi_j/dn = i omega n_j + U m_j), the speed-independent /
/// speed-dependent split phi_j = phi_j^0 + (U/(i omega)) phi_j^U, the use of Tuck's theorem for
/// the U d/dx pressure term, Table 1 (A_jk, B_jk with transom terms), and the exciting force
/// F_j = rho A Int (f_j + h_j) dx with F5, F6 carrying U/(i omega) h terms. Timman & Newman (1962),
/// J. Ship Res. 5(4): A_jk(U) = A_kj(-U), B_jk(U) = B_kj(-U) and the reverse-flow form of the
/// diffraction (Haskind) relation used below.
///
/// (1) Pressure. In the frame moving with the ship at speed U (x forward), the earth-frame time
///     derivative is d/dt - U d/dx, so the linear unsteady pressure of a potential
///     Re(phi e^{i omega_e t}) is   p = -rho (i omega_e - U d/dx) phi.
///
/// (2) Incident wave. zeta = Re(A e^{i(omega_e t - k x cos chi - k y sin chi)}) (project
///     convention). With zeta = -(1/g) dPhi/dt|earth at z = 0 and e^{i omega t} in the earth frame:
///       phi_0 = (i g A / omega) e^{k z} e^{-i k (x cos chi + y sin chi)}    (omega absolute).
///     Its pressure: (i omega_e - U d/dx) phi_0 = i (omega_e + k U cos chi) phi_0 = i omega phi_0, so
///       p_0 = rho g A e^{k z} e^{-i k (x cos chi + y sin chi)}   (speed-independent, as it must be).
///
/// (3) Forces. n points into the fluid (section_bem.h). The force on the body in mode j is
///     F_j = -Int_S p n_j dS with the generalized normal n_j, which for a slender hull is
///       n_2 = n_y, n_3 = n_z, n_4 = y n_z - z n_y, n_5 = -x n_z, n_6 = x n_y   (STF: n5 = -x n3,
///     n6 = x n2). Write n_j = w_j(x) n_{b(j)} with the base 2D mode b(j) in {2, 3, 4}:
///       mode:    2   3   4    5    6
///       b(j):    2   3   4    3    2
///       w_j(x):  1   1   1   -x   +x        mu_j = dw_j/dx: 0 0 0 -1 +1
///
/// (4) Radiation. Body condition (STF): d phi_k/dn = i omega_e n_k + U m_k per unit motion
///     amplitude, with m_5 = n_3, m_6 = -n_2, m_2..m_4 = 0. (Derivation: the rotated normal in the
///     steady stream -U x_hat adds U (xi_5 n_z - xi_6 n_y) to the normal velocity.) In 2D terms
///     phi_k = i omega_e c_k(x; U) psi_{b(k)} with psi the section potential per unit VELOCITY
///     (section_bem.h) and
///       c_k(x; U) = w_k(x) - mu_k U/(i omega_e):  1, 1, 1, -x + U/(i omega_e), x - U/(i omega_e).
///     The sectional force coefficient at zero speed, F = t xi, is
///       t_bc = rho i omega_e Int_c n_b (i omega_e psi_c) dl = omega_e^2 a_bc - i omega_e b_bc,
///     because F_rad = -a xi'' - b xi' = (omega_e^2 a - i omega_e b) xi for e^{+i omega_e t}.
///     3D: F_jk = rho Int_S n_j (i omega_e - U d/dx) phi_k dS. The U d/dx part is done by STF's
///     strip form of Tuck's theorem, Int_c n_b d/dx(..) dl ~ d/dx Int_c n_b (..) dl, and one
///     integration by parts in x, with G(x) = Int_c n_b phi dl, G(bow) = 0 and G(x_A) the transom:
///       -rho U Int w_j G' dx = rho U w_j(x_A) G(x_A) + rho U Int mu_j G dx.
///     Since rho U G = (U/(i omega_e)) c_k t_{b(j)b(k)}:
///       T_jk = Int c_j(x;-U) c_k(x;U) t_{b(j)b(k)} dx
///              + (U/(i omega_e)) w_j(x_A) c_k(x_A;U) t^A_{b(j)b(k)}       [transom]
///     (note w_j + mu_j U/(i omega_e) = c_j(x; -U)), and  T = omega_e^2 A - i omega_e B, i.e.
///       A_jk = Re T_jk / omega_e^2,   B_jk = -Im T_jk / omega_e.
///     This is the generic recipe of docs/theory.md §3 and reproduces STF Table 1 line by line,
///     e.g. A35 = -Int x a33 - (U/w^2) B33^0 + (U/w^2) x_A b33^A - (U^2/w^2) a33^A,
///     B33 = Int b33 + U a33^A, A55 = Int x^2 a33 + (U^2/w^2) A33^0 - (U/w^2) x_A^2 b33^A
///     + (U^2/w^2) x_A a33^A. Without the transom term T_jk(U) = T_kj(-U) whenever t is symmetric
///     (Timman & Newman 1962).
///
/// (5) Froude-Krylov (STF f_j): per unit A,
///       F^FK_j = Int w_j(x) FK_{b(j)}(x) dx,
///       FK_b(x) = -rho g e^{-i k x cos chi} Int_c n_b e^{k z} e^{-i k y sin chi} dl.
///
/// (6) Diffraction (STF h_j). F^D_j = rho Int_S n_j (i omega_e - U d/dx) phi_7 dS, with
///     d phi_7/dn = -d phi_0/dn on the hull. The U d/dx part is integrated by parts exactly as in
///     (4): F^D_j = rho Int (i omega_e w_j + U mu_j) D_b dx + rho U w_j(x_A) D_b(x_A) [transom],
///     with D_b(x) = Int_c n_b phi_7 dl. STF take phi_7 as a 2D potential obeying the same 2D
///     free-surface and radiation conditions at omega_e as psi_b, so Green's second identity on the
///     section gives Int_c n_b phi_7 = Int_c psi_b d phi_7/dn = -Int_c psi_b d phi_0/dn.
///     The cross-plane normal derivative of phi_0 (n_x d/dx neglected, slender body) is
///       d phi_0/dn = (i g A k / omega)(n_z - i n_y sin chi) e^{..} = A omega (i n_z + n_y sin chi) e^{..}
///     so, per unit A,
///       D_b(x) = -omega e^{-i k x cos chi} Int_c psi_b (i n_z + n_y sin chi) e^{k z - i k y sin chi} dl
///     with psi_b at omega_e but k and omega of the incident wave (STF's prescription). Note
///     rho (i omega_e w_j + U mu_j) = rho i omega_e c_j(x; -U): pitch gets -x - U/(i omega_e), yaw
///     x + U/(i omega_e), which is STF's F5 = -rho A Int [x h3 + (U/(i omega)) h3] dx and
///     F6 = rho A Int [x h2 + (U/(i omega)) h2] dx (reverse-flow potentials, Timman & Newman 1962).
///     Long-wave check (zero speed, heave): D_3 -> -i omega Int psi_3 n_z, F^D_3 -> -omega^2 a33 +
///     i omega b33 per unit length, i.e. added mass times the vertical fluid acceleration -omega^2 A
///     plus damping times the velocity i omega A.
/// ==============================================================================================
#include "solver/strip/strip.h"

#include "solver/section/detail/exp_moments.h"
#include "solver/section/detail/panel_rows.h"
#include "solver/section/kernel_isa.h"

#include "solver/section/section_properties.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace driftstrip {

namespace {

constexpr Complex kI{0.0, 1.0};

/// Per-station data of one frequency: sectional t matrix and potentials with roll about the origin.
struct PreparedSection {
  double x_m = 0;
  bool empty = true;
  Eigen::Matrix3cd t = Eigen::Matrix3cd::Zero();  ///< t_bc = omega_e^2 a_bc - i omega_e b_bc
  /// The solver's potentials psi' (roll about its axis) and the roll shift P: potentials with roll about the
  /// origin are psi = psi' P^T (roll_shift_matrix), applied to the sectional integrals rather than to psi'.
  const Eigen::Matrix<Complex, Eigen::Dynamic, 3>* potential = nullptr;
  Eigen::Matrix3d roll_shift = Eigen::Matrix3d::Identity();
  const std::vector<Panel>* panels = nullptr;
  const struct StationContour* contour = nullptr;  ///< the station's wetted contour segments
  const StationCrossFlow* cross_flow = nullptr;     ///< what a steady cross-flow adds (strip_condition_in_cross_flow)
};

/// The straight segments of a station's wetted contour (all pieces), for the sectional Froude-Krylov
/// integrals: frequency-independent, so computed once per hull (StripHull).
struct ContourSegment {
  Eigen::Vector2d p0, d, n;  ///< start, p1 - p0, unit normal into the fluid (t_z, -t_y)
  double len = 0;
  std::size_t node0 = 0, node1 = 0;  ///< indices of its ends in StationContour::nodes
};
struct StationContour {
  std::vector<Eigen::Vector2d> nodes;    ///< the points of every piece, piece after piece
  std::vector<ContourSegment> segments;  ///< nonzero-length segments
};

/// @param[in] g section. @return its contour segments.
StationContour station_contour(const SectionGeometry& g) {
  StationContour c;
  for (const auto& piece : g.pieces) {
    const std::size_t base = c.nodes.size(), np = piece.points.size();
    c.nodes.insert(c.nodes.end(), piece.points.begin(), piece.points.end());
    const std::size_t segments = np - (piece.submerged ? 0 : 1);
    for (std::size_t i = 0; i < segments; ++i) {
      ContourSegment s;
      s.node0 = base + i;
      s.node1 = base + (i + 1) % np;
      s.p0 = piece.points[i];
      s.d = piece.points[(i + 1) % np] - s.p0;
      s.len = s.d.norm();
      if (s.len == 0.0) continue;
      const Eigen::Vector2d t = s.d / s.len;
      s.n = Eigen::Vector2d(t.y(), -t.x());
      c.segments.push_back(s);
    }
  }
  return c;
}

}  // namespace

struct StripHull::Impl {
  std::vector<StripStation> stations;     ///< as given
  std::vector<std::size_t> order;         ///< station indices sorted by x
  std::vector<double> weights;            ///< integration weight of the i-th sorted station
  std::vector<bool> empty;                ///< per sorted station: no wetted contour
  std::vector<double> area_m2;            ///< per sorted station
  std::vector<StationContour> contours;   ///< per sorted station
  double max_area_m2 = 0;
};

namespace {

/// Prepared hull: sections sorted by x, trapezoid weights and the encounter frequency.
struct PreparedHull {
  std::vector<PreparedSection> sections;
  const std::vector<double>* weights = nullptr;  ///< the StripHull's, per sorted station
  double omega_e_rad_s = 0;
  bool transom = false;  ///< transom terms active (option on and aftmost section nonzero)
};

/// Base 2D mode (0 sway, 1 heave, 2 roll) of a 3D mode. @param[in] j mode
int base_mode(Mode j) {
  switch (j) {
    case Mode::Sway:
      return 0;
    case Mode::Heave:
      return 1;
    case Mode::Roll:
      return 2;
    case Mode::Pitch:
      return 1;
    case Mode::Yaw:
      return 0;
  }
  return 0;
}

/// Weight w_j(x) of the generalized normal n_j = w_j n_{b(j)}. @param[in] j mode @param[in] x position
double normal_weight(Mode j, double x) {
  if (j == Mode::Pitch) return -x;
  if (j == Mode::Yaw) return x;
  return 1.0;
}

/// mu_j = d w_j / dx. @param[in] j mode
double normal_weight_slope(Mode j) {
  if (j == Mode::Pitch) return -1.0;
  if (j == Mode::Yaw) return 1.0;
  return 0.0;
}

/// Potential factor c_k(x; U) = w_k(x) - mu_k U/(i omega_e) (derivation (4) above).
/// @param[in] k mode @param[in] x position @param[in] u speed (pass -U for the reverse flow)
/// @param[in] omega_e encounter frequency
Complex potential_factor(Mode k, double x, double u, double omega_e) {
  return Complex(normal_weight(k, x), 0.0) - normal_weight_slope(k) * u / (kI * omega_e);
}

/// True when the geometry has no contour with at least one segment. @param[in] g section
bool geometry_is_empty(const SectionGeometry& g) {
  for (const auto& p : g.pieces)
    if (p.points.size() >= 2) return false;
  return true;
}

/// Move the solver's roll mode to the origin: n4(O) = n4' + y_c n3 - z_c n2, so with
/// P = [[1,0,0],[0,1,0],[-z_c, y_c, 1]] the normals are n_O = P n', the potentials psi_O = psi' P^T
/// and the 3x3 coefficient matrices a_O = P a' P^T.
/// @param[in] axis (y_c, z_c) the solver used
Eigen::Matrix3d roll_shift_matrix(const Eigen::Vector2d& axis) {
  Eigen::Matrix3d p = Eigen::Matrix3d::Identity();
  p(2, 0) = -axis.y();
  p(2, 1) = axis.x();
  return p;
}

/// Check that the section's a and b are the ones of its potentials with this density:
/// a_kj = rho Re T_kj, b_kj = rho omega Im T_kj with T_kj = -Int psi_j n_k dl in the solver's
/// e^{-i omega t} convention (section_bem.h), i.e. a_kj = -rho Re Int psi_j n_k and
/// b_kj = +rho omega Im Int psi_j n_k dl with the API's e^{+i omega t} potentials (derivation (4)).
/// Catches a density mismatch between BemOptions and StripOptions, which would make the exciting
/// forces inconsistent with A and B.
/// @param[in] s section solution @param[in] rho density of the strip options
/// @throws std::invalid_argument on mismatch (relative 1e-8)
void check_coefficients_match_potentials(const RadiationSolution& s, double rho) {
  Eigen::Matrix3d a, b;
  coefficients_from_potentials(s, rho, a, b);
  const double w = s.omega_rad_s;  // compare the impedances omega^2 a - i omega b
  const Eigen::Matrix3cd from_potentials = (w * w) * a.cast<Complex>() - kI * w * b.cast<Complex>();
  const Eigen::Matrix3cd given = (w * w) * s.added_mass.cast<Complex>() - kI * w * s.damping.cast<Complex>();
  if ((from_potentials - given).norm() > 1e-8 * given.norm()) {
    std::ostringstream os;
    os << "strip: section a, b do not match -rho Int psi n dl with rho = " << rho
       << " (density differs from the BEM's, or potentials inconsistent); relative difference "
       << (from_potentials - given).norm() / given.norm();
    throw std::invalid_argument(os.str());
  }
}

/// One station's per-frequency data: sectional t matrix with roll about the origin, the potentials.
/// @param[in] x station @param[in] empty no wetted contour @param[in] contour its contour segments
/// @param[in] sol its section solution @param[in] opt options
PreparedSection prepare_section(double x, bool empty, const StationContour& contour, const RadiationSolution& sol,
                                const StripOptions& opt) {
  PreparedSection ps;
  ps.x_m = x;
  ps.contour = &contour;
  ps.empty = empty;
  if (empty) return ps;
  if (sol.panels.empty() || sol.potential.rows() != static_cast<Eigen::Index>(sol.panels.size()) ||
      sol.normal_velocity.rows() != sol.potential.rows())
    throw std::invalid_argument("strip: section solution without panels/potentials for a nonempty section");
  check_coefficients_match_potentials(sol, opt.rho_kg_m3);
  const Eigen::Matrix3d p = roll_shift_matrix(roll_axis_of(sol));
  ps.potential = &sol.potential;
  ps.roll_shift = p;
  Eigen::Matrix3d a = p * sol.added_mass * p.transpose();
  Eigen::Matrix3d b = p * sol.damping * p.transpose();
  if (opt.symmetrize_section_coefficients) {
    a = (0.5 * (a + a.transpose())).eval();
    b = (0.5 * (b + b.transpose())).eval();
  }
  const double w = sol.omega_rad_s;
  ps.t = (w * w) * a.cast<Complex>() - kI * w * b.cast<Complex>();
  ps.panels = &sol.panels;
  return ps;
}

/// Check the section solutions against the hull's stations and build the per-frequency data.
/// @param[in] h hull (StripHull) @param[in] sections solutions, one per station @param[in] opt options
PreparedHull prepare(const StripHull::Impl& h, const std::vector<RadiationSolution>& sections, const StripOptions& opt) {
  if (h.stations.size() != sections.size())
    throw std::invalid_argument("strip: stations and section solutions differ in number");
  PreparedHull hull;
  bool have_frequency = false;
  for (std::size_t i = 0; i < h.order.size(); ++i) {
    const StripStation& st = h.stations[h.order[i]];
    const RadiationSolution& sol = sections[h.order[i]];
    if (!h.empty[i]) {
      if (!have_frequency) {
        hull.omega_e_rad_s = sol.omega_rad_s;
        have_frequency = true;
      } else if (std::abs(sol.omega_rad_s - hull.omega_e_rad_s) > 1e-12 * hull.omega_e_rad_s) {
        throw std::invalid_argument("strip: section solutions at different frequencies");
      }
    }
    hull.sections.push_back(prepare_section(st.x_m, h.empty[i], h.contours[i], sol, opt));
  }
  if (!have_frequency) throw std::invalid_argument("strip: all sections are empty");
  if (!(hull.omega_e_rad_s > 0)) throw std::invalid_argument("strip: encounter frequency must be > 0");
  hull.weights = &h.weights;
  const PreparedSection& aft = hull.sections.front();
  hull.transom = opt.transom_terms && !aft.empty && h.area_m2.front() > 1e-12 * h.max_area_m2;
  return hull;
}

/// Sectional Froude-Krylov integrals Int_c n_b e^{k z - i k y sin chi} dl, b = sway, heave, roll
/// (roll about the origin), over the exact contour segments, each in closed form (the exponent is linear
/// along a segment: detail::exp_moments, as the section solver's incident-wave moments; n into the fluid
/// is (t_z, -t_y) for the contour direction t, starboard -> keel -> port, and n4 = y n_z - z n_y is
/// n4(start) - s along it).
/// @param[in] g section @param[in] k wave number @param[in] sin_chi sin of the heading
/// e^{k z - i k y sin chi} at the points (y, z): the incident-wave factor of the sectional integrals, by
/// detail::complex_exp (vector exp/sin/cos where the CPU has AVX2).
/// @param[in]  pts      points (y, z).
/// @param[in]  k        wave number.
/// @param[in]  sin_chi  sin of the heading.
/// @param[out] out      one factor per point.
void wave_factors(const std::vector<Eigen::Vector2d>& pts, double k, double sin_chi, std::vector<Complex>& out) {
  const int n = static_cast<int>(pts.size());
  std::vector<double> buf(4 * static_cast<std::size_t>(n));
  double *a = buf.data(), *b = a + n, *re = b + n, *im = re + n;
  for (int i = 0; i < n; ++i) {
    a[i] = k * pts[static_cast<std::size_t>(i)].y();
    b[i] = -k * pts[static_cast<std::size_t>(i)].x() * sin_chi;
  }
  detail::complex_exp(n, a, b, re, im, resolve_isa(KernelIsa::kAutomatic));
  out.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) out[static_cast<std::size_t>(i)] = Complex(re[i], im[i]);
}

Eigen::Vector3cd froude_krylov_contour_integral(const StationContour& c, double k, double sin_chi) {
  Eigen::Vector3cd s = Eigen::Vector3cd::Zero();
  std::vector<Complex> e;
  wave_factors(c.nodes, k, sin_chi, e);  // at the nodes
  for (const ContourSegment& g : c.segments) {
    Complex i0, i1;
    detail::exp_moments_from_ends(e[g.node0], e[g.node1], Complex(k * g.d.y(), -k * g.d.x() * sin_chi), g.len, i0, i1);
    s(0) += g.n.x() * i0;
    s(1) += g.n.y() * i0;
    s(2) += (g.p0.x() * g.n.y() - g.p0.y() * g.n.x()) * i0 - i1;
  }
  return s;
}

/// Sectional diffraction integrals Int_c psi_b (i n_z + n_y sin chi) e^{k z - i k y sin chi} dl by
/// the panel midpoint rule (the potentials are known at the midpoints only).
/// @param[in] s prepared section @param[in] k wave number @param[in] sin_chi sin of the heading
Eigen::Vector3cd diffraction_contour_integral(const PreparedSection& s, double k, double sin_chi) {
  Eigen::Vector3cd sum = Eigen::Vector3cd::Zero();
  const auto& panels = *s.panels;
  std::vector<Eigen::Vector2d> mid(panels.size());
  for (std::size_t p = 0; p < panels.size(); ++p) mid[p] = panels[p].midpoint;
  std::vector<Complex> e;
  wave_factors(mid, k, sin_chi, e);
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const Panel& pn = panels[p];
    const Complex weight = (kI * pn.normal.y() + pn.normal.x() * sin_chi) * e[p] * pn.length;
    for (int c = 0; c < 3; ++c) sum(c) += (*s.potential)(static_cast<Eigen::Index>(p), c) * weight;
  }
  return s.roll_shift.cast<Complex>() * sum;  // Int psi' P^T ... = P Int psi' ...
}

}  // namespace

std::vector<double> trapezoid_weights(const std::vector<double>& x) {
  const std::size_t n = x.size();
  std::vector<double> w(n, 0.0);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double h = x[i + 1] - x[i];
    w[i] += 0.5 * h;
    w[i + 1] += 0.5 * h;
  }
  return w;
}

std::vector<double> station_weights(const std::vector<double>& x, const std::vector<double>& length) {
  if (std::all_of(length.begin(), length.end(), [](double l) { return l > 0; })) return length;
  return trapezoid_weights(x);
}

Eigen::Vector2d roll_axis_of(const RadiationSolution& s) {
  const std::size_t n = s.panels.size();
  if (n == 0 || static_cast<std::size_t>(s.normal_velocity.rows()) != n) throw std::invalid_argument("roll_axis_of: no panels");
  // Least squares for (y_c, z_c) in n4' - n4(O) = -y_c n_z + z_c n_y over the panels, by its 2 x 2 normal
  // equations (the columns (-n_z, n_y) of a section's panels are far from parallel; no allocation in
  // this per-condition call), then the residual of every panel.
  auto rhs = [&](std::size_t p) {
    const Panel& pn = s.panels[p];
    return s.normal_velocity(static_cast<Eigen::Index>(p), 2) - (pn.midpoint.x() * pn.normal.y() - pn.midpoint.y() * pn.normal.x());
  };
  Eigen::Matrix2d ata = Eigen::Matrix2d::Zero();
  Eigen::Vector2d atd = Eigen::Vector2d::Zero();
  double scale = 0, bad = 0;
  for (std::size_t p = 0; p < n; ++p) {
    const Panel& pn = s.panels[p];
    const Eigen::Index i = static_cast<Eigen::Index>(p);
    bad = std::max({bad, std::abs(s.normal_velocity(i, 0) - pn.normal.x()), std::abs(s.normal_velocity(i, 1) - pn.normal.y())});
    const Eigen::Vector2d row(-pn.normal.y(), pn.normal.x());
    ata += row * row.transpose();
    atd += row * rhs(p);
    scale = std::max(scale, pn.midpoint.norm());
  }
  const Eigen::Vector2d axis = ata.ldlt().solve(atd);
  double resid = 0;
  for (std::size_t p = 0; p < n; ++p) {
    const Panel& pn = s.panels[p];
    resid = std::max(resid, std::abs(-pn.normal.y() * axis.x() + pn.normal.x() * axis.y() - rhs(p)));
  }
  if (bad > 1e-9 || !(resid <= 1e-9 * std::max(scale, 1.0))) {
    std::ostringstream os;
    os << "roll_axis_of: normal_velocity is not (n_y, n_z, (y-y_c) n_z - (z-z_c) n_y) of the panels"
       << " (deviation " << bad << ", roll residual " << resid << ")";
    throw std::invalid_argument(os.str());
  }
  return axis;
}

std::vector<RadiationSolution> solve_stations(const std::vector<StripStation>& stations, double omega_e_rad_s,
                                              const BemOptions& opt) {
  std::vector<RadiationSolution> out;
  out.reserve(stations.size());
  for (const auto& st : stations) {
    if (geometry_is_empty(st.geometry)) {
      RadiationSolution z{};
      z.omega_rad_s = omega_e_rad_s;
      z.wave_number_1_m = wave_number(omega_e_rad_s, opt);
      z.potential.resize(0, 3);
      z.normal_velocity.resize(0, 3);
      z.added_mass.setZero();
      z.damping.setZero();
      z.kochin_plus.setZero();
      z.kochin_minus.setZero();
      z.wave_amplitude_plus.setZero();
      z.wave_amplitude_minus.setZero();
      out.push_back(std::move(z));
    } else {
      out.push_back(solve_radiation(st.geometry, omega_e_rad_s, opt));
    }
  }
  return out;
}

namespace {

/// strip_coefficients on prepared sections. @param[in] hull prepared sections @param[in] speed_m_s speed
StripCoefficients coefficients_of(const PreparedHull& hull, double speed_m_s) {
  const double w = hull.omega_e_rad_s;
  const double u = speed_m_s;
  Matrix5cd t3 = Matrix5cd::Zero();
  for (std::size_t i = 0; i < hull.sections.size(); ++i) {
    const PreparedSection& s = hull.sections[i];
    if (s.empty) continue;
    for (Mode j : kAllModes)
      for (Mode k : kAllModes)
        t3(index(j), index(k)) += (*hull.weights)[i] * potential_factor(j, s.x_m, -u, w) * potential_factor(k, s.x_m, u, w) *
                                  s.t(base_mode(j), base_mode(k));
    if (s.cross_flow) {
      // the convective pressure W d/dy: weight w_j(x) of the force, c_k(x; U) of the potential (theory.md section 11)
      const Eigen::Matrix3cd tc = s.roll_shift.cast<Complex>() * s.cross_flow->convective_t * s.roll_shift.transpose().cast<Complex>();
      for (Mode j : kAllModes)
        for (Mode k : kAllModes)
          t3(index(j), index(k)) +=
              (*hull.weights)[i] * normal_weight(j, s.x_m) * potential_factor(k, s.x_m, u, w) * tc(base_mode(j), base_mode(k));
    }
  }
  if (hull.transom) {
    // STF transom terms: (U/(i omega_e)) w_j(x_A) c_k(x_A; U) t^A (derivation (4)).
    const PreparedSection& a = hull.sections.front();
    for (Mode j : kAllModes)
      for (Mode k : kAllModes)
        t3(index(j), index(k)) +=
            u / (kI * w) * normal_weight(j, a.x_m) * potential_factor(k, a.x_m, u, w) * a.t(base_mode(j), base_mode(k));
  }
  StripCoefficients c;
  c.omega_e_rad_s = w;
  c.speed_m_s = u;
  c.added_mass = t3.real() / (w * w);
  c.damping = -t3.imag() / w;
  c.transom_applied = hull.transom;
  return c;
}

/// The sectional wave force integrands of one station: (5) FK_b(x) = -rho g e^{-ikx cos chi} Int n_b
/// e^{kz - iky sin chi} dl and (6) D_b(x) = -omega e^{-ikx cos chi} Int psi_b (i n_z + n_y sin chi) e^{kz - iky sin chi} dl.
/// @param[in] s prepared station @param[in] k wave number @param[in] cos_chi, sin_chi of the heading
/// @param[in] w0 wave frequency omega @param[in] rho density @param[in] g gravity
/// @param[out] fk FK_b @param[out] d D_b (b = sway, heave, roll about the origin)
void section_wave_forces(const PreparedSection& s, double k, double cos_chi, double sin_chi, double w0, double rho, double g,
                         Eigen::Vector3cd& fk, Eigen::Vector3cd& d) {
  const Complex phase = std::exp(Complex(0.0, -k * s.x_m * cos_chi));  // e^{-i k x cos chi}
  fk = (-rho * g) * phase * froude_krylov_contour_integral(*s.contour, k, sin_chi);
  d = (-w0) * phase * diffraction_contour_integral(s, k, sin_chi);
}

/// strip_excitation on prepared sections. @param[in] hull prepared sections @param[in] wave incident wave
/// @param[in] opt options (the stations' cross_flow, when set, gives their own D_b in place of STF's Haskind form)
WaveExcitation excitation_of(const PreparedHull& hull, const WaveCondition& wave, const StripOptions& opt) {
  if (!(wave.omega_e_rad_s > 0)) throw std::invalid_argument("strip_excitation: omega_e must be > 0");
  if (std::abs(hull.omega_e_rad_s - wave.omega_e_rad_s) > 1e-9 * wave.omega_e_rad_s)
    throw std::invalid_argument("strip_excitation: sections solved at another frequency than omega_e");
  const double k = wave.wave_number_1_m, we = wave.omega_e_rad_s, w0 = wave.omega_rad_s, u = wave.speed_m_s;
  const double cos_chi = std::cos(wave.heading_rad), sin_chi = std::sin(wave.heading_rad);
  const double rho = opt.rho_kg_m3, g = opt.g_m_s2;

  WaveExcitation out;
  out.wave = wave;
  out.transom_applied = hull.transom;
  Eigen::Vector3cd d_aft = Eigen::Vector3cd::Zero();
  for (std::size_t i = 0; i < hull.sections.size(); ++i) {
    const PreparedSection& s = hull.sections[i];
    if (s.empty) continue;
    Eigen::Vector3cd fk, d;
    section_wave_forces(s, k, cos_chi, sin_chi, w0, rho, g, fk, d);
    Eigen::Vector3cd d_conv = Eigen::Vector3cd::Zero();
    if (s.cross_flow) {
      const Complex phase = std::exp(Complex(0.0, -k * s.x_m * cos_chi));
      d = phase * (s.roll_shift.cast<Complex>() * s.cross_flow->diffraction);
      d_conv = phase * (s.roll_shift.cast<Complex>() * s.cross_flow->convective_diffraction);
    }
    if (i == 0) d_aft = d;
    for (Mode j : kAllModes) {
      const int b = base_mode(j);
      out.froude_krylov(index(j)) += (*hull.weights)[i] * normal_weight(j, s.x_m) * fk(b);
      // rho (i omega_e w_j + U mu_j) D_b = rho i omega_e c_j(x; -U) D_b
      out.diffraction(index(j)) +=
          (*hull.weights)[i] * rho * (kI * we * normal_weight(j, s.x_m) + u * normal_weight_slope(j)) * d(b);
      // the convective pressure of phi_7 (W d/dy, no x-derivative): rho i omega_e w_j D_conv
      if (s.cross_flow) out.diffraction(index(j)) += (*hull.weights)[i] * rho * kI * we * normal_weight(j, s.x_m) * d_conv(b);
    }
  }
  if (hull.transom) {
    const double xa = hull.sections.front().x_m;
    for (Mode j : kAllModes) out.diffraction(index(j)) += rho * u * normal_weight(j, xa) * d_aft(base_mode(j));
  }
  out.total = out.froude_krylov + out.diffraction;
  return out;
}

}  // namespace

StripHull::StripHull(const std::vector<StripStation>& stations) : impl_(std::make_unique<Impl>()) {
  Impl& h = *impl_;
  if (stations.size() < 2) throw std::invalid_argument("strip: need at least two stations");
  h.stations = stations;
  h.order.resize(stations.size());
  std::iota(h.order.begin(), h.order.end(), 0);
  std::sort(h.order.begin(), h.order.end(), [&](std::size_t a, std::size_t b) { return stations[a].x_m < stations[b].x_m; });
  std::vector<double> xs, lengths;
  for (std::size_t idx : h.order) {
    const StripStation& st = h.stations[idx];
    xs.push_back(st.x_m);
    lengths.push_back(st.weight_m);
    const bool empty = geometry_is_empty(st.geometry);
    h.empty.push_back(empty);
    h.area_m2.push_back(empty ? 0.0 : section_properties(st.geometry).area_m2);
    h.max_area_m2 = std::max(h.max_area_m2, h.area_m2.back());
    h.contours.push_back(empty ? StationContour{} : station_contour(st.geometry));
  }
  for (std::size_t i = 1; i < xs.size(); ++i)
    if (!(xs[i] > xs[i - 1])) throw std::invalid_argument("strip: two stations at the same x");
  h.weights = station_weights(xs, lengths);
}

StripHull::~StripHull() = default;
StripHull::StripHull(StripHull&&) noexcept = default;
StripHull& StripHull::operator=(StripHull&&) noexcept = default;
std::size_t StripHull::size() const { return impl_->stations.size(); }

StripCoefficients strip_coefficients(const std::vector<StripStation>& stations, const std::vector<RadiationSolution>& sections,
                                     double speed_m_s, const StripOptions& opt) {
  return coefficients_of(prepare(StripHull(stations).impl(), sections, opt), speed_m_s);
}

WaveExcitation strip_excitation(const std::vector<StripStation>& stations, const std::vector<RadiationSolution>& sections,
                                const WaveCondition& wave, const StripOptions& opt) {
  const StripHull hull(stations);
  return excitation_of(prepare(hull.impl(), sections, opt), wave, opt);
}

StripCondition strip_condition(const StripHull& hull, const std::vector<RadiationSolution>& sections, const WaveCondition& wave,
                               const StripOptions& opt) {
  const PreparedHull prepared = prepare(hull.impl(), sections, opt);
  return {coefficients_of(prepared, wave.speed_m_s), excitation_of(prepared, wave, opt)};
}

StripCondition strip_condition_in_cross_flow(const StripHull& hull, const std::vector<RadiationSolution>& sections,
                                             const WaveCondition& wave, const std::vector<StationCrossFlow>& cross_flow,
                                             const StripOptions& opt) {
  const StripHull::Impl& h = hull.impl();
  if (cross_flow.size() != h.stations.size()) throw std::invalid_argument("strip: one cross-flow part per station is needed");
  PreparedHull prepared = prepare(h, sections, opt);
  for (std::size_t i = 0; i < h.order.size(); ++i) prepared.sections[i].cross_flow = &cross_flow[h.order[i]];
  return {coefficients_of(prepared, wave.speed_m_s), excitation_of(prepared, wave, opt)};
}

SectionalExcitation sectional_excitation(const SectionGeometry& geometry, const RadiationSolution& solution, const WaveCondition& wave,
                                         const StripOptions& opt) {
  if (std::abs(solution.omega_rad_s - wave.omega_e_rad_s) > 1e-9 * wave.omega_e_rad_s)
    throw std::invalid_argument("sectional_excitation: the section is solved at another frequency than omega_e");
  const StationContour contour = station_contour(geometry);
  const PreparedSection s = prepare_section(0.0, geometry_is_empty(geometry), contour, solution, opt);
  SectionalExcitation e;
  if (s.empty) return e;
  Eigen::Vector3cd fk, d;
  section_wave_forces(s, wave.wave_number_1_m, std::cos(wave.heading_rad), std::sin(wave.heading_rad), wave.omega_rad_s, opt.rho_kg_m3,
                      opt.g_m_s2, fk, d);
  e.froude_krylov = fk;
  // the base modes at x = 0 have w_j = 1, mu_j = 0: rho (i omega_e w_j + U mu_j) D_b = rho i omega_e D_b
  e.diffraction = opt.rho_kg_m3 * (kI * wave.omega_e_rad_s) * d;
  e.total = e.froude_krylov + e.diffraction;
  return e;
}

}  // namespace driftstrip
