// SPDX-License-Identifier: GPL-3.0-or-later
#include "apps/wamit_output.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "geometry/atomic_file.h"

namespace driftstrip::app {
namespace {

/// WAMIT's real format 1PE14.6 (C's %14.6E writes the same digits); one routine for every period, so that
/// the periods of .1 and .3 compare equal as text and as numbers (OpenFAST matches them exactly).
std::string e14(double v) { return fmt::format("{:14.6E}", v == 0.0 ? 0.0 : v); }

/// Complex amplitude columns Mod, Pha (deg), Re, Im.
std::string complex_columns(std::complex<double> v) {
  return e14(std::abs(v)) + e14(std::abs(v) > 0 ? std::arg(v) * 180 / M_PI : 0.0) + e14(v.real()) + e14(v.imag());
}

}  // namespace

void write_wamit(const std::filesystem::path& dir, const std::string& root, const WamitSet& s) {
  const double rho = s.fluid.rho_kg_m3, rg = s.fluid.rho_kg_m3 * s.fluid.g_m_s2;
  // .1: A_ij / rho and B_ij / (rho omega) with L = 1 (WAMIT manual 4.1), I the force, J the motion;
  // keyed by the encounter period, the frequency the coefficients belong to (at zero speed the wave period).
  std::map<double, const ConditionResult*> by_omega_e;  // one per encounter frequency
  for (const ConditionResult* r : s.waves) by_omega_e.emplace(r->omega_e_rad_s, r);
  std::string one;
  auto block = [&](const std::string& per, const ConditionResult& r, bool with_damping) {
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 5; ++j) {
        one += per + fmt::format("{:6d}{:6d}", wamit_mode(i), wamit_mode(j)) + e14(r.added_mass(i, j) / rho);
        if (with_damping) one += e14(r.damping(i, j) / (rho * r.omega_e_rad_s));
        one += "\n";
      }
  };
  if (!by_omega_e.empty()) {
    // Strip theory has no finite zero-frequency limit (2D added masses grow like log(1/omega)) and its high-
    // frequency limit is not solved: the blocks PER = -1 (omega = 0) and PER = 0 (omega = infinity), which
    // OpenFAST requires, repeat the lowest and the highest frequency computed (docs/formats.md#wamit-files).
    block(e14(-1.0), *by_omega_e.begin()->second, false);
    block(e14(0.0), *by_omega_e.rbegin()->second, false);
    for (auto it = by_omega_e.rbegin(); it != by_omega_e.rend(); ++it) block(e14(2 * M_PI / it->first), *it->second, true);
  }
  write_file_atomic((dir / (root + ".1")).string(), one);

  // .3 and .4: per wave period (ascending), then heading (ascending), then mode. .3: X_i / (rho g A), .4: the
  // motions of the origin per A (rotations in rad per m), both as driftstrip reports them.
  std::vector<const ConditionResult*> waves = s.waves;
  std::sort(waves.begin(), waves.end(), [](const ConditionResult* a, const ConditionResult* b) {
    return a->omega_rad_s != b->omega_rad_s ? a->omega_rad_s > b->omega_rad_s : a->heading_deg < b->heading_deg;
  });
  std::string three, four;
  for (const ConditionResult* r : waves) {
    const std::string key = e14(2 * M_PI / r->omega_rad_s) + e14(r->heading_deg);
    // translations of the origin from those of G: xi_O = xi_G - theta x r_G (rotations are the same everywhere)
    Vector5cd xo = r->motion_travel;
    const Eigen::Vector3d& g = s.mass.cog_m;
    xo(0) -= r->motion_travel(4) * g.x() - r->motion_travel(2) * g.z();
    xo(1) -= r->motion_travel(2) * g.y() - r->motion_travel(3) * g.x();
    for (int j = 0; j < 5; ++j) {
      three += key + fmt::format("{:6d}", wamit_mode(j)) + complex_columns(r->force_travel(j) / rg) + "\n";
      four += key + fmt::format("{:6d}", wamit_mode(j)) + complex_columns(xo(j)) + "\n";
    }
  }
  write_file_atomic((dir / (root + ".3")).string(), three);
  write_file_atomic((dir / (root + ".4")).string(), four);

  // .hst: C_ij / (rho g) with L = 1, the full matrix (hydrostatic and gravitational, as WAMIT's own)
  std::string hst;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) hst += fmt::format("{:6d}{:6d}{:15.6E}\n", wamit_mode(i), wamit_mode(j), s.restoring(i, j) / rg + 0.0);
  write_file_atomic((dir / (root + ".hst")).string(), hst);

  // .frc, alternative form 2 (IALTFRC = 2): title, IOPTN, RHO, XCG YCG ZCG, IMASS = 1 and the 6 x 6 mass matrix
  // about the origin (surge row and column: the mass and its moments), IDAMP, ISTIF, NBETAH, NFIELD.
  const Matrix6d m6 = rigid_body_mass_matrix_6dof(s.mass);
  const Eigen::Vector3d& cg = s.mass.cog_m;
  std::string frc = "driftstrip " + root + " (travel axes, origin at midship on the waterline; docs/conventions.md)\n";
  frc += "1 0 1 1 0 0 0 0 0    IOPTN(1-9)\n" + fmt::format("{:.10g}    RHO\n", rho) +
         fmt::format("{:.10g} {:.10g} {:.10g}    XCG YCG ZCG\n", cg.x(), cg.y(), cg.z()) + "1    IMASS\n";
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) frc += (j ? " " : "") + fmt::format("{:.10E}", m6(i, j) + 0.0);
    frc += "\n";
  }
  frc += "0    IDAMP\n0    ISTIF\n0    NBETAH\n0    NFIELD\n";
  write_file_atomic((dir / (root + ".frc")).string(), frc);
}

}  // namespace driftstrip::app
