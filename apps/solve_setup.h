// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file solve_setup.h
/// Assembling the solver's input for one drift angle from a hull mesh: the cut (slicing), the
/// mass and the restoring data in the travel frame. Shared by `driftstrip solve` and the tests.
#include "geometry/slicing.h"
#include "solver/seakeeping.h"

namespace driftstrip::app {

struct ProblemOptions {
  int stations = 24;
  int panels = 60;
  StationSpacing spacing = StationSpacing::Uniform;
  double rho_kg_m3 = 1025, g_m_s2 = 9.81;
  bool irregular_frequency_removal = true;
  double roll_critical_fraction = 0.05;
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

}  // namespace driftstrip::app
