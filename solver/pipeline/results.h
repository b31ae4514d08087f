// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file results.h
/// The results of a seakeeping case: one table indexed by (drift angle, speed, heading, wave frequency)
/// holding, per wave, the motions in both frames, the exciting forces and the 3D coefficients, beside the
/// per-drift cut and the mass and restoring data. The one thing the writers, the plots and later post-
/// processing (statistics, mean forces, Python) read.
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "geometry/offset_table.h"
#include "solver/seakeeping/seakeeping.h"

namespace driftstrip {

/// What belongs to one drift angle.
struct DriftResult {
  double drift_deg = 0;
  OffsetTable table;              ///< the cut (travel frame)
  std::size_t stations = 0;       ///< stations with a wetted section
  long section_solves = 0;        ///< stations x section frequencies solved
  MassProperties mass_travel;     ///< travel axes, about (0, 0, waterline)
  Matrix5d mass_matrix_travel;    ///< rigid-body mass matrix about the origin, travel axes
  Matrix5d restoring_matrix_travel;
  std::vector<std::string> warnings;  ///< e.g. outside the method's range of validity
  std::string method = "asm";         ///< the drift method that solved it ("asm", "tau"; at 0 deg both are the same)
  /// beta in radians (the table's own for the ASM; the tau method's table is the hull's own cut at 0)
  double drift_rad() const { return drift_deg * M_PI / 180.0; }
  /// Solved by the tau method in a cross-flow (beta != 0): its table is the hull's own cut at 0, not a cut across the
  /// track, and it has no mean wave forces (at beta = 0 either method is the ordinary strip method, with them).
  bool in_cross_flow() const { return method == "tau" && drift_deg != 0.0; }
};

/// Zero-speed natural periods in the hull frame (NaN where a mode has no restoring).
struct NaturalPeriods {
  double heave_s = 0, roll_s = 0, pitch_s = 0;
};

/// The roll damping linearised stochastically in one sea state, at one drift angle and speed (docs/theory.md 8).
struct SeawayLinearisation {
  std::size_t drift = 0, speed = 0;
  double roll_velocity_std_rad_s = 0;  ///< the fixed point sigma of the ship's own roll velocity
  double roll_std_rad = 0;             ///< and of its roll angle
  int evaluations = 0;                 ///< sweeps over the sea's waves it took
  bool converged = false;
};

/// The waves of a case re-solved in one sea state with the roll damping linearised there.
struct SeawaySolution {
  std::vector<ConditionResult> waves;        ///< indexed as SeakeepingResults::at (unweighted headings: as solved)
  std::vector<SeawayLinearisation> roll;     ///< per drift angle and speed
};

/// Every wave of a case. Dimensions, in this order: drift_deg, speed_m_s, heading_deg, omega_rad_s.
class SeakeepingResults {
 public:
  std::vector<double> drift_deg, speed_m_s, heading_deg, omega_rad_s;
  std::vector<DriftResult> drifts;  ///< one per drift_deg
  NaturalPeriods natural_periods;   ///< from the hull's own sections (docs/theory.md section 6)
  Matrix5d mass_matrix_hull = Matrix5d::Zero(), restoring_matrix_hull = Matrix5d::Zero();
  long overtaken = 0;  ///< waves with omega_e < 0, solved at |omega_e| (docs/theory.md section 5)
  long skipped = 0;    ///< waves with |omega_e| below kMinEncounterFrequency
  /// With an amplitude-dependent roll damping and sea states: one per sea state of the case, else empty.
  std::vector<SeawaySolution> seaway_solutions;

  /// Size the table to the four dimensions (every entry unsolved).
  void allocate();
  /// The wave (drift d, speed s, heading h, frequency w), indices into the dimension vectors.
  const ConditionResult& at(std::size_t d, std::size_t s, std::size_t h, std::size_t w) const { return data_[index(d, s, h, w)]; }
  ConditionResult& at(std::size_t d, std::size_t s, std::size_t h, std::size_t w) { return data_[index(d, s, h, w)]; }
  /// Number of waves (the product of the dimensions).
  std::size_t size() const { return data_.size(); }
  /// The waves in the order of `at` (drift slowest, omega fastest): for views without copies (Python).
  const ConditionResult* data() const { return data_.data(); }
  /// The wave as solved in sea state q (seaway_solutions), or as solved in regular waves when there are none.
  const ConditionResult& in_seaway(std::size_t q, std::size_t d, std::size_t s, std::size_t h, std::size_t w) const {
    return q < seaway_solutions.size() ? seaway_solutions[q].waves[index(d, s, h, w)] : at(d, s, h, w);
  }
  /// Flat index of a wave (the order of `at`).
  std::size_t index(std::size_t d, std::size_t s, std::size_t h, std::size_t w) const {
    return ((d * speed_m_s.size() + s) * heading_deg.size() + h) * omega_rad_s.size() + w;
  }

 private:
  std::vector<ConditionResult> data_;
};

}  // namespace driftstrip
