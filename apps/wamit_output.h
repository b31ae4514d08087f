// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file wamit_output.h
/// Results in the numeric output formats of WAMIT (v7 manual, chapter 4), so that OpenFAST's HydroDyn,
/// WEC-Sim's BEMIO and BEMRosetta read driftstrip's coefficients (docs/formats.md#wamit-files).
#include <filesystem>
#include <string>
#include <vector>

#include "solver/seakeeping/seakeeping.h"

namespace driftstrip::app {

/// One drift angle and one speed: the file set ROOT.1, .3, .4, .hst, .frc.
struct WamitSet {
  Fluid fluid;
  MassProperties mass;  ///< travel axes, about (0, 0, waterline)
  Matrix5d restoring;   ///< hydrostatic and gravitational restoring, travel axes (sway..yaw)
  std::vector<const ConditionResult*> waves;  ///< every solved wave of this drift angle and speed
};

/// WAMIT's mode number of driftstrip's mode j (0 sway .. 4 yaw): 2 .. 6 (1 is surge, not solved).
constexpr int wamit_mode(int j) { return j + 2; }

/// Write ROOT.1 (added mass and damping per encounter period), ROOT.3 (exciting forces per wave period and
/// heading), ROOT.4 (motions of the origin), ROOT.hst (restoring) and ROOT.frc (alternative form 2: density,
/// centre of gravity, mass matrix), nondimensional with ULEN = 1, no header lines (OpenFAST reads none).
/// @param[in] dir folder (exists) @param[in] root file name without ending @param[in] set the data
void write_wamit(const std::filesystem::path& dir, const std::string& root, const WamitSet& set);

}  // namespace driftstrip::app
