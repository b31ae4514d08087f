// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file solve_outputs.h
/// The files of `driftstrip solve` from the SeakeepingResults: the CSV tables, summary.json and README.txt
/// (the plots: solve_report.h; WAMIT: wamit_output.h). docs/formats.md#solve-outputs.
#include <filesystem>
#include <functional>
#include <utility>

#include "geometry/svg.h"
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

/// drift_forces.csv: the mean second-order wave forces per A^2 where a method applies (docs/formats.md#solve-outputs),
/// travel and hull frames, with sigma = F / (rho g A^2 B^2 / L) and N / (rho g A^2 B^2). @return rows written
std::size_t write_drift_forces(const SeakeepingResults& res, const PreparedCase& pc, const SolveCase& c, const std::filesystem::path& dir);

/// plots/drift_force_*.svg: the nondimensional mean forces against lambda / L, one curve per drift angle, per heading,
/// speed and method where one applies. @return the plots (file relative to dir, caption)
std::vector<std::pair<std::string, std::string>> write_drift_force_plots(const SeakeepingResults& res, const PreparedCase& pc,
                                                                         const SolveCase& c, const std::filesystem::path& dir);

/// The roll damping's components stacked against the frequency as Ikeda's papers draw them: the wave part, then
/// each component added on top (each curve the sum of those above it in the legend); those adding nothing are
/// left out. @param[in] omega frequencies (sorted) @param[in] potential wave part at each @param[in] parts the
/// model's components at each @param[in] hat the nondimensional B44_hat of a B44
LinePlot roll_damping_stack_plot(const std::string& title, const std::vector<double>& omega, const std::vector<double>& potential,
                                 const std::vector<RollDampingParts>& parts, const std::function<double(double)>& hat);

/// plots/roll_damping_beta*_fn*.svg: the stacked components at the heading nearest beam seas per drift angle and
/// speed, against |omega_e|. @return the plots (file relative to dir, caption)
std::vector<std::pair<std::string, std::string>> write_roll_damping_plots(const SeakeepingResults& res, const PreparedCase& pc,
                                                                          const SolveCase& c, const std::filesystem::path& dir);

/// statistics.csv: the statistics of every motion in every sea state of the case (seaway_statistics), warnings on
/// standard error.
void write_statistics(const SeakeepingResults& res, const SolveCase& c, const std::filesystem::path& dir);

/// WAMIT files wamit/betaB_fnFN.* for every drift angle and speed into `dir`.
void write_wamit_sets(const SeakeepingResults& res, const SeakeepingCase& sc, const std::filesystem::path& dir);

/// drift_methods.csv: the motions of the drift methods of a case side by side (method, drift, heading, speed, wave,
/// frame, mode, amplitude, phase, nondimensional amplitude), and with plots one figure per speed, heading and mode of
/// the hull-frame amplitudes against lambda / L, a curve per method and drift angle (docs/formats.md#solve-outputs).
/// @param[in] sets (method name, its results), the same dimensions @param[in] report the scales (fluid, Lpp)
/// @return the figures written (file, caption)
std::vector<std::pair<std::string, std::string>> write_drift_method_comparison(
    const std::vector<std::pair<std::string, const SeakeepingResults*>>& sets, const SolveReport& report,
    const std::filesystem::path& dir, bool plots);

/// summary.json: inputs, hydrostatics, mass and restoring, natural periods, per drift angle, counts, files.
nlohmann::json summary_json(const SolveCase& c, const PreparedCase& pc, const SeakeepingResults& res);

/// README.txt beside the results. @param[in] summary summary_json @param[in] c case
std::string folder_readme(const SolveCase& c, const nlohmann::json& summary);

}  // namespace driftstrip::app
