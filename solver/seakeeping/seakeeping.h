// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file seakeeping.h
/// The staged pipeline for one drift angle: offset table (travel frame) -> panel sections ->
/// section solutions per encounter frequency (cached) -> STF strip coefficients and exciting
/// forces -> 5-DOF motions in the travel frame and, rotated, in the hull frame (docs/theory.md).
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/hydrostatics.h"
#include "geometry/offset_table.h"
#include "solver/motions/modes.h"
#include "solver/motions/frames.h"
#include "solver/motions/motions.h"
#include "solver/motions/roll_damping.h"
#include "solver/strip/strip.h"

namespace driftstrip {

/// Everything fixed for one drift angle.
struct SeakeepingProblem {
  OffsetTable table;             ///< cut at drift_deg, travel frame
  int panels = 60;               ///< panels per station (shared out between pieces)
  BemOptions bem;                ///< density, gravity, irregular-frequency removal
  MassProperties mass_travel;    ///< about the origin, travel axes
  HydrostaticData hydro_travel;  ///< waterplane and volume, travel axes
  /// The additional (viscous) roll damping (roll_damping.h); null: none.
  std::shared_ptr<const RollDampingModel> roll_damping = std::make_shared<FractionOfCriticalRollDamping>(0.05);
  /// The roll amplitude an amplitude-dependent roll-damping model is evaluated at (fixed, or iterated per wave).
  RollAmplitudeRule roll_amplitude;
  double lpp_m = 0;  ///< for lambda/L
  bool transom_terms = true;
  /// Section solutions on a grid of this many encounter frequencies (graded towards the low ones),
  /// interpolated between them, when a precompute asks for more distinct frequencies than that
  /// (0: always solve directly).
  int frequency_grid = 36;
  /// Solve the sections' beam-sea diffraction with their radiation, for the mean lateral drift force in beam seas
  /// (ConditionResult::mean_forces; docs/theory.md section 9): two more right-hand sides per section solve.
  bool beam_sea_drift_forces = true;
};

/// Mean (second-order) wave forces of one wave per A^2, travel axes, about the origin (docs/theory.md section 9).
struct MeanWaveForces {
  bool lateral = false;   ///< the beam-sea far-field strip method applies (waves across the track: heading 90 or 270)
  double sway_n_m2 = 0;   ///< mean lateral force along the travel y (N per m^2 of wave amplitude squared)
  double yaw_n_m_m2 = 0;  ///< mean yaw moment about the origin (N m / m^2)
  bool added_resistance = false;   ///< the radiated-energy method applies (waves from ahead: 90 < chi < 270)
  double added_resistance_n_m2 = 0;  ///< R_aw, against the direction of travel (N / m^2)
  /// The short-wave limit of the mean force (F_x, F_y, M_z) per A^2 at this heading (frequency independent).
  Eigen::Vector3d short_wave = Eigen::Vector3d::Zero();
  /// At zero speed, any heading: (F_x, F_y, M_z about the origin) per A^2, travel axes, from Maruo's far-field balance
  /// with the slender-body far field of the strips (docs/theory.md section 9).
  bool far_field = false;
  Eigen::Vector3d far_field_force = Eigen::Vector3d::Zero();
};

/// Thrown by SeakeepingSolver::precompute when its cancel callback asks to stop.
struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("cancelled") {}
};

/// Results for one wave.
struct ConditionResult {
  double drift_deg = 0, heading_deg = 0, speed_m_s = 0, froude = 0;
  double omega_rad_s = 0, omega_e_rad_s = 0, wave_number_1_m = 0, wavelength_over_lpp = 0;
  bool solved = false;                 ///< false: skipped (see note)
  /// The ship overtakes the waves (omega - k U cos chi < 0): omega_e_rad_s holds |omega_e| and every complex
  /// amplitude is conjugated, so that Re(x e^{i |omega_e| t}) is the response (docs/theory.md, following seas).
  bool encounter_reversed = false;
  std::string note;                    ///< why it was skipped, or a warning
  Vector5cd motion_travel;             ///< at the centre of gravity, travel axes, per unit A (rad/m for rotations)
  Vector5cd motion_hull;               ///< the same in hull axes
  Vector5cd force_travel, force_hull;  ///< exciting forces/moments about the origin per unit A
  Vector5cd froude_krylov_travel, diffraction_travel;
  Matrix5d added_mass, damping;  ///< 3D, travel axes, about the origin (damping without the roll addition)
  MeanWaveForces mean_forces;          ///< mean second-order forces where a method applies
  double added_roll_damping = 0;       ///< hull-frame B44 the roll-damping model added (N m s)
  RollDampingParts roll_damping_parts;  ///< the same by component
  /// Amplitude of the ship's own roll the model was evaluated at (rad; 0 when it was not needed and no wave
  /// amplitude was given), the number of motion solves it took and whether the iteration converged.
  double roll_amplitude_rad = 0;
  int roll_iterations = 0;
  bool roll_converged = true;
};

