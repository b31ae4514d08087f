// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file solve_outputs.h
/// The files of `driftstrip solve` from the SeakeepingResults: the CSV tables, summary.json and README.txt
/// (the plots: solve_report.h; WAMIT: wamit_output.h). docs/formats.md#solve-outputs.
#include <filesystem>
#include <nlohmann/json.hpp>

#include "apps/solve_report.h"
#include "apps/solve_setup.h"

namespace driftstrip::app {

/// raos.csv, excitation.csv and coefficients.csv into `dir`; a note on standard error for each skipped wave.
void write_tables(const SeakeepingResults& res, const SolveReport& scales, const std::filesystem::path& dir);

/// roll_damping.csv: per drift angle, speed, heading and wave the hull-frame roll damping the motions used: the
/// potential (strip theory) part, the added (viscous) model's part, B44_hat = B44 / (rho V B^2) sqrt(B / (2 g)) and the
/// equivalent fraction of critical B44 / (2 sqrt(C44 (M44 + A44))).
void write_roll_damping(const SeakeepingResults& res, const PreparedCase& pc, const SolveCase& c, const std::filesystem::path& dir);

/// statistics.csv: the statistics of every motion in every sea state of the case (seaway_statistics), warnings on
/// standard error.
void write_statistics(const SeakeepingResults& res, const SolveCase& c, const std::filesystem::path& dir);

/// WAMIT files wamit/betaB_fnFN.* for every drift angle and speed into `dir`.
void write_wamit_sets(const SeakeepingResults& res, const SeakeepingCase& sc, const std::filesystem::path& dir);

/// summary.json: inputs, hydrostatics, mass and restoring, natural periods, per drift angle, counts, files.
nlohmann::json summary_json(const SolveCase& c, const PreparedCase& pc, const SeakeepingResults& res);

/// README.txt beside the results. @param[in] summary summary_json @param[in] c case
std::string folder_readme(const SolveCase& c, const nlohmann::json& summary);

}  // namespace driftstrip::app
