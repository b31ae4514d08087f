// SPDX-License-Identifier: GPL-3.0-or-later
#include "solver/pipeline/seakeeping_case.h"

#include <algorithm>
#include <functional>
#include <exception>
#include <thread>
#include <mutex>
#include <atomic>
#include <optional>
#include <cmath>

#include "solver/motions/fixed_point.h"
#include "solver/seakeeping/tau_strip.h"
#include "solver/strip/station_hydrostatics.h"
#include "solver/waves/response_statistics.h"

namespace driftstrip {
namespace {

/// The table's stations as strips (waterline-piercing pieces), for station_hydrostatics.
std::vector<StripStation> raw_stations(const OffsetTable& t) {
  std::vector<StripStation> out;
  for (const auto& s : t.stations) {
    StripStation st;
    st.x_m = s.x_m;
    st.weight_m = s.dx_m;
    for (const auto& p : s.pieces)
      if (!p.submerged) st.geometry.pieces.push_back(SectionContour{p.points});
    out.push_back(std::move(st));
  }
  return out;
}

/// The root of f(w) = w - F(w) by the secant method from w0, its first step the fixed-point one w1 = F(w0).
/// @param[in] f the residual (NaN where it cannot be evaluated) @param[in] w0 start
/// @return the last iterate w1 and f(w1) (NaN when an evaluation failed), and whether |f| < 1e-7 w1 was reached
struct SecantRoot {
  double w = NAN, f = NAN;
  bool converged = false;
};
template <class F>
SecantRoot secant_root(const F& f, double w0) {
  double f0 = f(w0);
  if (!std::isfinite(f0)) return {};
  if (std::abs(f0) < 1e-7 * w0) return {w0, f0, true};
  double w1 = w0 - f0, f1 = f(w1);
  for (int it = 0; it < 40 && std::isfinite(f1); ++it) {
    if (std::abs(f1) < 1e-7 * w1) return {w1, f1, true};
    if (f1 == f0) break;
    const double w2 = std::max(w1 - f1 * (w1 - w0) / (f1 - f0), 0.2 * w1);  // secant, kept positive
    w0 = w1, f0 = f1;
    w1 = w2, f1 = f(w1);
  }
  return {w1, f1, false};
}

/// Natural period of hull-frame mode j at zero speed (natural_periods): the root of f(w) = w - sqrt(C / (M + A(w))) by the
/// secant method (each evaluation solves every section at one frequency, so the number of them is what costs: 4 to 6
/// from the dry estimate, against 15 to 40 for the damped fixed-point iteration x <- (x + F(x)) / 2 used before).
/// Where the solver's frequency grid spans the iterates, the root of the interpolated sections (no solves) is the
/// start instead, and the direct solves then confirm it in one or two evaluations: the answer is the direct
/// sections' root to the same 1e-7, whatever the grid's span.
double natural_period(SeakeepingSolver& s, int j, const Matrix5d& M, const Matrix5d& C, double beta) {
  if (!(C(j, j) > 0)) return NAN;
  auto residual = [&](double w, bool direct) {
    const double a = travel_to_hull_matrix(s.coefficients(w, 0.0, direct).added_mass, beta)(j, j);
    return M(j, j) + a > 0 ? w - std::sqrt(C(j, j) / (M(j, j) + a)) : NAN;
  };
  double w0 = std::sqrt(C(j, j) / M(j, j));
  if (s.interpolates_at(w0)) {
    const SecantRoot seed = secant_root([&](double w) { return s.interpolates_at(w) ? residual(w, false) : NAN; }, w0);
    if (seed.converged) w0 = seed.w - seed.f;
  }
  // direct solves: the natural period is as accurate as the sections, whatever the span of a case's frequency grid
  const SecantRoot r = secant_root([&](double w) { return residual(w, true); }, w0);
  if (!std::isfinite(r.f)) return NAN;
  return 2 * M_PI / (r.w - r.f);  // the last fixed-point value sqrt(C / (M + A(w1)))
}

}  // namespace

HydrostaticData table_hydrostatics_hull(const OffsetTable& t, const Fluid& fluid) {
  const HydrostaticData travel = hydrostatics_from_stations(raw_stations(t), fluid.rho_kg_m3, fluid.g_m_s2);
  return rotate_hydrostatic_data(travel, drift_angle_rad(t));
}

SeakeepingProblem make_problem(const SeakeepingCase& c, double drift_deg) {
  SeakeepingProblem p;
  p.panels = c.sections.panels;
  static_cast<Fluid&>(p.bem) = c.fluid;
  p.bem.remove_irregular_frequencies = c.sections.irregular_frequency_removal;
  p.roll_damping = c.roll_damping;
  p.roll_amplitude = c.roll_amplitude;
  p.lpp_m = c.lpp_m;
  p.frequency_grid = c.sections.frequency_grid;
  p.beam_sea_drift_forces = c.sections.beam_sea_drift_forces;
  if (c.table) {
    p.table = *c.table;
    p.hydro_travel = hydrostatics_from_stations(raw_stations(p.table), c.fluid.rho_kg_m3, c.fluid.g_m_s2);
  } else {
    SlicingOptions so;
    so.drift_deg = drift_deg;
    so.waterline_z_m = c.waterline_z_m;
    so.stations = c.sections.stations;
    so.spacing = c.sections.spacing;
    so.source = c.source;
    DriftCut cut = cut_at_drift(*c.mesh, so);  // the one rotation of the mesh for this drift angle
    p.table = std::move(cut.table);
    // the restoring from the hull turned into the travel frame; that this equals the rotated tensors is
    // tested (tests/solver/seakeeping/seakeeping_test.cpp)
    p.hydro_travel = hydrostatic_data(cut.travel_hydrostatics, c.fluid.rho_kg_m3, c.fluid.g_m_s2);
  }
  p.mass_travel = rotate_mass_about_z(c.mass_hull, -drift_angle_rad(p.table));
  return p;
}

NaturalPeriods natural_periods(SeakeepingSolver& s, const Matrix5d& m, const Matrix5d& c) {
  const double beta = s.drift_rad();
  return {natural_period(s, 1, m, c, beta), natural_period(s, 2, m, c, beta), natural_period(s, 3, m, c, beta)};
}

double travel_breadth_ratio(const OffsetTable& t) {
  double ymin = INFINITY, ymax = -INFINITY;
  for (const auto& st : t.stations)
    for (const auto& piece : st.pieces)
      if (!piece.submerged && !piece.points.empty()) {
        ymin = std::min({ymin, piece.points.front().x(), piece.points.back().x()});
        ymax = std::max({ymax, piece.points.front().x(), piece.points.back().x()});
      }
  return (ymax - ymin) / (t.x_max_m - t.x_min_m);
}

SeawayLinearisation linearise_roll_in_seaway(SeakeepingSolver& solver, const SeakeepingResults& r, const Seaway& sea,
                                             const std::vector<double>& weights, std::size_t d, std::size_t s, const Fluid& fluid,
                                             std::vector<ConditionResult>& waves) {
  const RollAmplitudeRule regular = solver.roll_amplitude_rule();
  const int roll = index(Mode::Roll);
  // one sweep: every wave of the weighted headings at sigma, and the roll velocity's standard deviation they give
  auto sweep = [&](double sigma) {
    RollAmplitudeRule rule = regular;
    rule.roll_velocity_std_rad_s = std::max(sigma, 1e-12);  // 0 would fall back to the regular-wave rule
    solver.set_roll_amplitude_rule(rule);
    double m0 = 0, m2 = 0;
    for (std::size_t h = 0; h < r.heading_deg.size(); ++h) {
      if (weights[h] == 0.0) continue;
      std::vector<double> w;
      std::vector<std::complex<double>> tf;
      for (std::size_t i = 0; i < r.omega_rad_s.size(); ++i) {
        ConditionResult& c = waves[r.index(d, s, h, i)];
        c = solver.solve(r.speed_m_s[s], r.heading_deg[h], r.omega_rad_s[i]);
        if (!c.solved) continue;
        w.push_back(r.omega_rad_s[i]);
        tf.push_back(c.motion_hull(roll));
      }
      if (w.size() < 2) continue;
      const ResponseStatistics st = long_crested_statistics(w, tf, r.speed_m_s[s], r.heading_deg[h] * M_PI / 180, *sea.spectrum, fluid);
      m0 += weights[h] * st.m0;
      m2 += weights[h] * st.m2;
    }
    return std::pair<double, double>{std::sqrt(m2), std::sqrt(m0)};
  };
  SeawayLinearisation out;
  out.drift = d, out.speed = s;
  const FixedPoint fp = solve_falling_fixed_point([&](double sigma) { return sweep(sigma).first; }, 1e-6, 40);
  const auto final_sweep = sweep(fp.x);  // the stored waves at the fixed point
  out.roll_velocity_std_rad_s = fp.x;
  out.roll_std_rad = final_sweep.second;
  out.evaluations = fp.evaluations + 1;
  out.converged = fp.converged;
  solver.set_roll_amplitude_rule(regular);
  return out;
}

namespace {
/// Solve the waves k in [0, n) of one drift angle on `threads` threads, each index once (each writes its own slot, so
/// the results are the same for any number of threads); the first exception stops the others and is rethrown, the
/// cancel hook is polled before each wave and the progress hook told after each one solved.
/// @param[in] make_worker called once on each thread: the function that solves wave k there (true: solved, false: left
/// for the caller to solve afterwards on its thread)
void solve_waves_on_threads(std::size_t n, int threads, const PipelineHooks& hooks, long& done, long total,
                            const std::function<std::function<bool(std::size_t)>()>& make_worker) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex report;
  std::exception_ptr failure;
  auto work = [&] {
    std::function<bool(std::size_t)> solve;
    try {
      solve = make_worker();
    } catch (...) {
      std::lock_guard<std::mutex> lock(report);
      if (!failure) failure = std::current_exception();
      stop = true;
      return;
    }
    for (std::size_t k; !stop && (k = next.fetch_add(1)) < n;) {
      try {
        if (hooks.cancel && hooks.cancel()) {
          stop = true;
          break;
        }
        if (!solve(k)) continue;
        std::lock_guard<std::mutex> lock(report);
        if (hooks.progress) hooks.progress(++done, total);
      } catch (...) {
        std::lock_guard<std::mutex> lock(report);
        if (!failure) failure = std::current_exception();
        stop = true;
      }
    }
  };
  {
    std::vector<std::thread> pool;
    for (int t = 1; t < std::max(1, threads); ++t) pool.emplace_back(work);
    work();
    for (auto& th : pool) th.join();
  }
  if (failure) std::rethrow_exception(failure);
}

/// The sea states' copies of drift angle d's waves as solved in regular waves (those of headings a sea does not weigh
/// stay so, and so do all of a drift angle whose roll damping is not linearised there), made on first use.
void seed_seaway_waves(const SeakeepingCase& c, SeakeepingResults& res, std::size_t d) {
  if (res.seaway_solutions.empty()) {
    res.seaway_solutions.resize(c.seaways.size());
    for (auto& sol : res.seaway_solutions) sol.waves.resize(res.size());
  }
  const std::size_t first = res.index(d, 0, 0, 0), count = res.speed_m_s.size() * res.heading_deg.size() * res.omega_rad_s.size();
  for (auto& sol : res.seaway_solutions)
    std::copy(res.data() + first, res.data() + first + count, sol.waves.begin() + static_cast<std::ptrdiff_t>(first));
}

/// The waves of drift angle d by the tau strip method (docs/theory.md section 11) into res, on the case's threads (the
/// waves with a cross-flow; those at zero speed, the ordinary strip method's, on this thread afterwards), and its
/// DriftResult. @param[in] own_cut the hull's own sections @param[in,out] tau the solver (made on first use)
DriftResult solve_tau_drift(const SeakeepingCase& c, SeakeepingResults& res, std::size_t d, const SeakeepingProblem& own_cut,
                            std::unique_ptr<TauStripSolver>& tau, const PipelineHooks& hooks, long& done, long total) {
  if (!tau) tau = std::make_unique<TauStripSolver>(own_cut, c.tau_convective);
  const double beta_deg = res.drift_deg[d], beta = beta_deg * M_PI / 180.0;
  DriftResult dr;
  dr.drift_deg = beta_deg;
  dr.method = "tau";
  dr.table = own_cut.table;
  dr.table.notes.push_back("tau method: the hull's own sections (cut at 0 deg) in the cross-flow of the drift");
  dr.mass_travel = rotate_mass_about_z(c.mass_hull, -beta);
  if (hooks.cut) hooks.cut(dr);
  const long before = tau->cross_flow_solves();
  const std::size_t ns = res.speed_m_s.size(), nh = res.heading_deg.size(), nw = res.omega_rad_s.size(), nwaves = ns * nh * nw;
  solve_waves_on_threads(nwaves, c.threads, hooks, done, total, [&]() -> std::function<bool(std::size_t)> {
    return [&](std::size_t k) {
      const std::size_t s = k / (nh * nw), h = (k / nw) % nh, w = k % nw;
      if (res.speed_m_s[s] == 0.0) return false;  // the ordinary strip method's solver is not for several threads
      res.at(d, s, h, w) = tau->solve(beta_deg, res.speed_m_s[s], res.heading_deg[h], res.omega_rad_s[w]);
      return true;
    };
  });
  if (hooks.cancel && hooks.cancel()) throw Cancelled();
  for (std::size_t k = 0; k < nwaves; ++k) {
    const std::size_t s = k / (nh * nw), h = (k / nw) % nh, w = k % nw;
    if (res.speed_m_s[s] != 0.0) continue;
    res.at(d, s, h, w) = tau->solve(beta_deg, 0.0, res.heading_deg[h], res.omega_rad_s[w]);
    if (hooks.progress) hooks.progress(++done, total);
  }
  for (std::size_t k = 0; k < nwaves; ++k) {
    const std::size_t s = k / (nh * nw), h = (k / nw) % nh, w = k % nw;
    res.skipped += !res.at(d, s, h, w).solved;
    res.overtaken += res.at(d, s, h, w).solved && res.at(d, s, h, w).encounter_reversed;
  }
  dr.stations = own_cut.table.stations.size();
  dr.section_solves = tau->cross_flow_solves() - before;
  // the travel-frame matrices of the turned mass and waterplane (as the ASM's cut gives them), surge included
  dr.mass_matrix_travel = rigid_body_mass_matrix(dr.mass_travel);
  dr.restoring_matrix_travel = hydrostatic_restoring(rotate_hydrostatic_data(c.hydro_hull, -beta), dr.mass_travel);
  if (!c.seaways.empty() && c.roll_damping && c.roll_damping->depends_on_roll_amplitude())
    dr.warnings.push_back("the tau method does not linearise the roll damping in sea states yet: its sea-state statistics use "
                          "the regular-wave roll damping");
  return dr;
}
}  // namespace

