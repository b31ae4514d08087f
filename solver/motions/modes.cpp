// SPDX-License-Identifier: GPL-3.0-or-later
/// @file modes.cpp
#include "solver/motions/modes.h"

namespace driftstrip {

const char* mode_name(Mode m) {
  switch (m) {
    case Mode::Sway:
      return "sway";
    case Mode::Heave:
      return "heave";
    case Mode::Roll:
      return "roll";
    case Mode::Pitch:
      return "pitch";
    case Mode::Yaw:
      return "yaw";
  }
  return "?";
}

WaveCondition make_wave_condition(double omega_rad_s, double speed_m_s, double heading_rad, double g_m_s2) {
  WaveCondition w;
  w.omega_rad_s = omega_rad_s;
  const Fluid fluid{1025.0, g_m_s2};
  w.wave_number_1_m = wave_number(omega_rad_s, fluid);
  w.heading_rad = heading_rad;
  w.speed_m_s = speed_m_s;
  w.omega_e_rad_s = encounter_frequency(omega_rad_s, speed_m_s, heading_rad, fluid);
  return w;
}

}  // namespace driftstrip
