// SPDX-License-Identifier: GPL-3.0-or-later
#include "solver/seakeeping/seakeeping.h"

#include "solver/motions/fixed_point.h"
#include "solver/strip/mean_wave_forces.h"

#include <algorithm>
#include <cmath>
#include <atomic>
#include <exception>
#include <mutex>
#include <sstream>
#include <system_error>
#include <thread>
#include <stdexcept>

#include "solver/section/section_panels.h"

namespace driftstrip {
namespace {
/// Grading of the frequency grid (precompute): omega_i = lo + (hi - lo) (i / (n - 1))^kGridPower.
constexpr double kGridPower = 1.3;
}  // namespace

HydrostaticData hydrostatic_data(const Hydrostatics& h, double rho, double g) {
  HydrostaticData d;
  d.rho_kg_m3 = rho;
  d.g_m_s2 = g;
  const double A = h.waterplane_area_m2, xf = h.center_of_flotation_m.x(), yf = h.center_of_flotation_m.y();
  d.waterplane_area_m2 = A;
  d.int_x_dA_m3 = A * xf;
  d.int_y_dA_m3 = A * yf;
  d.int_x2_dA_m4 = h.waterplane_iyy_m4 + A * xf * xf;
  d.int_y2_dA_m4 = h.waterplane_ixx_m4 + A * yf * yf;
  d.int_xy_dA_m4 = h.waterplane_ixy_m4 + A * xf * yf;
  d.volume_m3 = h.volume_m3;
  d.centre_of_buoyancy_m = h.center_of_buoyancy_m - Eigen::Vector3d(0, 0, h.waterline_z_m);
  return d;
}

double encounter_frequency_hull(double omega, double k, double u, double v, double chi_hull) {
  // The wave phase at a point moving with the ship: k (x cos chi_h + y sin chi_h) - omega t
  // with x = u t, y = v t, so omega_e = omega - k (u cos chi_h + v sin chi_h).
  return omega - k * (u * std::cos(chi_hull) + v * std::sin(chi_hull));
}

SeakeepingSolver::SeakeepingSolver(SeakeepingProblem problem) : p_(std::move(problem)), drift_rad_(drift_angle_rad(p_.table)) {
  for (const auto& s : p_.table.stations) {
    StripStation st;
    st.x_m = s.x_m;
    st.weight_m = s.dx_m;
    st.geometry = station_geometry(s, p_.panels);
    if (!st.geometry.pieces.empty()) stations_.push_back(std::move(st));
  }
  if (stations_.size() < 2) throw std::invalid_argument("fewer than two stations have a wetted section");
  strip_hull_ = std::make_unique<StripHull>(stations_);
  mass_ = rigid_body_mass_matrix(p_.mass_travel);
  restoring_ = hydrostatic_restoring(p_.hydro_travel, p_.mass_travel);
  mass_hull_ = travel_to_hull_matrix(mass_, drift_rad_);  // frequency-independent: once, not per wave
  restoring_hull_ = travel_to_hull_matrix(restoring_, drift_rad_);
  waterline_ = strip_waterline(stations_, p_.table.x_min_m, p_.table.x_max_m);
  std::vector<double> xs, lengths;  // the table's stations run aft to fore
  for (const StripStation& st : stations_) xs.push_back(st.x_m), lengths.push_back(st.weight_m);
  weights_ = station_weights(xs, lengths);
}

const std::vector<RadiationSolution>& SeakeepingSolver::sections_at(double omega_e) {
  auto it = cache_.find(omega_e);
  if (it != cache_.end()) return it->second;
  if (grid_.size() >= 4 && omega_e >= grid_.front() && omega_e <= grid_.back()) {
    if (interpolated_at_ != omega_e) {
      interpolate(omega_e, interpolated_);
      interpolated_at_ = omega_e;
    }
    return interpolated_;
  }
  solve_into_cache({omega_e}, threads_, {});  // the path of precompute (the same bits; the far field when asked)
  return cache_.at(omega_e);
}

void SeakeepingSolver::precompute(const std::vector<double>& omegas, int threads, const std::function<bool()>& cancel) {
  set_threads(threads);
  std::vector<double> todo;
  for (double w : omegas) {
    const double a = std::abs(w);  // omega_e < 0 is solved at |omega_e| (see solve)
    if (a >= kMinEncounterFrequency && !cache_.count(a)) todo.push_back(a);
  }
  std::sort(todo.begin(), todo.end());
  todo.erase(std::unique(todo.begin(), todo.end()), todo.end());
  if (todo.empty()) return;
  if (p_.frequency_grid >= 4 && static_cast<int>(todo.size()) > p_.frequency_grid) {
    // A grid over the requested range (interpolation needs it to cover every frequency), graded towards the
    // low frequencies: omega_i = lo + (hi - lo) u_i^kGridPower with u uniform. The section potentials vary
    // fastest there (K B small: the sway added mass goes like log K B); with the power 1.3 a 36-point grid
    // interpolates the SR108 RAOs as well as 40 uniform points did (docs/theory.md, frequency grid).
    const double lo = todo.front(), hi = todo.back();
    grid_.clear();
    interpolated_at_ = -1.0;  // the scratch interpolation belongs to the old grid
    for (int i = 0; i < p_.frequency_grid; ++i)
      grid_.push_back(lo + (hi - lo) * std::pow(static_cast<double>(i) / (p_.frequency_grid - 1), kGridPower));
    grid_.back() = hi;  // exactly (pow(1, p) is 1, but keep the end exact whatever the power)
    solve_into_cache(grid_, threads, cancel);
    return;
  }
  solve_into_cache(todo, threads, cancel);
}

void SeakeepingSolver::solve_into_cache(const std::vector<double>& omegas, int threads, const std::function<bool()>& cancel) {
  std::vector<double> todo;
  for (double w : omegas)
    if (!cache_.count(w)) todo.push_back(w);
  if (todo.empty()) return;
  const std::size_t ns = stations_.size();
  std::vector<std::vector<RadiationSolution>> out(todo.size(), std::vector<RadiationSolution>(ns));
  // One task per station: its SectionSolver keeps the frequency-independent influence terms for
  // the whole sweep (section_bem.h; results identical to separate solves). Each task writes only
  // its own slots, so any number of threads gives the same bits.
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto work = [&] {
    for (std::size_t k; (k = next.fetch_add(1)) < ns;) {
      try {
        // a solver per task: it keeps the influence terms for this sweep's frequencies only (kept for the whole
        // run, the 24 solvers held 12 MiB more and the run took longer)
        SectionSolver section(stations_[k].geometry, p_.bem);
        for (std::size_t f = 0; f < todo.size(); ++f) {
          if (cancel && cancel()) throw Cancelled();
          out[f][k] = p_.beam_sea_drift_forces ? section.solve_with_far_field(todo[f]) : section.radiation(todo[f]);
          const RadiationSolution& r = out[f][k];
          if (!r.added_mass.allFinite() || !r.damping.allFinite() || !r.potential.allFinite())
            throw std::runtime_error("non-finite section coefficients at stage 'section', station x = " +
                                     std::to_string(stations_[k].x_m) + " m, omega_e = " + std::to_string(todo[f]) + " rad/s");
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  try {
    for (int i = 1; i < std::max(1, threads); ++i) pool.emplace_back(work);
  } catch (const std::system_error&) {
    // fewer threads than asked for (resource limits): the started ones and this one share the work
  }
  work();
  for (auto& th : pool) th.join();
  if (failure) std::rethrow_exception(failure);
  for (std::size_t f = 0; f < todo.size(); ++f) {
    section_solves_ += static_cast<long>(ns);
    cache_.emplace(todo[f], std::move(out[f]));
  }
}

void SeakeepingSolver::interpolate(double w, std::vector<RadiationSolution>& out) const {
  // 4-point Lagrange interpolation in omega on the graded grid (3rd order; the grid spans every
  // requested frequency). The potentials are interpolated and a, b recomputed from them at w
  // exactly as the BEM does (a = rho Re T, b = -rho w Im T, T_kj = -sum psi_j n_k ds in the
  // API's e^{+i omega t} convention), so that coefficients and potentials stay consistent.
  const int n = static_cast<int>(grid_.size());
  // interval of w from the inverse of the grading, then the stencil of four nodes around it
  const double u = std::pow(std::clamp((w - grid_.front()) / (grid_.back() - grid_.front()), 0.0, 1.0), 1.0 / kGridPower);
  int i0 = static_cast<int>(std::floor(u * (n - 1))) - 1;
  i0 = std::clamp(i0, 0, n - 4);
  double wt[4];
  for (int a = 0; a < 4; ++a) {
    wt[a] = 1.0;
    for (int b = 0; b < 4; ++b)
      if (b != a) wt[a] *= (w - grid_[i0 + b]) / (grid_[i0 + a] - grid_[i0 + b]);
  }
  out.resize(stations_.size());
  for (std::size_t k = 0; k < stations_.size(); ++k) {
    const RadiationSolution& g0 = cache_.at(grid_[i0])[k];
    const RadiationSolution& g1 = cache_.at(grid_[i0 + 1])[k];
    const RadiationSolution& g2 = cache_.at(grid_[i0 + 2])[k];
    const RadiationSolution& g3 = cache_.at(grid_[i0 + 3])[k];
    // Geometry from the first grid solution; potentials and Kochin functions interpolated in one pass each
    // (the same sums, in the same order, as accumulating them from zero).
    RadiationSolution& r = out[k];
    r.omega_rad_s = w;
    r.wave_number_1_m = wave_number(w, p_.bem);
    r.panels = g0.panels;
    r.normal_velocity = g0.normal_velocity;
    r.interior_points = g0.interior_points;
    r.potential = wt[0] * g0.potential + wt[1] * g1.potential + wt[2] * g2.potential + wt[3] * g3.potential;
    r.kochin_plus = wt[0] * g0.kochin_plus + wt[1] * g1.kochin_plus + wt[2] * g2.kochin_plus + wt[3] * g3.kochin_plus;
    r.kochin_minus = wt[0] * g0.kochin_minus + wt[1] * g1.kochin_minus + wt[2] * g2.kochin_minus + wt[3] * g3.kochin_minus;
    r.has_diffraction_far_field = g0.has_diffraction_far_field;
    if (g0.has_diffraction_far_field)
      r.beam_total_potential = wt[0] * g0.beam_total_potential + wt[1] * g1.beam_total_potential + wt[2] * g2.beam_total_potential +
                               wt[3] * g3.beam_total_potential;
    r.diffraction_kochin = wt[0] * g0.diffraction_kochin + wt[1] * g1.diffraction_kochin + wt[2] * g2.diffraction_kochin +
                           wt[3] * g3.diffraction_kochin;
    coefficients_from_potentials(r, p_.bem.rho_kg_m3, r.added_mass, r.damping);
    r.wave_amplitude_plus = r.wave_number_1_m * r.kochin_plus.cwiseAbs();
    r.wave_amplitude_minus = r.wave_number_1_m * r.kochin_minus.cwiseAbs();
  }
}

StripOptions SeakeepingSolver::strip_options() const {
  StripOptions so;
  static_cast<Fluid&>(so) = p_.bem;  // the fluid the sections were solved in
  so.transom_terms = p_.transom_terms;
  return so;
}

StripCoefficients SeakeepingSolver::coefficients(double omega_e, double speed, bool direct) {
  const StripOptions so = strip_options();
  if (direct && !cache_.count(omega_e)) solve_into_cache({omega_e}, threads_, {});
  return strip_coefficients(stations_, direct ? cache_.at(omega_e) : sections_at(omega_e), speed, so);
}

RollDampingContext hull_roll_context(double omega_e, double speed, double drift_rad, const Matrix5d& mass_hull,
                                     const Matrix5d& restoring_hull, const Matrix5d& added_mass_hull, const Matrix5d& damping_hull,
                                     const std::vector<StripStation>* stations) {
  const int roll = index(Mode::Roll);
  RollDampingContext ctx;
  ctx.omega_e_rad_s = omega_e;
  ctx.speed_m_s = speed;
  ctx.drift_rad = drift_rad;
  ctx.c44_n_m = restoring_hull(roll, roll);
  ctx.m44_kg_m2 = mass_hull(roll, roll);
  ctx.a44_kg_m2 = added_mass_hull(roll, roll);
  ctx.b44_potential_n_m_s = damping_hull(roll, roll);
  ctx.stations = stations;
  return ctx;
}

RollDampingContext SeakeepingSolver::roll_damping_context(const StripCoefficients& coef, double omega_e, double speed) const {
  return hull_roll_context(omega_e, speed, drift_rad_, mass_hull_, restoring_hull_, travel_to_hull_matrix(coef.added_mass, drift_rad_),
                           travel_to_hull_matrix(coef.damping, drift_rad_), &stations_);
}

ConditionResult SeakeepingSolver::solve(double speed, double heading_deg, double omega) {
  return solve_on(speed, heading_deg, omega, [this](double w) { return &sections_at(w); });
}

std::optional<ConditionResult> SeakeepingSolver::solve_concurrently(double speed, double heading_deg, double omega,
                                                                     std::vector<RadiationSolution>& scratch) const {
  bool missing = false;
  ConditionResult r = solve_on(speed, heading_deg, omega, [&](double w) -> const std::vector<RadiationSolution>* {
    const auto it = cache_.find(w);
    if (it != cache_.end()) return &it->second;
    if (grid_.size() >= 4 && w >= grid_.front() && w <= grid_.back()) {
      interpolate(w, scratch);
      return &scratch;
    }
    missing = true;
    return nullptr;
  });
  if (missing) return std::nullopt;
  return r;
}

bool wave_columns(const WaveCondition& wave, double lpp_m, ConditionResult& r) {
  r.omega_rad_s = wave.omega_rad_s;
  r.omega_e_rad_s = wave.omega_e_rad_s;
  r.wave_number_1_m = wave.wave_number_1_m;
  r.wavelength_over_lpp = lpp_m > 0 ? 2 * M_PI / wave.wave_number_1_m / lpp_m : 0.0;
  if (std::abs(wave.omega_e_rad_s) >= kMinEncounterFrequency) return true;
  std::ostringstream o;
  o << "encounter frequency " << wave.omega_e_rad_s << " rad/s is near zero (the wave keeps pace with the ship): skipped";
  r.note = o.str();
  return false;
}

Matrix5d hull_roll_damping_matrix(const RollDampingModel* model, const RollDampingContext& ctx, ConditionResult& r) {
  const int roll = index(Mode::Roll);
  Matrix5d b = Matrix5d::Zero();
  if (model) {
    r.roll_damping_parts = model->parts(ctx);
    b(roll, roll) = r.roll_damping_parts.total();
  }
  r.added_roll_damping = b(roll, roll);
  ++r.roll_iterations;
  return b;
}

MotionResponse motions_with_roll_amplitude(const RollDampingModel* model, const RollAmplitudeRule& rule, double wave_amp,
                                           double omega_e, const std::function<MotionResponse(double)>& motions_at,
                                           const std::function<double(const MotionResponse&)>& roll_of, ConditionResult& r) {
  MotionResponse resp;
  const bool amplitude_dependent = model && model->depends_on_roll_amplitude();
  if (amplitude_dependent && rule.roll_velocity_std_rad_s > 0) {
    // stochastic linearisation in a sea state: the amplitude whose regular-wave linearisation equals it at omega_e
    r.roll_amplitude_rad = kStochasticRollAmplitude * rule.roll_velocity_std_rad_s / omega_e;
    resp = motions_at(r.roll_amplitude_rad);
  } else if (amplitude_dependent && wave_amp > 0) {
    // Equivalent linearisation in regular waves: phi_a = F(phi_a) with F(phi) = A |roll(B44(phi))|, which falls as
    // the damping grows with phi (fixed_point.h).
    const FixedPoint fp = solve_falling_fixed_point([&](double phi) { return roll_of(motions_at(phi)); }, rule.tolerance_rad,
                                                    rule.max_iterations);
    r.roll_converged = fp.converged;
    const double phi = fp.x;
    resp = motions_at(phi);
    r.roll_amplitude_rad = phi;
    if (!r.roll_converged) {
      std::ostringstream o;
      o << "the roll amplitude of the damping did not converge in " << rule.max_iterations << " motion solves (last "
        << phi * 180 / M_PI << " deg)";
      r.note = o.str();
    }
  } else {
    resp = motions_at(amplitude_dependent ? rule.fixed_roll_amplitude_rad : 0.0);
    r.roll_amplitude_rad = amplitude_dependent ? rule.fixed_roll_amplitude_rad : roll_of(resp);
  }
  return resp;
}

ConditionResult SeakeepingSolver::solve_on(double speed, double heading_deg, double omega,
                                           const std::function<const std::vector<RadiationSolution>*(double)>& sections_of) const {
  ConditionResult r;
  r.drift_deg = p_.table.drift_deg;
  r.heading_deg = heading_deg;
  r.speed_m_s = speed;
  r.froude = p_.lpp_m > 0 ? speed / std::sqrt(p_.bem.g_m_s2 * p_.lpp_m) : 0.0;
  const WaveCondition wave = make_wave_condition(omega, speed, heading_deg * M_PI / 180.0, p_.bem.g_m_s2);
  if (!wave_columns(wave, p_.lpp_m, r)) return r;
  // The ship overtakes the waves (U cos chi > c, following and quartering seas): omega_e < 0. The problem
  // with time factor e^{i omega_e t} is the complex conjugate of one at |omega_e|: the section potentials
  // at -|omega_e| are the conjugates of those at |omega_e| (the radiation condition conjugates with the
  // time factor), STF's U/(i omega_e) is imaginary and conjugates to U/(i |omega_e|), so the 3D A and B
  // are those at |omega_e|; and conj F(omega_e; omega, chi) = F(|omega_e|; -omega, chi + pi) term by term
  // (e^{-ik(x cos chi + y sin chi)} -> e^{+ik(...)}, the factor omega of the diffraction -> -omega).
  // Solving that conjugate problem gives conj(xi), which is what is reported with |omega_e|:
  // Re(xi e^{i omega_e t}) = Re(conj(xi) e^{i |omega_e| t}) (docs/theory.md, following seas).
  WaveCondition solved_wave = wave;
  r.encounter_reversed = wave.omega_e_rad_s < 0;
  if (r.encounter_reversed) {
    solved_wave.omega_e_rad_s = -wave.omega_e_rad_s;
    solved_wave.omega_rad_s = -wave.omega_rad_s;
    solved_wave.heading_rad = wave.heading_rad + M_PI;
    r.omega_e_rad_s = solved_wave.omega_e_rad_s;
  }
  const std::vector<RadiationSolution>* section_ptr = sections_of(solved_wave.omega_e_rad_s);
  if (!section_ptr) return r;  // not solved: the caller solves it where sections may be solved
  const auto& sections = *section_ptr;
  const StripOptions so = strip_options();
  const StripCondition strip = strip_condition(*strip_hull_, sections, solved_wave, so);
  const StripCoefficients& coef = strip.coefficients;
  const WaveExcitation& exc = strip.excitation;
  // The added (viscous) roll damping acts on the ship's own roll, about its x axis: the model gives the
  // hull-frame B44 (e.g. a fraction of critical of the hull-frame roll, B44 = 2 zeta sqrt(C44 (M44 + A44))),
  // and it enters the travel-frame equations as the rotated tensor (roll-roll cos^2, roll-pitch,
  // pitch-pitch sin^2). Applied to the travel-frame roll diagonal instead, it would be taken from a "roll"
  // stiffened by sin^2(beta) of the pitch restoring and would overdamp the roll of a drifting ship.
  const double beta = drift_rad_;
  const int roll = index(Mode::Roll);
  RollDampingContext ctx = roll_damping_context(coef, solved_wave.omega_e_rad_s, speed);
  // the motions with the model evaluated at roll amplitude phi (hull-frame B44 turned into travel axes)
  auto motions_at = [&](double phi) {
    ctx.roll_amplitude_rad = phi;
    const Matrix5d b_add = travel_to_hull_matrix(hull_roll_damping_matrix(p_.roll_damping.get(), ctx, r), -beta);  // hull -> travel: T B T^T
    return solve_motions(mass_, coef.added_mass, coef.damping + b_add, restoring_, exc.total, solved_wave);
  };
  // regular waves of amplitude A: A itself, or steepness H / lambda times lambda / 2
  const RollAmplitudeRule& rule = p_.roll_amplitude;
  const double wave_amp = regular_wave_amplitude(rule, wave.wave_number_1_m);
  auto roll_of = [&](const MotionResponse& m) { return wave_amp * std::abs(travel_to_hull(m.xi, beta)(roll)); };
  const MotionResponse resp = motions_with_roll_amplitude(p_.roll_damping.get(), rule, wave_amp, solved_wave.omega_e_rad_s,
                                                          motions_at, roll_of, r);
  // Mean lateral drift force in beam seas (docs/theory.md section 9): each section's own far field, reflected and
  // transmitted waves of its diffraction and of its motion (sway xi2 + x xi6, heave xi3 - x xi5, roll xi4 about the
  // origin), in the 2D momentum balance of Longuet-Higgins (1977), summed along the track.
  // a section's own motion (sway xi2 + x xi6, heave xi3 - x xi5, roll xi4 about the origin), for its far field
  auto local_motion = [&](double x) {
    return Eigen::Vector3cd(resp.xi(index(Mode::Sway)) + x * resp.xi(index(Mode::Yaw)),
                            resp.xi(index(Mode::Heave)) - x * resp.xi(index(Mode::Pitch)), resp.xi(index(Mode::Roll)));
  };
  const double chi_beam = std::remainder(heading_deg - 90.0, 360.0);
  const int beam_dir = std::abs(chi_beam) < 1e-9 ? 1 : std::abs(std::abs(chi_beam) - 180.0) < 1e-9 ? -1 : 0;
  if (beam_dir != 0 && !sections.empty() && sections.front().has_diffraction_far_field) {
    // the solved problem of an overtaken wave cannot occur in beam seas (omega_e = omega > 0)
    double fy = 0, mz = 0;
    std::vector<double> f(stations_.size(), 0.0);
    for (std::size_t k = 0; k < stations_.size(); ++k) {
      const RadiationSolution& sec = sections[k];
      if (sec.panels.empty()) continue;
      const Eigen::Vector3cd local = local_motion(stations_[k].x_m);
      SectionExcitation e;
      e.kochin_plus = sec.diffraction_kochin(0, beam_dir > 0 ? 0 : 1);
      e.kochin_minus = sec.diffraction_kochin(1, beam_dir > 0 ? 0 : 1);
      const BeamSeaScattering sc = beam_sea_scattering(sec, e, beam_dir, local, solved_wave.omega_e_rad_s, p_.bem.g_m_s2);
      f[k] = beam_sea_drift_force(sc, beam_dir, p_.bem.rho_kg_m3, p_.bem.g_m_s2);
    }
    for (std::size_t k = 0; k < stations_.size(); ++k) {
      fy += weights_[k] * f[k];
      mz += weights_[k] * stations_[k].x_m * f[k];
    }
    r.mean_forces.lateral = true;
    r.mean_forces.sway_n_m2 = fy;
    r.mean_forces.yaw_n_m_m2 = mz;
  }
  // At zero speed, any heading: the far field of the strips in Maruo's balance (docs/theory.md section 9); each
  // section's 2D waves from its diffraction of the oblique wave (Haskind's reciprocity with its beam-sea solutions,
  // no new solve) at its local phase e^{-i k x cos chi}, and from the radiation of its local motion.
  if (speed == 0.0 && !sections.empty() && sections.front().has_diffraction_far_field) {
    const double k = solved_wave.wave_number_1_m, w = solved_wave.omega_e_rad_s, g = p_.bem.g_m_s2;
    std::vector<std::complex<double>> dp(stations_.size(), 0.0), dm(dp), rp(dp), rm(dp);
    for (std::size_t j = 0; j < stations_.size(); ++j) {
      const RadiationSolution& sec = sections[j];
      if (sec.panels.empty()) continue;
      const Eigen::Vector3cd local = local_motion(stations_[j].x_m);
      const Eigen::Vector2cd hd = oblique_diffraction_kochin(sec, std::sin(wave.heading_rad), k, w, g);
      const std::complex<double> rad(0, w * w / g);  // as beam_sea_scattering
      dp[j] = (w / g) * hd(0);
      dm[j] = (w / g) * hd(1);
      rp[j] = rad * (local.array() * sec.kochin_plus.array()).sum();
      rm[j] = rad * (local.array() * sec.kochin_minus.array()).sum();
    }
    r.mean_forces.far_field = true;
    // the power the added roll damping absorbs, 1/2 omega^2 B44 |xi4|^2 per A^2 (the wave's momentum it takes: P k / omega)
    // (the damping is the hull frame's, about the hull's own roll axis: so the hull-frame roll, as roll_of)
    const double absorbed = 0.5 * w * w * r.added_roll_damping * std::norm(travel_to_hull(resp.xi, beta)(roll));
    r.mean_forces.far_field_force =
        far_field_mean_force(stations_, weights_, dp, dm, rp, rm, k, wave.heading_rad, p_.bem.rho_kg_m3, g, w, absorbed);
  }
  // Added resistance by the radiated energy (Gerritsma & Beukelman 1972) in waves from ahead, and the short-wave
  // limit of the mean force on the waterline (Faltinsen et al. 1980) at every heading (docs/theory.md section 9).
  if (std::cos(wave.heading_rad) < -1e-12 && !r.encounter_reversed) {
    r.mean_forces.added_resistance = true;
    r.mean_forces.added_resistance_n_m2 = radiated_energy_added_resistance(stations_, weights_, sections, resp.xi, solved_wave);
  }
  r.mean_forces.short_wave = short_wave_mean_force(waterline_, wave.heading_rad, p_.bem.rho_kg_m3, p_.bem.g_m_s2);
  r.added_mass = coef.added_mass;
  r.damping = coef.damping;
  r.force_travel = exc.total;
  r.froude_krylov_travel = exc.froude_krylov;
  r.diffraction_travel = exc.diffraction;
  // Translations at the centre of gravity: xi_t + xi_r x r_G (rotations are the same everywhere).
  const Eigen::Vector3cd tg = translation_at_point(resp, p_.mass_travel.cog_m);
  r.motion_travel = resp.xi;
  r.motion_travel(index(Mode::Sway)) = tg.y();
  r.motion_travel(index(Mode::Heave)) = tg.z();
  r.motion_hull = travel_to_hull(r.motion_travel, beta, tg.x());
  r.force_hull = travel_to_hull(r.force_travel, beta);
  for (int j = 0; j < 5; ++j)
    if (!std::isfinite(std::abs(r.motion_travel(j))) || !std::isfinite(std::abs(r.force_travel(j))))
      throw std::runtime_error("non-finite motion or force at omega = " + std::to_string(omega) + " rad/s, heading " +
                               std::to_string(heading_deg) + " deg: stage 'motions'");
  r.solved = true;
  return r;
}

}  // namespace driftstrip
