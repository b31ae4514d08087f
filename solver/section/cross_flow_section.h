// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file cross_flow_section.h
/// The radiation problem of a ship section in a steady uniform cross-flow W (the section problem of the tau strip
/// method, docs/theory.md section 11), beside the still-water problem of section_bem.h. Neumann-Kelvin
/// linearisation about the uniform stream (the steady disturbance of the hull is left out: valid while
/// W^2 / (g B) and the section's blockage of the stream are small):
///   free surface   (-i omega + W d/dy)^2 phi + g phi_z = 0            (internal e^{-i omega t})
///   body           d(phi_j)/dn = n_j + i m_j / omega per unit velocity, m = (0, 0, W n_z)
///                  (Ogilvie & Tuck 1969 m-terms of a uniform stream: m_4 = -(n . grad)(x cross W)_x)
///   pressure       p = -rho (-i omega + W d/dy) phi, its convective term in Tuck's form by default (ConvectivePressure)
/// solved by Green's second identity with the uniform-stream source (uniform_stream_green.h). The free-surface
/// integral of that identity does not vanish as in still water: it leaves, at each waterline end, the terms
///   (1/g) [-2 i omega W phi G + W^2 (G phi_xi - phi G_xi)]
/// (the 2D counterpart of the waterline integral of the Neumann-Kelvin problem, Brard 1972), taken with phi and
/// phi_xi of the flow continued smoothly to the corner (linear extrapolation of the panel values along the
/// contour, the body condition for the normal part). Irregular frequencies are removed with interior waterline
/// points as in section_bem.h (c = 0 rows, least squares). No mirror symmetry is used: the stream breaks it.
#include "solver/section/section_bem.h"
#include "solver/section/uniform_stream_green.h"

#include <Eigen/Core>

#include <complex>
#include <vector>

namespace driftstrip {

/// An incident wave of the section's diffraction problem, per unit amplitude: phi_0 = (i g / omega_0) e^{k z - i k y sin chi}
/// (API convention, as strip.h's STF integrals; the factor e^{-i k x cos chi} of the station is the strip sum's).
struct CrossFlowIncidentWave {
  double wave_number_1_m = 0.0;  ///< k of the incident wave (not omega^2 / g in a strip's oblique or encountered wave)
  double sin_heading = 0.0;      ///< sin chi of its direction relative to the section's x axis (+1: towards +y)
  double omega_rad_s = 0.0;      ///< its frequency omega_0 (the amplitude's g / omega_0)
};

/// How the force takes the pressure's convective term rho W d(phi)/dy (docs/theory.md section 11).
enum class ConvectivePressure {
  /// Tuck's theorem, int n_j W d(phi)/dy ds = -int m_j phi ds (Ogilvie & Tuck 1969), as STF's strip theory takes the
  /// forward speed along the hull. Exact for a steady flow tangent to the body; for the uniform stream across a section
  /// it drops the corner and waterline terms, so it is a modelling choice here (docs/theory.md section 11). With the
  /// uniform stream only the roll has an m-term (W n_z)
  Tuck,
  /// integrated directly with d(phi)/dy on the body (the Neumann-Kelvin model's own pressure; its uniform stream is not
  /// tangent to the section, so the two differ)
  Direct,
};

/// Radiation of one section in a cross-flow at one frequency (all nine mode pairs: the stream couples sway, heave
/// and roll even on a symmetric section).
struct CrossFlowRadiation {
  double omega_rad_s = 0.0;     ///< frequency in the section's frame (the encounter frequency in strip theory)
  double cross_flow_m_s = 0.0;  ///< W, the water's velocity past the section along +y
  double tau = 0.0;             ///< omega W / g
  std::vector<Panel> panels;
  Eigen::Matrix<double, Eigen::Dynamic, 3> normal_velocity;  ///< n_j at the panel midpoints (sway, heave, roll about the axis)
  /// phi_j at the panel midpoints per unit velocity amplitude, API convention Re(phi e^{+i omega t}).
  Eigen::Matrix<std::complex<double>, Eigen::Dynamic, 3> potential;
  /// a_kj, b_kj per unit length from the pressure with its convective term: T_kj = -int (phi_j + (i W / omega)
  /// d(phi_j)/dy) n_k ds directly, or T_kj = -int phi_j n_k ds + (i / omega) int m_k phi_j ds in Tuck's form (internal
  /// convention), a = rho Re T, b = rho omega Im T.
  Eigen::Matrix3d added_mass, damping;

  /// Per incident wave: D_b = int n_b phi_7 ds (API, per unit wave amplitude; b = sway, heave, roll about the roll axis),
  /// the diffraction potential phi_7 solved in the stream with d(phi_7)/dn = -d(phi_0)/dn: what strip.cpp's STF
  /// diffraction D_b is, without Haskind's shortcut (which would need the reversed stream and Tuck's theorem) ...
  std::vector<Eigen::Vector3cd> diffraction;
  /// ... and the part of its convective pressure, int n_b (W / (i omega)) d(phi_7)/dy ds (strip.h StationCrossFlow).
  std::vector<Eigen::Vector3cd> convective_diffraction;
  std::vector<StreamWave> waves;  ///< the waves the section radiates (their wave numbers and sides)
  /// Per wave n (row, as `waves`) and mode j (column): the far-field potential phi -> C e^{k z} e^{-i side k y} of that wave
  /// per unit velocity amplitude (API convention; side the half of the spectrum, StreamWaveTerm::side),
  /// from Green's identity with the source's wave term.
  Eigen::Matrix<std::complex<double>, Eigen::Dynamic, 3> wave_potential;
  /// Per waterline end (row: starboard then port end of each piece that pierces the surface) and mode: phi and
  /// d(phi)/dy at the corner as the waterline terms take them (API convention); y of each end in corner_y.
  Eigen::Matrix<std::complex<double>, Eigen::Dynamic, 3> corner_potential, corner_slope;
  std::vector<double> corner_y;
};

/// @param[in] g section geometry (validated) @param[in] omega_rad_s frequency, > 0
/// @param[in] cross_flow_m_s W (m/s), the stream along +y; 0 gives the still-water problem
/// @param[in] opt fluid, roll axis, irregular-frequency removal (green_function and use_symmetry are not used)
/// @return the coefficients @throws std::invalid_argument for bad geometry, omega, or tau at 1/4
/// @param[in] incident incident waves whose diffraction is solved in the same system (CrossFlowRadiation::diffraction)
/// @param[in] convective the form of the pressure's convective term in the forces (a, b, the diffraction's part)
CrossFlowRadiation solve_cross_flow_radiation(const SectionGeometry& g, double omega_rad_s, double cross_flow_m_s,
                                              const BemOptions& opt, const std::vector<CrossFlowIncidentWave>& incident = {},
                                              ConvectivePressure convective = ConvectivePressure::Tuck);

}  // namespace driftstrip
