// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file sr108_test_case.h
/// The SR108 case of the pipeline tests (test-only code): meshes/sr108.stl at T 9.5 m with the mass data of the VERES
/// input of the S-175 (meshes/README.md: KG 9.55 m, kxx 8.331 m, kyy = kzz 42 m), 16 stations x 30 panels, 5 % of
/// critical roll damping.
#include <string>

#include "geometry/hydrostatics.h"
#include "geometry/mesh_io.h"
#include "solver/pipeline/seakeeping_case.h"

namespace driftstrip::test {

/// @return the case, without its conditions (speeds, headings, waves)
inline SeakeepingCase sr108_test_case() {
  SeakeepingCase sc;
  sc.mesh = load_mesh(std::string(DRIFTSTRIP_SOURCE_DIR) + "/meshes/sr108.stl").mesh;
  const double zw = 9.5;
  const Hydrostatics h = compute_hydrostatics(*sc.mesh, zw);
  MassProperties mass;
  mass.mass_kg = 1025 * h.volume_m3;
  mass.cog_m = Eigen::Vector3d(h.center_of_buoyancy_m.x(), 0, 9.55 - zw);
  mass.inertia_about_cog_kg_m2 = mass.mass_kg * Eigen::Vector3d(8.331 * 8.331, 42.0 * 42.0, 42.0 * 42.0).asDiagonal().toDenseMatrix();
  sc.waterline_z_m = zw;
  sc.mass_hull = mass;
  sc.sections.stations = 16;
  sc.sections.panels = 30;
  sc.lpp_m = 175;
  sc.roll_damping = std::make_shared<FractionOfCriticalRollDamping>(0.05);
  return sc;
}

}  // namespace driftstrip::test
