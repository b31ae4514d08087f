// SPDX-License-Identifier: GPL-3.0-or-later
// Close-fit panel method for the 2D radiation and beam-sea diffraction problems of one ship section in deep
// water (strip-theory section hydrodynamics).
//
// Formulation (docs/theory.md §2 last bullet; Kashiwagi's NSM code, VelocityPotential.m):
//   c(p) phi(p) + int_S phi dG/dn_q ds = int_S V_n G ds,   n out of the body INTO the fluid,
// c = pi at panel midpoints, c = 0 at points on the interior waterline (irregular-frequency removal,
// Ohmatsu 1975 / Haraguchi & Ohmatsu 1983 as in Kashiwagi's code). Discretisation after Frank (1967, NSRDC
// Rep. 2375): straight panels between consecutive offset points, one constant unknown per panel, collocation
// at the panel midpoints, over the FULL wetted contour (no symmetry assumed). G is the deep-water pulsating
// source of green2d.h; every panel integral (log r1, log r3 and the E1 wave part, and their normal
// derivatives) is done in closed form.
//
// TIME CONVENTIONS. Internally everything uses e^{-i omega t} as in docs/theory.md §2. At this API boundary
// every complex result (potentials, Kochin functions, excitation) is CONJUGATED, so that the physical value
// is Re(X e^{+i omega t}) (the STF 1970 / seakeeping convention). Real results (a, b, |A|) are unaffected.
#pragma once

#include "geometry/offset_table.h"
#include "solver/section/green_function.h"
#include "solver/section/kernel_isa.h"
#include "solver/waves/waves.h"

#include <Eigen/Core>

#include <complex>
#include <memory>
#include <vector>

