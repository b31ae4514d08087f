// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file strip.h
/// Strip theory after Salvesen, Tuck & Faltinsen (1970), "Ship motions and sea loads",
/// Trans. SNAME 78:250-287 (hereafter STF): 5x5 added mass and damping with forward-speed and
/// transom (aft-end) terms (STF Table 1 and their eqs. for the hydrodynamic coefficients), and
/// the Froude-Krylov and diffraction exciting forces (STF's f_j, h_j), built from 2D section
/// radiation solutions at the encounter frequency.
///
/// Everything here is written in the project's convention (see modes.h): time factor
/// e^{+i omega_e t}, x forward, y to port, z up, section normals n pointing INTO THE FLUID (the
/// convention of section_bem.h). The derivations are written out in strip.cpp; NOTES.md collects
/// them.
///
/// Integration along x: the stations' own weights (StripStation::weight_m) when all are given, else
/// the trapezoid rule over the given stations (in order of increasing x, whatever order they are
/// given in). Nothing is added beyond the first and last stations, so a
/// hull whose ends are not at a station is truncated there. Stations with an empty section
/// (no contour pieces) are allowed and contribute zero (use them for pointed ends).
#include "solver/motions/modes.h"
#include "solver/section/section_bem.h"

#include <memory>
#include <vector>

namespace driftstrip {

/// One strip station: the section contour at longitudinal position x.
struct StripStation {
  double x_m = 0;            ///< longitudinal position (x forward, origin midship)
  SectionGeometry geometry;  ///< section below the calm waterline, may be asymmetric or empty
  /// Length of hull the station stands for (integration weight, m). When every station has a
  /// positive weight the integrals along x are sum_i weight_i f(x_i) (e.g. the midpoint rule of
  /// the offset table's strips, geometry/offset_table.h); otherwise the trapezoid rule over x.
  double weight_m = 0;
};

/// Options of the strip summation.
struct StripOptions : Fluid {  // density and gravity: those the section solutions used
  /// Add STF's transom (aft-end) terms when the aftmost station has a nonzero section.
  bool transom_terms = true;
  /// Use the symmetric part (a + a^T)/2, (b + b^T)/2 of each 2D section's 3x3 matrices. 2D
  /// reciprocity makes them symmetric (docs/theory.md §2); a collocation BEM is symmetric only to
  /// its discretisation error, and that error would otherwise show up as a violation of the
  /// Timman-Newman relations A_jk(U) = A_kj(-U) for the cross-base-mode pairs (e.g. A24, A46).
  bool symmetrize_section_coefficients = true;
};

/// 3D hydrodynamic coefficients at one encounter frequency and speed.
struct StripCoefficients {
  double omega_e_rad_s = 0;
  double speed_m_s = 0;
  Matrix5d added_mass = Matrix5d::Zero();  ///< A_jk, indices by Mode, about the origin
  Matrix5d damping = Matrix5d::Zero();     ///< B_jk
  bool transom_applied = false;            ///< true when the transom terms were added
};

/// Exciting forces and moments per unit wave amplitude A, about the origin.
struct WaveExcitation {
  WaveCondition wave;
  Vector5cd froude_krylov = Vector5cd::Zero();  ///< incident-wave pressure part (STF f_j)
  Vector5cd diffraction = Vector5cd::Zero();    ///< diffraction part via radiation potentials (STF h_j)
  Vector5cd total = Vector5cd::Zero();          ///< froude_krylov + diffraction
  bool transom_applied = false;
};

/// Section solutions for all stations at one encounter frequency. Empty sections get an all-zero
/// RadiationSolution without calling the BEM.
/// @param[in] stations hull stations
/// @param[in] omega_e_rad_s encounter frequency (> 0)
/// @param[in] opt BEM options; roll_axis_m may be anywhere (strip.cpp moves roll to the origin)
/// @return one RadiationSolution per station, same order as `stations`
std::vector<RadiationSolution> solve_stations(const std::vector<StripStation>& stations, double omega_e_rad_s,
                                              const BemOptions& opt);

/// 5x5 added mass and damping about the origin, STF (1970) Table 1, in the generic form of
/// docs/theory.md §3 (re-derived in strip.cpp), covering every coupling including the ones only
/// asymmetric sections produce (A23, A25, A34, A36, A45, A56, ...).
/// @param[in] stations hull stations (any order, distinct x)
/// @param[in] sections section solutions, sections[i] for stations[i], at omega_e
/// @param[in] speed_m_s forward speed U
/// @param[in] opt options
/// @throws std::invalid_argument on size mismatch, duplicate x, solutions at different frequencies,
///         normals that are not the panels' (roll_axis_of), or section a, b that do not match
///         -rho Int psi n dl with opt.rho_kg_m3 (density differs from the BEM's)
StripCoefficients strip_coefficients(const std::vector<StripStation>& stations, const std::vector<RadiationSolution>& sections,
                                     double speed_m_s, const StripOptions& opt = {});

/// Froude-Krylov and diffraction exciting forces per unit wave amplitude (STF's F_j with f_j and
/// h_j; F5 and F6 with the U/(i omega_e) terms; transom terms).
/// @param[in] stations hull stations
/// @param[in] sections section solutions at the encounter frequency wave.omega_e_rad_s
/// @param[in] wave incident wave (make_wave_condition); omega_e must be > 0
/// @param[in] opt options
/// @throws std::invalid_argument as strip_coefficients, or when the sections were solved at
///         another frequency than wave.omega_e_rad_s
WaveExcitation strip_excitation(const std::vector<StripStation>& stations, const std::vector<RadiationSolution>& sections,
                                const WaveCondition& wave, const StripOptions& opt = {});

/// Both results of one condition.
struct StripCondition {
  StripCoefficients coefficients;
  WaveExcitation excitation;
};

/// The frequency-independent part of the strip integration of one hull: the stations (copied) sorted along
/// x, their integration weights and wetted areas, and the contour segments (length, normal) of the
/// sectional Froude-Krylov integrals. Built once per hull and reused for every condition (the sweep's
/// staged pipeline; the free functions above build one per call).
class StripHull {
 public:
  /// @param[in] stations hull stations, in any order (sections are matched to them by index)
  /// @throws std::invalid_argument for fewer than two stations or two stations at the same x
  explicit StripHull(const std::vector<StripStation>& stations);
  ~StripHull();
  StripHull(StripHull&&) noexcept;
  StripHull& operator=(StripHull&&) noexcept;
  StripHull(const StripHull&) = delete;
  StripHull& operator=(const StripHull&) = delete;
  /// @return number of stations.
  std::size_t size() const;

