// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file solve_setup.h
/// Assembling the solver's input for one drift angle from a hull mesh: the cut (slicing), the
/// mass and the restoring data in the travel frame. Shared by `driftstrip solve` and the tests.
#include "apps/case_file.h"
#include "geometry/slicing.h"
#include "solver/seakeeping.h"
#include "solver/station_hydrostatics.h"

namespace driftstrip::app {

/// The mass properties of a case in hull axes about (0, 0, waterline): the mass (rho V unless given), the
/// centre of gravity (LCG, default the LCB; KG above the baseline) and the inertia tensor from the radii of
/// gyration and the products of inertia about G.
/// @param[in] c case @param[in] volume_m3 displaced volume @param[in] cob_m centre of buoyancy, hull axes, z from the waterline
MassProperties case_mass_properties(const SolveCase& c, double volume_m3, const Eigen::Vector3d& cob_m);

struct ProblemOptions {
  int stations = 24;
  int panels = 60;
  StationSpacing spacing = StationSpacing::Uniform;
  double rho_kg_m3 = 1025, g_m_s2 = 9.81;
  bool irregular_frequency_removal = true;
  std::shared_ptr<const RollDampingModel> roll_damping = std::make_shared<FractionOfCriticalRollDamping>(0.05);
  double lpp_m = 0;
  std::string source;
};

/// @param[in] mesh hull in the design frame
/// @param[in] waterline_z_m waterline in the mesh frame
/// @param[in] drift_deg beta
/// @param[in] mass_hull mass properties in hull axes about (0, 0, waterline)
/// @param[in] opt stations, panels, fluid
SeakeepingProblem make_problem(const TriangleMesh& mesh, double waterline_z_m, double drift_deg, const MassProperties& mass_hull,
                               const ProblemOptions& opt);

/// The same for a hull given by an offset table (cut at its own drift angle): the waterplane and
/// volume come from the stations (midpoint rule, station_hydrostatics.h).
/// @param[in] table offset table, travel frame
/// @param[in] mass_hull mass properties in hull axes about (0, 0, waterline)
/// @param[in] opt panels, fluid (stations and spacing are the table's)
SeakeepingProblem make_problem(const OffsetTable& table, const MassProperties& mass_hull, const ProblemOptions& opt);

/// Waterplane and volume data of an offset table in hull axes (the table's travel-frame moments
/// turned back by its drift angle).
HydrostaticData table_hydrostatics_hull(const OffsetTable& table, double rho_kg_m3, double g_m_s2);

/// Turn waterplane and volume data by psi about z (moments as vectors and tensors).
HydrostaticData rotate_hydrostatic_data(const HydrostaticData& h, double psi_rad);

}  // namespace driftstrip::app