namespace driftstrip {

/// One wetted piece of a 2D section contour, (y, z) in metres, y to port, z up, z <= 0.
/// Ordered from the starboard waterline point round the keel to the port waterline point;
/// first and last points have z == 0.
/// One wetted contour of a section: the offset table's SectionPiece (geometry/offset_table.h), one type from
/// the cut to the solver. A `submerged` piece (a bulb cut clear of the surface, a sonar dome) is a closed
/// contour, counter-clockwise in (y, z), first point not repeated, every point below z = 0; it gets no
/// interior waterline points (a submerged body has no irregular frequencies).
using SectionContour = SectionPiece;

/// All wetted pieces of one station (usually one). Solved together in one system.
struct SectionGeometry {
  std::vector<SectionContour> pieces;
};

struct BemOptions : Fluid {
  Eigen::Vector2d roll_axis_m{0.0, 0.0};  ///< (y, z) of the roll axis
  bool remove_irregular_frequencies = true;
  /// Interior waterline points PER PIECE; -1: automatic, M = clamp(round(4 K B / pi), 4, 20) with B the
  /// waterline beam of the piece (about 4 points per half-wave of the highest interior mode below K).
  /// The points are the midpoints of M equal parts of the waterline, so none lies on a waterline end.
  /// Ignored when remove_irregular_frequencies is false.
  int interior_points = -1;
  /// Added: solve the lid-augmented least-squares system with Eigen::ColPivHouseholderQR instead of the
  /// (faster) normal equations with Cholesky. For cross-checking; results agree to ~1e-10.
  bool least_squares_by_qr = false;
  /// Added: instruction set of the panel kernels (results agree to rounding, ~1e-13 relative; the tests
  /// compare the two). kAutomatic: AVX2 + FMA where the CPU has them.
  KernelIsa kernels = KernelIsa::kAutomatic;
  /// The Green function of the section problem (green_function.h): the deep-water pulsating source.
  GreenFunctionKind green_function = GreenFunctionKind::DeepWater;
  /// Solve a port/starboard mirror-symmetric section (one piece, mirror-image panels, the roll axis on the
  /// centreline) as its even and odd parts: two systems of half the size from the rows of half the collocation
  /// points (docs/theory.md section 2). The same solution to round-off; false: the full system always.
  bool use_symmetry = true;
};

/// One straight panel. normal points out of the body into the fluid: for the prescribed point order
/// (starboard -> keel -> port) it is the tangent rotated by -90 deg, n = (t_z, -t_y).
struct Panel {
  Eigen::Vector2d start, end, midpoint, normal;
  double length;
};

/// Radiation solution at one frequency. Modes 0 sway, 1 heave, 2 roll (about roll_axis).
struct RadiationSolution {
  double omega_rad_s;
  double wave_number_1_m;  ///< K = omega^2/g
  std::vector<Panel> panels;
  /// phi_j at panel midpoints per unit velocity amplitude, time convention Re(phi e^{+i omega t})
  /// (i.e. the CONJUGATE of the internal e^{-i omega t} solution).
  Eigen::Matrix<std::complex<double>, Eigen::Dynamic, 3> potential;
  Eigen::Matrix<double, Eigen::Dynamic, 3> normal_velocity;  ///< n_j at panel midpoints
  Eigen::Matrix3d added_mass;  ///< a_jk per unit length (kg/m, kg, kg m); a_kj = rho Re T_kj, T_kj = -int phi_j n_k ds
  Eigen::Matrix3d damping;     ///< b_jk per unit length; b_kj = rho omega Im T_kj (internal convention)
  /// Kochin functions, API (e^{+i omega t}) convention: H_j^{+/-} = conj of docs/theory.md §2's
  /// int_S (n_j - phi_j d/dn) e^{K zeta -/+ i K y} ds, i.e. H_j^{+/-} = int_S (n_j - phi_j d/dn) e^{K zeta +/- i K y} ds
  /// with the API potential; far field phi_j -> +i H_j^{+/-} e^{K z -/+ i K y} for y -> +/-inf.
  Eigen::Vector3cd kochin_plus, kochin_minus;
  /// Abar_j^{+/-} = K |H_j^{+/-}|: radiated wave amplitude per unit motion amplitude, towards +y / -y.
  Eigen::Vector3d wave_amplitude_plus, wave_amplitude_minus;
  /// Added by SectionSolver::solve_with_far_field: the Kochin functions of the beam-sea diffraction potential for
  /// the wave towards +y (column 0) and towards -y (column 1), rows H^+, H^- (SectionExcitation::kochin_plus/minus);
  /// zero when not solved (has_diffraction_far_field false).
  Eigen::Matrix2cd diffraction_kochin = Eigen::Matrix2cd::Zero();
  /// With it: the beam-sea total potentials (incident plane wave plus its diffraction) at the panel midpoints, per
  /// unit plane-wave potential, API convention: column 0 Psi^+ of the plane wave that H^+'s kernel is (the wave
  /// towards -y), column 1 Psi^- (towards +y); for oblique_diffraction_kochin (heading independent, so made once).
  Eigen::Matrix<std::complex<double>, Eigen::Dynamic, 2> beam_total_potential;
  bool has_diffraction_far_field = false;
  /// Added: the interior waterline points used for irregular-frequency removal (empty if off).
  std::vector<Eigen::Vector2d> interior_points;
};

/// Solves the three radiation problems (sway, heave, roll) of one section at one frequency.
/// @param[in] g            section geometry (validated with validate_section).
/// @param[in] omega_rad_s  frequency (the encounter frequency in strip theory), > 0 and finite.
/// @param[in] opt          fluid constants, roll axis and irregular-frequency options.
/// @return panels, potentials, a, b, Kochin functions and radiated wave amplitudes (API convention).
/// @throws std::invalid_argument for invalid geometry or omega.
RadiationSolution solve_radiation(const SectionGeometry& g, double omega_rad_s, const BemOptions& opt);

/// 2D beam-sea diffraction (incident wave travelling towards +y if direction=+1, -y if -1), per unit wave
/// amplitude, complex amplitudes in Re(X e^{+i omega t}), phase relative to the wave crest at y=0.
/// Components: sway force, heave force (N/m), roll moment about roll_axis (N m/m).
struct SectionExcitation {
  Eigen::Vector3cd froude_krylov, diffraction, total;
  /// Kochin functions of the diffraction potential phi_7 (API convention, as RadiationSolution's): far field
  /// phi_7 -> +i H^{+/-} e^{K z -/+ i K y} for y -> +/-inf, the scattered wave (omega / g) H^{+/-} e^{-/+ i K y}
  /// per unit incident amplitude.
  std::complex<double> kochin_plus = 0.0, kochin_minus = 0.0;
};

/// The far field of a section in beam waves: the reflected and transmitted waves' complex amplitudes per unit
/// incident amplitude, the diffraction's and the radiation of the section's motions together:
/// R = (omega / g) H_D^- + i (omega^2 / g) sum_j xi_j H_j^-, T = 1 + (omega / g) H_D^+ + i (omega^2 / g) sum_j xi_j H_j^+
/// for a wave towards +y (the sides swapped for -y), with xi the motion per unit wave amplitude (sway, heave, roll
/// about the BEM's roll axis; zero for a fixed section).
struct BeamSeaScattering {
  std::complex<double> reflected, transmitted;
};
/// @param[in] rad the section's radiation solution @param[in] exc its diffraction for `direction`
/// @param[in] direction +1: incident towards +y, -1: towards -y @param[in] motion xi per unit wave amplitude
/// @param[in] omega_rad_s the frequency both were solved at @param[in] g_m_s2 gravity
BeamSeaScattering beam_sea_scattering(const RadiationSolution& rad, const SectionExcitation& exc, int direction,
                                      const Eigen::Vector3cd& motion, double omega_rad_s, double g_m_s2);

/// Kochin functions (H^+, H^-) of the diffraction potential of an oblique incident wave, without a new solve: by
/// Green's second identity against the beam-sea total potentials Psi^{+/-} (incident plus phi_7 of the waves
/// towards -y / +y), H^{+/-} = int V_n Psi^{+/-} ds (Haskind's reciprocity; docs/theory.md section 9), with the body
/// condition V_n = -d(phi_I)/dn of the incident wave phi_I = (i g / omega_I) e^{k_I z - i k_I s y} (API convention,
/// per unit amplitude; s = sin of the wave's direction from the x axis, s = +1 the beam wave towards +y) averaged
/// exactly over each panel. At s = +-1 and k_I = K these are diffraction_kochin's columns (to the discretisation).
/// @param[in] r a solution with has_diffraction_far_field @param[in] s the incident wave's transverse direction, |s| <= 1
/// @param[in] k_incident its wave number @param[in] omega_incident its frequency @param[in] g_m_s2 gravity
/// @return (H^+, H^-), API convention: the scattered wave (omega / g) H^{+/-} e^{-/+ i K y}
Eigen::Vector2cd oblique_diffraction_kochin(const RadiationSolution& r, double s, double k_incident, double omega_incident,
                                           double g_m_s2);

/// Mean horizontal (drift) force per unit length and per A^2 on a section in beam waves from the momentum flux of
/// the far field (Longuet-Higgins 1977, Proc. R. Soc. Lond. A 352, 463-480; deep water, where the flux of a wave of amplitude
/// a is rho g a^2 / 4): F_y = (rho g / 4)(1 + |R|^2 - |T|^2) in the incident wave's direction, signed along +y.
/// With no dissipation |R|^2 + |T|^2 = 1 and F_y = (rho g / 2)|R|^2.
double beam_sea_drift_force(const BeamSeaScattering& s, int direction, double rho_kg_m3, double g_m_s2);

/// @param[in] g            section geometry.
/// @param[in] omega_rad_s  wave frequency, > 0.
/// @param[in] direction    +1: incident wave towards +y (coming from starboard), -1: towards -y.
/// @param[in] opt          options.
/// @return Froude-Krylov, diffraction and total exciting force per unit wave amplitude.
/// @throws std::invalid_argument for invalid geometry, omega or direction.
SectionExcitation solve_beam_diffraction(const SectionGeometry& g, double omega_rad_s, int direction, const BemOptions& opt);

/// Added: radiation and both diffraction problems with ONE assembly and factorisation (the influence
/// matrices do not depend on the right-hand side), for strip-theory loops.
struct SectionHydrodynamics {
  RadiationSolution radiation;
  SectionExcitation excitation_plus;   ///< incident wave towards +y
  SectionExcitation excitation_minus;  ///< incident wave towards -y
};

/// @param[in] g            section geometry.
/// @param[in] omega_rad_s  frequency, > 0.
/// @param[in] opt          options.
/// @return radiation solution and the excitation for both beam-sea directions.
SectionHydrodynamics solve_section(const SectionGeometry& g, double omega_rad_s, const BemOptions& opt);

/// Added: solver for ONE section at many frequencies (strip-theory sweeps). The constructor validates the
/// geometry, builds the panels and computes everything that depends on the geometry only: per (collocation
/// point, node) log r1, log r3 and the polar angles, per (collocation point, panel) the closed-form log r1 /
/// log r3 single- and double-layer integrals. Each call then adds only the frequency-dependent wave part and
/// solves. The interior waterline points depend on K through their count M; their geometry rows are cached
/// per (piece, M) on first use. Results are identical (bit for bit) to solve_radiation / solve_section /
/// solve_beam_diffraction, which are implemented through this class.
/// Not thread-safe (the lid cache is filled lazily); use one instance per thread.
class SectionSolver {
 public:
  /// @param[in] g    section geometry (validated with validate_section).
  /// @param[in] opt  fluid constants, roll axis and irregular-frequency options (copied).
  /// @throws std::invalid_argument for invalid geometry.
  SectionSolver(const SectionGeometry& g, const BemOptions& opt);
  ~SectionSolver();
  SectionSolver(SectionSolver&&) noexcept;
  SectionSolver& operator=(SectionSolver&&) noexcept;
  SectionSolver(const SectionSolver&) = delete;
  SectionSolver& operator=(const SectionSolver&) = delete;