SeakeepingResults solve_case(const SeakeepingCase& c, const PipelineHooks& hooks) {
  if (c.mesh.has_value() == c.table.has_value()) throw std::invalid_argument("solve_case: give a mesh or an offset table");
  SeakeepingResults res;
  res.drift_deg = c.table ? std::vector<double>{c.table->drift_deg} : c.drift_deg;
  res.speed_m_s = c.speed_m_s;
  res.heading_deg = c.heading_deg;
  res.omega_rad_s = c.omega_rad_s;
  res.allocate();
  // Hull-frame mass and restoring: the natural periods are the ship's own. At zero speed the drift angle
  // only turns the cut, and an oblique cut approximates the hull's own sections less well the larger beta:
  // so they come from the hull cut across its own centreline, once for every drift angle of the case
  // (docs/theory.md section 6). A table has only its own cut.
  res.mass_matrix_hull = rigid_body_mass_matrix(c.mass_hull);
  res.restoring_matrix_hull = hydrostatic_restoring(c.hydro_hull, c.mass_hull);
  // With a drift angle 0 the case's own sweep at beta = 0 serves (its cut, after the sweep's solves); otherwise a
  // cut at 0 of its own.
  const bool zero_drift = c.mesh && std::find(res.drift_deg.begin(), res.drift_deg.end(), 0.0) != res.drift_deg.end();
  std::optional<SeakeepingProblem> own_cut;  // the cut at beta = 0, made once
  if (c.mesh) {
    own_cut = make_problem(c, 0.0);
    if (!zero_drift) {
      SeakeepingProblem own_problem = *own_cut;
      own_problem.beam_sea_drift_forces = false;  // the natural periods need the radiation only
      SeakeepingSolver own(std::move(own_problem));
      own.set_threads(c.threads);
      res.natural_periods = natural_periods(own, res.mass_matrix_hull, res.restoring_matrix_hull);
    }
  }
  auto check_cancel = [&] {
    if (hooks.cancel && hooks.cancel()) throw Cancelled();
  };
  const long total = static_cast<long>(res.size());
  long done = 0;
  if (c.drift_method == DriftMethod::Tau && !c.mesh)
    throw std::invalid_argument("solve_case: the tau drift method needs the hull mesh (its own sections)");
  std::unique_ptr<TauStripSolver> tau;  // the tau method's solver, for every drift angle other than 0
  for (std::size_t d = 0; d < res.drift_deg.size(); ++d) {
    if (c.drift_method == DriftMethod::Tau && res.drift_deg[d] != 0.0) {
      res.drifts.push_back(solve_tau_drift(c, res, d, *own_cut, tau, hooks, done, total));
      if (!c.seaways.empty() && c.roll_damping && c.roll_damping->depends_on_roll_amplitude()) seed_seaway_waves(c, res, d);
      continue;
    }
    SeakeepingProblem p = own_cut && res.drift_deg[d] == 0.0 ? *own_cut : make_problem(c, res.drift_deg[d]);
    // the sections' beam-sea far field costs two more right-hand sides per section solve: only for beam headings
    // the sections' far field (their beam-sea diffraction) serves the beam-sea drift force and, at zero speed, the
    // far-field mean force at every heading
    p.beam_sea_drift_forces = p.beam_sea_drift_forces && (std::any_of(res.heading_deg.begin(), res.heading_deg.end(),
                                                                      [](double h) {
                                                                        const double r = std::abs(std::remainder(h - 90.0, 180.0));
                                                                        return r < 1e-9;
                                                                      }) ||
                                                          std::find(res.speed_m_s.begin(), res.speed_m_s.end(), 0.0) != res.speed_m_s.end());
    DriftResult dr;
    dr.drift_deg = res.drift_deg[d];
    dr.method = drift_method_name(c.drift_method);  // at 0 deg the ordinary strip method of either
    dr.table = p.table;
    dr.mass_travel = p.mass_travel;
    const double ratio = travel_breadth_ratio(p.table);
    if (ratio > kMaxTravelBreadthRatio) {
      char b[320];
      std::snprintf(b, sizeof b,
                    "the hull is %.3g times as wide across its track as it is long along it (above %.3g): strip theory's "
                    "slenderness no longer holds and the drift results are outside the method's range (docs/theory.md, range "
                    "of validity)",
                    ratio, kMaxTravelBreadthRatio);
      dr.warnings.push_back(b);
    }
    if (hooks.cut) hooks.cut(dr);
    SeakeepingSolver solver(std::move(p));
    // all encounter frequencies of this drift angle, solved up front on the worker threads
    std::vector<double> we;
    for (double speed : res.speed_m_s)
      for (double chi : res.heading_deg)
        for (double w : res.omega_rad_s) we.push_back(make_wave_condition(w, speed, chi * M_PI / 180.0, c.fluid.g_m_s2).omega_e_rad_s);
    check_cancel();
    solver.precompute(we, c.threads, hooks.cancel);
    check_cancel();
    // The waves, on the case's threads: each writes its own slot from the sections precomputed above (the same
    // arithmetic on any thread, so the results are bit-identical for any number); a wave whose sections are neither
    // cached nor on the grid is solved afterwards on this thread.
    const std::size_t ns = res.speed_m_s.size(), nh = res.heading_deg.size(), nw = res.omega_rad_s.size(), nwaves = ns * nh * nw;
    std::vector<char> pending(nwaves, 0);
    solve_waves_on_threads(nwaves, c.threads, hooks, done, total, [&]() -> std::function<bool(std::size_t)> {
      auto scratch = std::make_shared<std::vector<RadiationSolution>>();  // this thread's interpolated sections
      return [&, scratch](std::size_t k) {
        const std::size_t s = k / (nh * nw), h = (k / nw) % nh, w = k % nw;
        std::optional<ConditionResult> r = solver.solve_concurrently(res.speed_m_s[s], res.heading_deg[h], res.omega_rad_s[w], *scratch);
        if (!r) {
          pending[k] = 1;
          return false;
        }
        res.at(d, s, h, w) = std::move(*r);
        return true;
      };
    });
    check_cancel();
    for (std::size_t k = 0; k < nwaves; ++k)
      if (pending[k]) {
        check_cancel();
        const std::size_t s = k / (nh * nw), h = (k / nw) % nh, w = k % nw;
        res.at(d, s, h, w) = solver.solve(res.speed_m_s[s], res.heading_deg[h], res.omega_rad_s[w]);
        if (hooks.progress) hooks.progress(++done, total);
      }
    for (std::size_t s = 0; s < ns; ++s)
      for (std::size_t h = 0; h < nh; ++h)
        for (std::size_t w = 0; w < nw; ++w) {
          res.skipped += !res.at(d, s, h, w).solved;
          res.overtaken += res.at(d, s, h, w).solved && res.at(d, s, h, w).encounter_reversed;
        }
    // Sea states: an amplitude-dependent roll damping linearised stochastically in each (docs/theory.md section 8).
    if (!c.seaways.empty() && c.roll_damping && c.roll_damping->depends_on_roll_amplitude()) {
      seed_seaway_waves(c, res, d);
      for (std::size_t q = 0; q < c.seaways.size(); ++q) {
        const std::vector<double> weights = seaway_heading_weights(res.heading_deg, c.seaways[q]);
        for (std::size_t s = 0; s < res.speed_m_s.size(); ++s) {
          check_cancel();
          res.seaway_solutions[q].roll.push_back(
              linearise_roll_in_seaway(solver, res, c.seaways[q], weights, d, s, c.fluid, res.seaway_solutions[q].waves));
        }
      }
    }
    if (c.table || (zero_drift && res.drift_deg[d] == 0.0))
      res.natural_periods = natural_periods(solver, res.mass_matrix_hull, res.restoring_matrix_hull);
    dr.stations = solver.stations().size();
    dr.section_solves = solver.section_solves();
    dr.mass_matrix_travel = solver.mass_matrix();
    dr.restoring_matrix_travel = solver.restoring_matrix();
    res.drifts.push_back(std::move(dr));
  }
  return res;
}

void SeakeepingResults::allocate() {
  data_.assign(drift_deg.size() * speed_m_s.size() * heading_deg.size() * omega_rad_s.size(), ConditionResult{});
}

}  // namespace driftstrip
