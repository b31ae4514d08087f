// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file modes.h
/// Degrees of freedom, small fixed-size types and the incident-wave condition shared by strip.h and
/// motions.h.
///
/// Project conventions (hold everywhere in solver/):
///  * SI units; right-handed hull axes, x forward, y to port, z up; origin at midship on the calm
///    waterline.
///  * 5 DOF, array index 0..4: Sway (2), Heave (3), Roll (4, right-handed about +x: port side up),
///    Pitch (5, right-handed about +y: bow DOWN), Yaw (6, right-handed about +z: bow to port).
///  * Time factor: a complex amplitude X means Re(X e^{+i omega_e t}); a phase is a lead on the
///    wave crest at the origin.
///  * Incident wave in the ship-fixed (moving) frame:
///      zeta = Re(A exp(i(omega_e t - k x cos chi - k y sin chi))),  k = omega^2 / g (deep water),
///      omega_e = omega - k U cos chi,
///    chi = direction the waves travel relative to the ship's direction of travel (180 deg: head
///    seas, 90 deg: waves travelling towards port).
#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <complex>

#include "solver/waves/waves.h"

namespace driftstrip {

/// The five rigid-body modes of strip theory (surge is not modelled).
enum class Mode { Sway, Heave, Roll, Pitch, Yaw };

/// Number of modes.
inline constexpr int kNumModes = 5;

/// Array index 0..4 of a mode.
/// @param[in] m mode
constexpr int index(Mode m) { return static_cast<int>(m); }

/// All modes in index order (for loops).
inline constexpr std::array<Mode, kNumModes> kAllModes{Mode::Sway, Mode::Heave, Mode::Roll, Mode::Pitch, Mode::Yaw};

/// Short name of a mode ("sway", "heave", ...).
/// @param[in] m mode
const char* mode_name(Mode m);

using Complex = std::complex<double>;
using Matrix5d = Eigen::Matrix<double, 5, 5>;
using Matrix5cd = Eigen::Matrix<Complex, 5, 5>;
using Vector5cd = Eigen::Matrix<Complex, 5, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// One regular incident wave seen from the ship.
struct WaveCondition {
  double omega_rad_s = 0;      ///< absolute (earth-frame) circular frequency omega
  double omega_e_rad_s = 0;    ///< encounter frequency omega_e = omega - k U cos chi
  double wave_number_1_m = 0;  ///< k = omega^2 / g
  double heading_rad = 0;      ///< chi (180 deg = head seas)
  double speed_m_s = 0;        ///< ship speed U along +x
};

/// Deep-water incident-wave condition for absolute frequency omega.
/// @param[in] omega_rad_s absolute wave frequency (> 0)
/// @param[in] speed_m_s forward speed U
/// @param[in] heading_rad chi
/// @param[in] g_m_s2 gravity
/// @return k = omega^2/g and omega_e = omega - k U cos chi (the phase of the wave at a hull-fixed
///         point, see the derivation in docs/theory.md §1 with beta = 0)
WaveCondition make_wave_condition(double omega_rad_s, double speed_m_s, double heading_rad, double g_m_s2);

}  // namespace driftstrip
