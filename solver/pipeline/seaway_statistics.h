// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file seaway_statistics.h
/// Significant motions of a solved case in sea states: the responses of SeakeepingResults integrated over the wave
/// frequency with a spectrum (response_statistics.h), long-crested at one of the case's headings or short-crested over
/// its headings with a spreading function (trapezoid weights D(chi - chi_main) d chi on the periodic heading grid).
#include <memory>
#include <string>
#include <vector>

#include "solver/pipeline/results.h"
#include "solver/waves/response_statistics.h"

namespace driftstrip {

/// A sea state.
struct Seaway {
  std::string name;
  std::shared_ptr<const WaveSpectrum> spectrum;
  std::shared_ptr<const DirectionalSpreading> spreading;  ///< null: long-crested
  double main_heading_deg = 180;  ///< where the waves travel, from the direction of travel (conventions)
};

/// The statistics of one response in one sea state.
struct SeawayResponse {
  std::size_t drift = 0, speed = 0, seaway = 0;  ///< indices into the results' dimensions and the seaways
  bool hull_frame = false;
  int mode = 0;  ///< 0 sway .. 4 yaw (motions at the centre of gravity)
  ResponseStatistics stats;
};

/// The statistics of every motion of every drift angle and speed in every sea state.
/// @param[in] r results (its omega grid is the integration grid) @param[in] seaways sea states @param[in] fluid gravity
/// @param[out] warnings energy of a spectrum outside the computed frequencies (> 1 %), spreading outside the headings
/// @throws std::invalid_argument for a long-crested main heading that is not one of the results' headings
std::vector<SeawayResponse> seaway_statistics(const SeakeepingResults& r, const std::vector<Seaway>& seaways, const Fluid& fluid,
                                              std::vector<std::string>* warnings);

}  // namespace driftstrip
