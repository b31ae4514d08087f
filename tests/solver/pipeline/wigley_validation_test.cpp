// SPDX-License-Identifier: GPL-3.0-or-later
// Wigley hulls in head seas against Journee (1992), "Experiments and calculations on four Wigley
// hull forms", TU Delft report 909 (Tables 8-III and 10; docs/references.md), as transcribed
// second hand. Strip theory lands within 10-20 % of these model tests at the peaks;
// the band asserted is 15 % of the measured value plus 0.02 (the table gives two digits).
// The point-by-point comparison is in docs/validation.md.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>

#include "solver/pipeline/seakeeping_case.h"
#include "geometry/hydrostatics.h"
#include "geometry/mesh_io.h"

namespace driftstrip {
namespace {

struct Measured {
  double fn, lambda_over_l, heave, pitch;  ///< heave z/A; pitch theta'' = theta L / (2 pi A); NaN: not measured
};

/// Heave and pitch of a Journee Wigley model in head seas through the whole pipeline.
std::pair<double, double> wigley_head_seas(const std::string& mesh_file, double fn, double lambda_over_l) {
  const double T = 0.1875, L = 3.0, g = 9.81;
  static std::map<std::string, std::unique_ptr<SeakeepingSolver>> solvers;
  auto& s = solvers[mesh_file];
  if (!s) {
    const TriangleMesh mesh = load_mesh(std::string(DRIFTSTRIP_SOURCE_DIR) + "/meshes/" + mesh_file).mesh;
    const Hydrostatics h = compute_hydrostatics(mesh, T);
    // Journee 1992 Table 1: fresh water, k_yy = 0.25 L, KG = 0.170 m (model III; used for I too,
    // which only shifts the small V(z_B - z_G) part of the pitch restoring).
    MassProperties m;
    m.mass_kg = 1000 * h.volume_m3;
    m.cog_m = Eigen::Vector3d(0, 0, 0.170 - T);
    m.inertia_about_cog_kg_m2 = m.mass_kg * Eigen::Vector3d(0.01, 0.75 * 0.75, 0.75 * 0.75).asDiagonal().toDenseMatrix();
    SeakeepingCase sc;
    sc.mesh = mesh;
    sc.waterline_z_m = T;
    sc.mass_hull = m;
    sc.lpp_m = L;
    sc.fluid.rho_kg_m3 = 1000;
    sc.roll_damping = nullptr;  // head seas: roll is not excited on a symmetric hull
    sc.sections.stations = 24;
    sc.sections.panels = 40;
    s = std::make_unique<SeakeepingSolver>(make_problem(sc, 0.0));
  }
  const double w = std::sqrt(g * 2 * M_PI / (lambda_over_l * L));
  const ConditionResult c = s->solve(fn * std::sqrt(g * L), 180, w);
  EXPECT_TRUE(c.solved);
  return {std::abs(c.motion_hull(1)), std::abs(c.motion_hull(3)) / c.wave_number_1_m / lambda_over_l};
}

void compare(const std::string& mesh, const std::vector<Measured>& data) {
  for (const auto& d : data) {
    const auto [heave, pitch] = wigley_head_seas(mesh, d.fn, d.lambda_over_l);
    std::printf("%s Fn %.1f lambda/L %.3f: heave %.3f (measured %.2f)", mesh.c_str(), d.fn, d.lambda_over_l, heave, d.heave);
    if (!std::isnan(d.pitch)) std::printf(", pitch'' %.3f (measured %.2f)", pitch, d.pitch);
    std::printf("\n");
    EXPECT_NEAR(heave, d.heave, 0.15 * d.heave + 0.02) << mesh << " Fn " << d.fn << " lambda/L " << d.lambda_over_l;
    if (!std::isnan(d.pitch)) {
      EXPECT_NEAR(pitch, d.pitch, 0.15 * d.pitch + 0.02) << mesh << " Fn " << d.fn << " lambda/L " << d.lambda_over_l;
    }
  }
}

TEST(WigleyValidation, ModelIIIHeadSeasAgainstJournee1992) {
  const double nan = NAN;
  compare("wigley3.stl", {// Table 10, zero speed (heave, pitch'')
                          {0.0, 1.0, 0.29, 0.57},
                          {0.0, 1.5, 0.57, 0.57},
                          {0.0, 2.0, 0.74, 0.50},
                          // Table 8-III, heave with speed
                          {0.2, 1.25, 0.71, nan},
                          {0.2, 1.5, 0.81, nan},
                          {0.2, 2.0, 0.90, nan},
                          {0.3, 1.25, 1.28, nan},
                          {0.3, 1.384, 1.11, nan},
                          {0.3, 1.5, 1.01, nan},
                          {0.3, 2.0, 0.99, nan}});
}

TEST(WigleyValidation, ModelIHeaveResonanceAtFn03) {
  // Journee (1992) model I, Fn 0.3, lambda/L 1.25: heave 2.52 (near the heave-pitch resonance).
  compare("wigley1.stl", {{0.3, 1.25, 2.52, NAN}});
}

}  // namespace
}  // namespace driftstrip