/// Waterplane and volume data about (0, 0, waterline) from mesh hydrostatics (which are in the
/// design frame, z from the baseline).
HydrostaticData hydrostatic_data(const Hydrostatics& h, double rho_kg_m3, double g_m_s2);

/// Encounter frequency from hull-frame quantities: ship velocity (u, v) in hull axes (v to
/// port) and wave direction chi_hull relative to the hull x axis. Equals omega - k U cos(chi)
/// with chi = chi_hull - beta (docs/theory.md).
double encounter_frequency_hull(double omega, double k, double u, double v, double chi_hull);

/// Solver for one drift angle, with the section solutions cached per encounter frequency, so
/// that many speeds and headings at the same omega_e (e.g. all speeds in beam seas) solve each
/// section once.
class SeakeepingSolver {
 public:
  explicit SeakeepingSolver(SeakeepingProblem problem);
  /// Solve one wave. @param[in] speed_m_s U @param[in] heading_deg chi @param[in] omega_rad_s omega
  ConditionResult solve(double speed_m_s, double heading_deg, double omega_rad_s);
  /// The same, safe to call from several threads at once once precompute has covered the wave's |omega_e| (its
  /// sections cached or inside the frequency grid): the interpolation goes to the caller's scratch. A wave that would
  /// need a section solve is not solved: std::nullopt, for the caller to solve() it on one thread.
  std::optional<ConditionResult> solve_concurrently(double speed_m_s, double heading_deg, double omega_rad_s,
                                                    std::vector<RadiationSolution>& scratch) const;
  /// Solve every station at each of these encounter frequencies (those not yet cached) on
  /// `threads` threads. With more distinct frequencies than problem.frequency_grid, the sections
  /// are solved on a uniform grid of that many frequencies spanning them, and later requests are
  /// interpolated from it (docs/theory.md section 2). Each (station, frequency) pair is an independent task written to its own
  /// slot, so the results are bit-identical for any number of threads.
  /// @param[in] omega_e_rad_s encounter frequencies (negative ones are solved at their absolute value; those
  ///            with |omega_e| < kMinEncounterFrequency are left out)
  /// @param[in] threads worker threads (>= 1)
  /// @param[in] cancel polled between section solves; when it returns true the sweep stops and
  ///            throws Cancelled (nothing is cached from it)
  void precompute(const std::vector<double>& omega_e_rad_s, int threads, const std::function<bool()>& cancel = {});
  /// The threads of the single-frequency section sweeps that coefficients(..., true) and sections_at may start
  /// (results identical for any number).
  void set_threads(int threads) { threads_ = std::max(1, threads); }
  /// Whether coefficients(omega_e, speed, false) interpolates on the frequency grid (no section solve).
  bool interpolates_at(double omega_e) const { return grid_.size() >= 4 && omega_e >= grid_.front() && omega_e <= grid_.back(); }
  /// 3D added mass and damping (travel axes) at an encounter frequency and speed.
  /// @param[in] direct solve the sections at omega_e (cached) rather than interpolate them from the frequency grid
  StripCoefficients coefficients(double omega_e_rad_s, double speed_m_s, bool direct = false);
  /// The roll amplitude rule of later solves (a sea state's stochastic linearisation, say).
  void set_roll_amplitude_rule(const RollAmplitudeRule& rule) { p_.roll_amplitude = rule; }
  const RollAmplitudeRule& roll_amplitude_rule() const { return p_.roll_amplitude; }
  /// What a roll-damping model sees of this ship at one encounter frequency and speed: the hull-frame roll restoring,
  /// inertia, added inertia and potential damping from the strips' coefficients at omega_e (roll_damping.h).
  RollDampingContext roll_damping_context(const StripCoefficients& coef, double omega_e_rad_s, double speed_m_s) const;
  /// Section solves so far (stations x distinct omega_e).
  long section_solves() const { return section_solves_; }
  const std::vector<StripStation>& stations() const { return stations_; }
  const Matrix5d& mass_matrix() const { return mass_; }
  const Matrix5d& restoring_matrix() const { return restoring_; }
  /// The drift angle of the cut (rad), the table's drift_deg converted once.
  double drift_rad() const { return drift_rad_; }