  /// @param[in] omega_rad_s  frequency, > 0 and finite.
  /// @return as solve_radiation(g, omega_rad_s, opt).
  RadiationSolution radiation(double omega_rad_s);
  /// @param[in] omega_rad_s  frequency, > 0.
  /// @param[in] direction    +1 / -1.
  /// @return as solve_beam_diffraction(g, omega_rad_s, direction, opt).
  SectionExcitation diffraction(double omega_rad_s, int direction);
  /// Radiation with the far field of both beam-sea diffraction problems in RadiationSolution::diffraction_kochin
  /// (one assembly; the radiation part identical to radiation()). @param[in] omega_rad_s frequency, > 0
  RadiationSolution solve_with_far_field(double omega_rad_s);
  /// @param[in] omega_rad_s  frequency, > 0.
  /// @return as solve_section(g, omega_rad_s, opt).
  SectionHydrodynamics solve(double omega_rad_s);
  /// @return the panels (as in RadiationSolution::panels).
  const std::vector<Panel>& panels() const;

  struct Impl;  ///< internal

 private:
  std::unique_ptr<Impl> impl_;
};

/// The 2D added mass and damping of a solution's potentials (API convention e^{+i omega t}):
/// T_kj = -Int psi_j n_k dl, a_kj = rho Re T_kj, b_kj = -rho omega Im T_kj (docs/theory.md section 2). The one
/// place this is computed: by the BEM, by the interpolation between frequencies, and to check a density.
/// @param[in] r solution (panels, potential, normal_velocity, omega_rad_s)
/// @param[in] rho_kg_m3 density
/// @param[out] added_mass a (3 x 3) @param[out] damping b (3 x 3)
void coefficients_from_potentials(const RadiationSolution& r, double rho_kg_m3, Eigen::Matrix3d& added_mass, Eigen::Matrix3d& damping);

/// Frank's straight panels of one piece of a section (Frank 1967): one per pair of consecutive points, the waterline
/// ends put on z = 0 exactly, a submerged piece closed by a last panel back to its first point; normals into the fluid
/// n = (t_z, -t_y) for the point order starboard -> keel -> port.
/// @param[in] piece a validated piece @param[out] nodes the node polyline of the panels (optional) @return the panels in order
std::vector<Panel> piece_panels(const SectionContour& piece, std::vector<Eigen::Vector2d>* nodes = nullptr);

/// Roll normal n_4 = (y - y_c) n_z - (z - z_c) n_y (docs/theory.md §2) at a point of a panel.
/// @param[in] q point (y, z) @param[in] n unit normal into the fluid @param[in] axis roll axis (y_c, z_c) @return n_4
inline double roll_normal(const Eigen::Vector2d& q, const Eigen::Vector2d& n, const Eigen::Vector2d& axis) {
  return (q.x() - axis.x()) * n.y() - (q.y() - axis.y()) * n.x();
}

/// Validation of input geometry: throws std::invalid_argument with a clear message (which piece, which point,
/// what was expected) for: no pieces, fewer than 4 points, repeated consecutive points, non-finite values,
/// first/last point not on z=0 (tolerance 1e-9*size), points above z=0, self-intersecting contour (including
/// a contour that touches the waterline between its ends or folds back on itself), contour run in the wrong
/// direction (port to starboard, normals would point into the body), pieces that intersect each other.
/// @param[in] g  geometry to check.
void validate_section(const SectionGeometry& g);

}  // namespace driftstrip
