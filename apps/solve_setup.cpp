// SPDX-License-Identifier: GPL-3.0-or-later
#include "apps/solve_setup.h"

#include <cmath>

namespace driftstrip::app {

SeakeepingProblem make_problem(const TriangleMesh& mesh, double zw, double drift_deg, const MassProperties& mass_hull,
                               const ProblemOptions& opt) {
  const double beta = drift_deg * M_PI / 180.0;
  SlicingOptions so;
  so.drift_deg = drift_deg;
  so.waterline_z_m = zw;
  so.stations = opt.stations;
  so.spacing = opt.spacing;
  so.source = opt.source;
  SeakeepingProblem p;
  p.table = slice_hull(mesh, so);
  p.panels = opt.panels;
  p.bem.rho_kg_m3 = opt.rho_kg_m3;
  p.bem.g_m_s2 = opt.g_m_s2;
  p.bem.remove_irregular_frequencies = opt.irregular_frequency_removal;
  p.mass_travel = rotate_mass_about_z(mass_hull, -beta);
  // Hydrostatics of the hull turned into the travel frame; that this equals the rotated tensors
  // is tested (tests/solver/seakeeping_test.cpp).
  HydrostaticsOptions ho;
  ho.rho_kg_m3 = opt.rho_kg_m3;
  p.hydro_travel = hydrostatic_data(compute_hydrostatics(rotate_about_z(mesh, -beta), zw, ho), opt.rho_kg_m3, opt.g_m_s2);
  p.roll_critical_fraction = opt.roll_critical_fraction;
  p.lpp_m = opt.lpp_m;
  return p;
}

}  // namespace driftstrip::app