 private:
  /// Section solutions at omega_e: cached direct or grid solves, or the interpolation at omega_e, which
  /// lives in a scratch vector reused by the next interpolating call (the reference is valid until then).
  const std::vector<RadiationSolution>& sections_at(double omega_e);
  /// The motions of one wave on the sections at its |omega_e| (null: the wave needs none, it is skipped), the rest of solve.
  ConditionResult solve_on(double speed, double heading_deg, double omega,
                           const std::function<const std::vector<RadiationSolution>*(double)>& sections) const;
  /// Solve all stations at each frequency (threads as in precompute) into the cache.
  void solve_into_cache(const std::vector<double>& omegas, int threads, const std::function<bool()>& cancel);
  /// The strip options of this problem: the sections' fluid and the transom terms.
  StripOptions strip_options() const;
  /// Interpolated solutions at omega_e from the frequency grid (4-point Lagrange in omega), written into
  /// out (one per station), reusing its storage.
  void interpolate(double omega_e, std::vector<RadiationSolution>& out) const;
  std::vector<double> grid_;  ///< sorted grid frequencies (empty: no grid)
  SeakeepingProblem p_;
  std::vector<StripStation> stations_;
  std::unique_ptr<StripHull> strip_hull_;  ///< frequency-independent strip data of stations_
  Matrix5d mass_, restoring_;
  Matrix5d mass_hull_, restoring_hull_;  ///< the same turned into hull axes (the roll damping's C44, M44)
  std::vector<Eigen::Vector2d> waterline_;  ///< the strips' waterline polygon (short-wave mean force)
  std::vector<double> weights_;             ///< the stations' integration weights (station_weights)
  std::map<double, std::vector<RadiationSolution>> cache_;  ///< solved frequencies (grid or direct)
  std::vector<RadiationSolution> interpolated_;             ///< scratch of the last interpolation
  double interpolated_at_ = -1.0;                           ///< its omega_e (< 0: none)
  long section_solves_ = 0;
  double drift_rad_ = 0;
  int threads_ = 1;  ///< the threads of later single-frequency sweeps (precompute's, or set_threads)
};

/// What a roll-damping model sees of a ship at one encounter frequency and speed (roll_damping.h), from hull-frame
/// matrices: roll restoring, inertia, the strips' added inertia and potential damping.
/// @param[in] mass_hull, restoring_hull, added_mass_hull, damping_hull 5x5, hull axes @param[in] stations the sections
RollDampingContext hull_roll_context(double omega_e_rad_s, double speed_m_s, double drift_rad, const Matrix5d& mass_hull,
                                     const Matrix5d& restoring_hull, const Matrix5d& added_mass_hull, const Matrix5d& damping_hull,
                                     const std::vector<StripStation>* stations);

/// The hull-frame additional roll damping of a model at ctx (its roll amplitude set), recorded in r (roll_damping_parts,
/// added_roll_damping, one more roll iteration): the 5x5 with it on the roll diagonal (zero without a model).
/// @param[in] model may be null @param[in] ctx what the model sees @param[in,out] r the wave's result
Matrix5d hull_roll_damping_matrix(const RollDampingModel* model, const RollDampingContext& ctx, ConditionResult& r);

/// The wave's columns of a result (omega, omega_e, k, lambda / L). @param[in] wave its condition @param[in] lpp_m for
/// lambda / L (0: none) @param[out] r the result @return false, with the note, when |omega_e| < kMinEncounterFrequency
bool wave_columns(const WaveCondition& wave, double lpp_m, ConditionResult& r);

/// The amplitude of a regular wave of wave number k under the rule: its amplitude, or its steepness H / lambda times
/// lambda / 2, or 0 (none given).
inline double regular_wave_amplitude(const RollAmplitudeRule& rule, double k) {
  return rule.wave_amplitude_m > 0 ? rule.wave_amplitude_m : rule.wave_steepness > 0 ? rule.wave_steepness * M_PI / k : 0.0;
}

/// The motions of one wave with an amplitude-dependent roll damping evaluated where the rule says (docs/theory.md
/// section 8): at the stochastic linearisation's amplitude in a sea state, at the regular wave's own roll amplitude (the
/// fixed point of phi = A |roll(phi)|), or at the fixed amplitude; a model that does not depend on it once. Sets
/// r.roll_amplitude_rad, roll_converged and a note when the fixed point does not converge.
/// @param[in] model the roll damping (may be null) @param[in] rule @param[in] wave_amp the regular wave's amplitude (0: none)
/// @param[in] omega_e |encounter frequency| @param[in] motions_at the motions with the model at a roll amplitude
/// @param[in] roll_of the ship's own roll amplitude of a response @param[in,out] r the result
MotionResponse motions_with_roll_amplitude(const RollDampingModel* model, const RollAmplitudeRule& rule, double wave_amp,
                                           double omega_e, const std::function<MotionResponse(double)>& motions_at,
                                           const std::function<double(const MotionResponse&)>& roll_of, ConditionResult& r);
/// Smallest |encounter frequency| solved; below it the wave is skipped with a note (following seas at
/// the speed where the wave keeps pace with the ship: the response is quasi-static and strip theory's
/// U/(i omega_e) terms diverge). Waves with omega_e < -kMinEncounterFrequency are solved (encounter_reversed).
inline constexpr double kMinEncounterFrequency = 0.05;  // rad/s

}  // namespace driftstrip
