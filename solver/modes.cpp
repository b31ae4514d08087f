// SPDX-License-Identifier: GPL-3.0-or-later
/// @file modes.cpp
#include "solver/modes.h"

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
  w.wave_number_1_m = omega_rad_s * omega_rad_s / g_m_s2;
  w.heading_rad = heading_rad;
  w.speed_m_s = speed_m_s;
  w.omega_e_rad_s = omega_rad_s - w.wave_number_1_m * speed_m_s * std::cos(heading_rad);
  return w;
}

}  // namespace driftstrip
