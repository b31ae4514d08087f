// SPDX-License-Identifier: GPL-3.0-or-later
#include "apps/pdstrip_input.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "apps/solve_setup.h"
#include "geometry/errors.h"
#include "solver/motions/frames.h"

namespace driftstrip::app {

std::string pdstrip_input(const SolveCase& c, const OffsetTable& t, const MassProperties& mass_hull, const std::string& geometry_file,
                          int sections, std::vector<std::string>* notes) {
  // Records as pdstrip.f90 reads them (list-directed, one READ per line; manual section 21.1). Records 2 to 5 carry
  // no trailing comment (the 2006 code read them in one READ).
  const std::vector<double> speeds = case_speeds(c);
  std::vector<double> lambda;
  for (double r : c.wavelength_over_lpp) lambda.push_back(r * c.lpp_m);
  for (double w : c.omega_rad_s) lambda.push_back(2 * M_PI * c.fluid.g_m_s2 / (w * w));  // deep water
  std::sort(lambda.begin(), lambda.end());
  if (lambda.size() > 200) throw InputError(c.case_path + ": PDStrip takes at most 200 wave lengths, the case has " + std::to_string(lambda.size()));
  if (speeds.size() > 50) throw InputError(c.case_path + ": PDStrip takes at most 50 speeds");
  // The geometry is in the travel frame (the cut at beta), so the mass is too: centre of gravity and inertia
  // turned by -beta about z (docs/conventions.md), which makes the xy product non-zero.
  const double beta = drift_angle_rad(t);
  const MassProperties m = rotate_mass_about_z(mass_hull, -beta);
  const Eigen::Matrix3d& I = m.inertia_about_cog_kg_m2;
  const double mk = m.mass_kg;
  // PDStrip wants squared radii of gyration about G and the mass-averaged products Int (x - xG)(y - yG) dm / m:
  // I_xx / m, and -I_xy / m since I_xy = -Int x y dm.
  std::string o;
  o += "0 t t f\n";  // npres (no pressures), sectionresults, transfer functions, no seaways
  o += fmt::format("driftstrip beta={:g} deg T={:g} m {}\n", t.drift_deg, t.draft_m, t.source).substr(0, 80);
  if (o.back() != '\n') o += "\n";
  o += fmt::format("{:.10g} {:.10g} 0 -1e6 {:.10g}\n", c.fluid.g_m_s2, c.fluid.rho_kg_m3 / 1000.0, -0.5 * t.draft_m);
  o += "7 -90 -60 -30 0 30 60 90\n";
  o += "'" + geometry_file + "'\n";
  o += "f                 one mass record for the whole ship\n";
  o += fmt::format("{:.10g} {:.10g} {:.10g} {:.10g} {:.10g} {:.10g} {:.10g} {:.10g} {:.10g} {:.10g}   mass (t), xG yG zG (travel frame, z "
                   "from the waterline), rx^2 ry^2 rz^2, xy yz xz (m^2)\n",
                   mk / 1000.0, m.cog_m.x(), m.cog_m.y(), m.cog_m.z(), I(0, 0) / mk, I(1, 1) / mk, I(2, 2) / mk,
                   0.0 - I(0, 1) / mk, 0.0 - I(1, 2) / mk, 0.0 - I(0, 2) / mk);  // 0.0 - : no "-0" for a zero product
  for (int i = 0; i < sections; ++i) o += i ? " 0" : "0";
  o += "   flow separation flags, one per section\n";
  o += "0 0               steepness, maximum wave height (linear)\n";
  o += "0                 fins\n0                 sails\n0                 motion-dependent forces\n";
  o += "0 0 0 0 0         suspended weight\n0                 motion points\n";
  o += std::to_string(lambda.size());
  for (double l : lambda) o += fmt::format(" {:.10g}", l);
  o += "   wave lengths (m)\n";
  o += std::to_string(speeds.size());
  for (double u : speeds) o += fmt::format(" {:.10g} f", u);
  o += "   speeds (m/s), transom wetted\n";
  if (notes) {
    notes->push_back("PDStrip computes the wave angles mu = -90 ... 90 in 30-degree steps and 180 - mu: its mu is driftstrip's "
                     "heading chi (0 following, 90 from starboard, 180 head seas; chi = 270 is mu = -90)");
    notes->push_back("PDStrip reads no roll damping coefficient: the case's roll damping (roll_critical_fraction) is not in pdstrip.inp");
    notes->push_back("PDStrip's results are in axes forward, starboard, down with phases on the wave trough: sway, heave, pitch and "
                     "yaw change sign against driftstrip, and every complex amplitude by -1 (PDStrip manual, section 20)");
  }
  return o;
}

}  // namespace driftstrip::app
