// SPDX-License-Identifier: GPL-3.0-or-later
#include "apps/solve_setup.h"

#include <cmath>

namespace driftstrip::app {

MassProperties case_mass_properties(const SolveCase& c, double volume, const Eigen::Vector3d& cob) {
  MassProperties mh;
  mh.mass_kg = c.mass_kg.value_or(c.fluid.rho_kg_m3 * volume);
  mh.cog_m = Eigen::Vector3d(c.lcg_m.value_or(cob.x()), 0.0, c.kg_m - c.draft_m);  // z_G from the waterline
  const Eigen::Vector3d& k = c.radius_of_gyration_m;
  mh.inertia_about_cog_kg_m2 = mh.mass_kg * k.cwiseProduct(k).asDiagonal().toDenseMatrix();
  // I_ij = Int (|r|^2 delta_ij - r_i r_j) dm: the off-diagonal entries are minus the products
  mh.inertia_about_cog_kg_m2(0, 1) = mh.inertia_about_cog_kg_m2(1, 0) = -c.products_of_inertia_kg_m2.x();
  mh.inertia_about_cog_kg_m2(0, 2) = mh.inertia_about_cog_kg_m2(2, 0) = -c.products_of_inertia_kg_m2.y();
  mh.inertia_about_cog_kg_m2(1, 2) = mh.inertia_about_cog_kg_m2(2, 1) = -c.products_of_inertia_kg_m2.z();
  return mh;
}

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
  p.roll_damping = opt.roll_damping;
  p.lpp_m = opt.lpp_m;
  return p;
}

HydrostaticData rotate_hydrostatic_data(const HydrostaticData& h, double psi) {
  const Eigen::Matrix2d r = Eigen::Rotation2Dd(psi).toRotationMatrix();
  HydrostaticData o = h;
  const Eigen::Vector2d m1 = r * Eigen::Vector2d(h.int_x_dA_m3, h.int_y_dA_m3);
  Eigen::Matrix2d m2;
  m2 << h.int_x2_dA_m4, h.int_xy_dA_m4, h.int_xy_dA_m4, h.int_y2_dA_m4;
  m2 = r * m2 * r.transpose();
  o.int_x_dA_m3 = m1.x();
  o.int_y_dA_m3 = m1.y();
  o.int_x2_dA_m4 = m2(0, 0);
  o.int_xy_dA_m4 = m2(0, 1);
  o.int_y2_dA_m4 = m2(1, 1);
  const Eigen::Vector2d b = r * h.centre_of_buoyancy_m.head<2>();
  o.centre_of_buoyancy_m.head<2>() = b;
  return o;
}

namespace {
std::vector<StripStation> raw_stations(const OffsetTable& t) {
  std::vector<StripStation> out;
  for (const auto& s : t.stations) {
    StripStation st;
    st.x_m = s.x_m;
    st.weight_m = s.dx_m;
    for (const auto& p : s.pieces)
      if (!p.submerged) st.geometry.pieces.push_back(SectionContour{p.points});
    out.push_back(std::move(st));
  }
  return out;
}
}  // namespace

HydrostaticData table_hydrostatics_hull(const OffsetTable& t, double rho, double g) {
  const HydrostaticData travel = hydrostatics_from_stations(raw_stations(t), rho, g);
  return rotate_hydrostatic_data(travel, t.drift_deg * M_PI / 180.0);
}

SeakeepingProblem make_problem(const OffsetTable& table, const MassProperties& mass_hull, const ProblemOptions& opt) {
  const double beta = table.drift_deg * M_PI / 180.0;
  SeakeepingProblem p;
  p.table = table;
  p.panels = opt.panels;
  p.bem.rho_kg_m3 = opt.rho_kg_m3;
  p.bem.g_m_s2 = opt.g_m_s2;
  p.bem.remove_irregular_frequencies = opt.irregular_frequency_removal;
  p.mass_travel = rotate_mass_about_z(mass_hull, -beta);
  p.hydro_travel = hydrostatics_from_stations(raw_stations(table), opt.rho_kg_m3, opt.g_m_s2);
  p.roll_damping = opt.roll_damping;
  p.lpp_m = opt.lpp_m;
  return p;
}

}  // namespace driftstrip::app
