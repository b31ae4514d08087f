// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file tau_strip.h
/// The second drift method (docs/theory.md section 11): the hull's own sections, cut across the hull, each in the
/// steady cross-flow of the drift, W = -U sin(beta) along the hull's y, with U cos(beta) along the hull in STF's
/// forward-speed terms; the sections' radiation and diffraction solved in the stream (cross_flow_section.h), the
/// strips summed and the 5-DOF motions solved in hull axes. Beside the ASM of SeakeepingSolver (the hull turned by beta
/// and cut across the track), on the same hull, stations, fluid, mass and roll damping.
#include "solver/seakeeping/seakeeping.h"
#include "solver/section/cross_flow_section.h"

#include <atomic>
#include <memory>
#include <vector>

namespace driftstrip {

/// Solver of the tau strip method for one hull at any drift angle and speed.
class TauStripSolver {
 public:
  /// @param[in] own_cut the problem of the hull's own sections: its table cut at drift 0 (hull axes = its travel axes),
  ///            panels, fluid, mass, hydrostatics and roll damping
  /// @throws std::invalid_argument when the table is not cut at drift 0
  /// @param[in] convective the form of the stream's convective pressure in the sections' forces (cross_flow_section.h)
  explicit TauStripSolver(SeakeepingProblem own_cut, ConvectivePressure convective = ConvectivePressure::Tuck);

  /// One wave. Where the cross-flow vanishes (beta = 0 or U = 0) this is the ordinary strip method itself
  /// (SeakeepingSolver on the same cut, the waves turned into hull axes), so beta = 0 reproduces it exactly.
  /// Waves the ship overtakes (omega_e < 0) are solved as the conjugate problem at |omega_e| (encounter_reversed), as
  /// SeakeepingSolver does.
  /// Safe to call from several threads at once for waves with a cross-flow (U sin(beta) != 0); the others use the
  /// ordinary solver's cache, one thread at a time.
  /// @param[in] drift_deg beta @param[in] speed_m_s U @param[in] heading_deg chi relative to the direction of travel
  /// @param[in] omega_rad_s wave frequency
  /// @return the result (motion_hull primary; motion_travel turned by beta; no mean wave forces)
  ConditionResult solve(double drift_deg, double speed_m_s, double heading_deg, double omega_rad_s);

  /// Section solves in a cross-flow so far (stations x waves).
  long cross_flow_solves() const { return cross_flow_solves_.load(); }

 private:
  SeakeepingProblem p_;
  ConvectivePressure convective_;
  SeakeepingSolver ordinary_;  ///< the ordinary strip method on the same cut (W = 0)
  std::unique_ptr<StripHull> strip_hull_;
  Matrix5d mass_, restoring_;  ///< hull axes, about the origin
  std::atomic<long> cross_flow_solves_{0};
};

/// Travel-frame components of a hull-frame 5-vector: v_travel = R(-beta) v_hull for (surge, sway) and (roll, pitch)
/// (the inverse of travel_to_hull, frames.h). @param[in] v_hull @param[in] beta_rad @param[in] surge_hull the hull-frame
/// surge of the same point (the rigid surge is not solved)
Vector5cd hull_to_travel(const Vector5cd& v_hull, double beta_rad, Complex surge_hull = 0.0);

}  // namespace driftstrip