  struct Impl;  ///< internal
  /// @return the internal data (strip.cpp).
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

/// strip_coefficients(stations, sections, wave.speed_m_s, opt) and strip_excitation(stations, sections,
/// wave, opt) from one preparation of the sections (the sweep's per-condition call; same results).
/// @param[in] hull stations of the hull (StripHull)
/// @param[in] sections section solutions at wave.omega_e_rad_s, one per station in the stations' order
/// @param[in] wave incident wave (make_wave_condition); omega_e must be > 0
/// @param[in] opt options
/// @throws std::invalid_argument as strip_coefficients and strip_excitation
StripCondition strip_condition(const StripHull& hull, const std::vector<RadiationSolution>& sections, const WaveCondition& wave,
                               const StripOptions& opt = {});

/// What a steady cross-flow W along a station's y adds to the still-water strip sum (docs/theory.md section 11): the
/// pressure -rho (i omega_e - U d/dx + W d/dy) phi has a term W d/dy that acts on the section's own potentials only,
/// with no x-derivative, so it enters with the force's weight w_j(x) and the potential's factor c_k(x; U), not through
/// STF's integration by parts in x. Roll about the section solution's roll axis.
struct StationCrossFlow {
  /// t of the convective pressure: omega_e^2 a - i omega_e b of -rho Int (W / (i omega_e)) d(psi_c)/dy n_b dl
  Eigen::Matrix3cd convective_t = Eigen::Matrix3cd::Zero();
  /// D_b = Int_c n_b phi_7 dl of the diffraction potential solved at the station (per unit wave amplitude, API
  /// convention, without the station's phase e^{-i k x cos chi}), in place of STF's Haskind form
  Eigen::Vector3cd diffraction = Eigen::Vector3cd::Zero();
  /// Int_c n_b (W / (i omega_e)) d(phi_7)/dy dl, its convective pressure's part
  Eigen::Vector3cd convective_diffraction = Eigen::Vector3cd::Zero();
};

/// strip_condition for sections solved in a steady cross-flow (cross_flow_section.h): `sections` hold the potentials
/// psi (their a, b those of -rho Int psi n dl), `cross_flow` per station what the stream adds. Froude-Krylov, the
/// U d/dx terms and the transom term as strip_condition; the diffraction from the stations' own D_b.
/// @param[in] hull stations @param[in] sections radiation solutions at wave.omega_e_rad_s
/// @param[in] wave incident wave (speed: along the hull) @param[in] cross_flow one per station, in the stations' order
/// @param[in] opt options (symmetrize_section_coefficients should be false: the stream makes a_jk != a_kj)
StripCondition strip_condition_in_cross_flow(const StripHull& hull, const std::vector<RadiationSolution>& sections,
                                             const WaveCondition& wave, const std::vector<StationCrossFlow>& cross_flow,
                                             const StripOptions& opt = {});

// ---- lower-level pieces, exposed for tests --------------------------------------------------

/// Trapezoid weights for integrating over the (sorted, strictly increasing) positions x.
/// @param[in] x positions
/// @return w with Int f dx ~ sum_i w_i f(x_i)
std::vector<double> trapezoid_weights(const std::vector<double>& x);

/// The integration weights of stations along x (StripStation::weight_m): their own lengths when every one has a
/// positive one, else the trapezoid rule over their positions.
/// @param[in] x positions (sorted, strictly increasing) @param[in] length the stations' weight_m in the same order
std::vector<double> station_weights(const std::vector<double>& x, const std::vector<double>& length);

/// Roll axis (y_c, z_c) that the solver used, recovered from its normal_velocity column 2
/// (n4 = (y - y_c) n_z - (z - z_c) n_y, docs/theory.md §2) by least squares.
/// @param[in] s section solution (nonempty)
/// @throws std::invalid_argument when the columns are not the sway/heave/roll normals of the panels
Eigen::Vector2d roll_axis_of(const RadiationSolution& s);

/// STF's sectional exciting force per unit length of one section at x = 0 (Froude-Krylov f_b and the
/// diffraction h_b of Salvesen, Tuck & Faltinsen 1970; derivation (5), (6) above): sway, heave and roll about
/// the origin, per unit wave amplitude. What the strip sum integrates along x, for one section alone
/// (`driftstrip section --excitation-heading`).
struct SectionalExcitation {
  Eigen::Vector3cd froude_krylov = Eigen::Vector3cd::Zero(), diffraction = Eigen::Vector3cd::Zero(), total = Eigen::Vector3cd::Zero();
};
/// @param[in] geometry the section @param[in] solution its radiation solution at wave.omega_e_rad_s
/// @param[in] wave incident wave (its speed enters only through omega_e) @param[in] opt density, gravity
SectionalExcitation sectional_excitation(const SectionGeometry& geometry, const RadiationSolution& solution, const WaveCondition& wave,
                                         const StripOptions& opt);

}  // namespace driftstrip
