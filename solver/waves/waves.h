// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file waves.h
/// The fluid and the incident-wave kinematics: one place for the density and gravity defaults, the
/// deep-water dispersion relation and the encounter frequency (docs/theory.md section 1). Spectra and
/// spreading attach here.
#include <cmath>

namespace driftstrip {

/// The water the ship floats in: density, gravity, and (so far) infinite depth. Options and data types
/// that need rho and g derive from it, so that the defaults are stated once.
struct Fluid {
  double rho_kg_m3 = 1025.0;  ///< sea water
  double g_m_s2 = 9.81;
};

/// Deep-water dispersion k = omega^2 / g (e.g. Newman 1977, Marine Hydrodynamics, eq. 6.36 with h -> inf).
/// @param[in] omega_rad_s wave frequency (or an encounter frequency, for the section problems)
/// @param[in] fluid gravity @return wave number k (1/m)
inline double wave_number(double omega_rad_s, const Fluid& fluid) { return omega_rad_s * omega_rad_s / fluid.g_m_s2; }

/// The inverse, omega = sqrt(g k). @param[in] k_1_m wave number @param[in] fluid gravity @return omega (rad/s)
inline double wave_frequency(double k_1_m, const Fluid& fluid) { return std::sqrt(fluid.g_m_s2 * k_1_m); }

/// Wave frequency of a deep-water wave length, omega = sqrt(2 pi g / lambda).
inline double wave_frequency_of_length(double wavelength_m, const Fluid& fluid) {
  return std::sqrt(fluid.g_m_s2 * 2 * M_PI / wavelength_m);
}

/// Encounter frequency omega_e = omega - k U cos chi for a ship at speed U along +x and waves travelling
/// at chi from it (docs/conventions.md). @param[in] omega_rad_s @param[in] speed_m_s @param[in] heading_rad
/// @param[in] fluid gravity @return omega_e (negative when the ship overtakes the waves)
inline double encounter_frequency(double omega_rad_s, double speed_m_s, double heading_rad, const Fluid& fluid) {
  return omega_rad_s - wave_number(omega_rad_s, fluid) * speed_m_s * std::cos(heading_rad);
}

/// d omega_e / d omega = 1 - 2 omega U cos(chi) / g in deep water: the Jacobian a spectrum needs to be
/// carried from omega to omega_e (zero where one omega_e belongs to two omega, following seas).
inline double encounter_frequency_derivative(double omega_rad_s, double speed_m_s, double heading_rad, const Fluid& fluid) {
  return 1.0 - 2.0 * omega_rad_s * speed_m_s * std::cos(heading_rad) / fluid.g_m_s2;
}

}  // namespace driftstrip
