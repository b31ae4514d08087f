// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file seakeeping_case.h
/// The whole pipeline of a case in the library: hull -> per drift angle (cut, sections, solver) -> per
/// speed, heading and wave -> SeakeepingResults, callable without the command line (the benchmarks, the
/// physics tests and the program all call it). Only reporting (progress, notes) goes back to the caller.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "geometry/slicing.h"
#include "solver/pipeline/results.h"
#include "solver/pipeline/seaway_statistics.h"
#include "solver/motions/roll_damping.h"
#include "solver/section/cross_flow_section.h"
#include "solver/waves/waves.h"

namespace driftstrip {

/// How the hull is cut into sections.
struct SectionSettings {
  int stations = 24;  ///< over the wetted length (mesh hulls; a table has its own)
  int panels = 60;    ///< per station
  StationSpacing spacing = StationSpacing::Uniform;
  bool irregular_frequency_removal = true;
  int frequency_grid = 36;  ///< SeakeepingProblem::frequency_grid
  bool beam_sea_drift_forces = true;  ///< SeakeepingProblem::beam_sea_drift_forces
};

/// How the drift enters the strips (docs/theory.md sections 3 and 11).
enum class DriftMethod {
  Asm,  ///< the Alternative Strip Method: the hull turned by beta and cut across its track
  Tau,  ///< the hull's own sections in the cross-flow U sin(beta) (TauStripSolver)
};
/// @return "asm" or "tau"
inline const char* drift_method_name(DriftMethod m) { return m == DriftMethod::Tau ? "tau" : "asm"; }

/// A seakeeping case: the ship, the water and the conditions.
struct SeakeepingCase {
  /// The hull: a mesh in the design frame, cut at every drift angle, with its waterline z (= the draft
  /// above the baseline) ...
  std::optional<TriangleMesh> mesh;
  double waterline_z_m = 0;
  /// ... or one offset table, solved at its own drift angle.
  std::optional<OffsetTable> table;
  std::string source;  ///< recorded in the cuts
  double lpp_m = 0;    ///< for the Froude number and lambda / L
  Fluid fluid;
  MassProperties mass_hull;    ///< hull axes, about (0, 0, waterline)
  HydrostaticData hydro_hull;  ///< hull axes, about (0, 0, waterline)
  SectionSettings sections;
  std::shared_ptr<const RollDampingModel> roll_damping;  ///< null: none
  RollAmplitudeRule roll_amplitude;                      ///< for an amplitude-dependent roll damping
  /// Sea states in which an amplitude-dependent roll damping is linearised stochastically (SeakeepingResults::
  /// seaway_solutions); the statistics themselves are seaway_statistics'.
  std::vector<Seaway> seaways;
  std::vector<double> drift_deg{0.0}, speed_m_s, heading_deg{180.0}, omega_rad_s;
  int threads = 1;  ///< section solves; the results are identical for any number
  /// The drift method of the drift angles other than 0 (at 0 both are the ordinary strip method). Tau needs a mesh.
  DriftMethod drift_method = DriftMethod::Asm;
  /// The tau method's form of the stream's convective pressure (cross_flow_section.h): Tuck's theorem, or direct.
  ConvectivePressure tau_convective = ConvectivePressure::Tuck;
};

/// What the pipeline tells its caller while it runs (all optional).
struct PipelineHooks {
  std::function<void(long done, long total)> progress;  ///< after each wave
  std::function<bool()> cancel;                         ///< polled; true: throw Cancelled
  std::function<void(const DriftResult&)> cut;          ///< after each drift angle's cut (offsets, notes)
};

/// The problem of one drift angle: the cut (the mesh rotated once), the travel-frame mass and hydrostatics.
/// @param[in] c case @param[in] drift_deg beta (ignored for a table, which has its own)
/// @throws InputError for a cut that cannot be made
SeakeepingProblem make_problem(const SeakeepingCase& c, double drift_deg);

/// Waterplane and volume data of an offset table in hull axes (the table's travel-frame moments turned
/// back by its drift angle; the stations by the midpoint rule, station_hydrostatics.h).
HydrostaticData table_hydrostatics_hull(const OffsetTable& table, const Fluid& fluid);

/// Zero-speed natural periods of heave, roll and pitch of the ship's own (hull-frame) modes, by fixed-point
/// iteration on omega = sqrt(C / (M + A(omega))), the travel-frame added mass turned into hull axes.
/// @param[in] solver the solver of one cut @param[in] m hull-frame mass matrix @param[in] c hull-frame restoring
NaturalPeriods natural_periods(SeakeepingSolver& solver, const Matrix5d& m, const Matrix5d& c);

/// The stochastic linearisation of the roll damping in one sea state at one drift angle and speed: the fixed point
/// sigma = std(roll velocity)(B44(sigma)) over the sea's weighted headings (fixed_point.h), the waves re-solved at it
/// written into `waves` (indexed as SeakeepingResults::at). The solver's roll amplitude rule is restored.
/// @param[in] weights seaway_heading_weights of the sea @param[in] d drift index @param[in] s speed index
SeawayLinearisation linearise_roll_in_seaway(SeakeepingSolver& solver, const SeakeepingResults& r, const Seaway& sea,
                                             const std::vector<double>& weights, std::size_t d, std::size_t s, const Fluid& fluid,
                                             std::vector<ConditionResult>& waves);

/// Solve every wave of a case. @throws Cancelled when hooks.cancel asks, InputError for bad geometry
SeakeepingResults solve_case(const SeakeepingCase& c, const PipelineHooks& hooks = {});

/// Largest waterline breadth across the track over the length along it for which the drift results are in
/// the method's range (docs/theory.md section 6).
inline constexpr double kMaxTravelBreadthRatio = 1.0 / 3.0;

/// The cut hull's waterline breadth across the track over its length along it.
double travel_breadth_ratio(const OffsetTable& table);

}  // namespace driftstrip
