// SPDX-License-Identifier: GPL-3.0-or-later
// `driftstrip equilibrium CASE.toml -o DIR`: the drift angle at which the hull's side force balances the case's
// steady load ([equilibrium]: a given force, wind, the mean wave drift force of a [[seaway]]) at each speed, the
// force balance plotted against beta, and the motions at that angle (docs/theory.md section 10).
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "apps/case_file.h"
#include "apps/cli_common.h"
#include "apps/commands.h"
#include "apps/interrupt.h"
#include "apps/output_folder.h"
#include "apps/solve_outputs.h"
#include "apps/solve_report.h"
#include "apps/solve_setup.h"
#include "geometry/atomic_file.h"
#include "geometry/svg.h"
#include "solver/pipeline/equilibrium.h"

namespace driftstrip::app {
namespace {

namespace fs = std::filesystem;

struct EquilibriumArgs {
  std::string case_file, output;
  int threads = 0;
};

int run_equilibrium(const EquilibriumArgs& a) {
  const SolveCase c = read_case(a.case_file);
  if (c.drift_method != std::vector<std::string>{"asm"})
    throw InputError(a.case_file + ": [conditions] drift_method: driftstrip equilibrium balances the wave drift force of the "
                     "ASM (the tau method has no mean wave forces yet); leave drift_method out or set it to \"asm\"");
  if (!c.equilibrium) throw InputError(c.case_path + ": missing table [equilibrium] with the steady load (docs/formats.md#case-file)");
  const EquilibriumSpec& eq = *c.equilibrium;
  const int threads = a.threads > 0 ? a.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  OutputFolder folder(a.output);
  const fs::path& tmp = folder.staging();
  PreparedCase pc = prepare_case(c, threads);
  SeakeepingCase& sc = pc.sc;
  // the wave drift force is taken from the case's drift angles, interpolated in beta
  std::vector<Seaway> sea;
  if (!eq.seaway.empty()) {
    for (std::size_t q = 0; q < c.seaways.size(); ++q)
      if (c.seaways[q].name == eq.seaway) sea.push_back(case_seaways(c)[q]);
    if (sc.drift_deg.size() < 2)
      throw InputError(c.where("conditions", "drift_deg") + ": the equilibrium with a wave drift force needs two or more drift angles to "
                                                            "interpolate the force between (e.g. [0, 5, 10])");
  }
  PipelineHooks hooks;
  hooks.cancel = [] { return interrupted(); };
  SeakeepingResults res;
  try {
    res = solve_case(sc, hooks);
  } catch (const Cancelled&) {
    throw Interrupted();
  }
  const std::vector<SeawayMeanForce> wave = sea.empty() ? std::vector<SeawayMeanForce>{} : seaway_mean_forces(res, sea);
  const HydrostaticData& hd = sc.hydro_hull;
  HullSideForceModel hull;
  hull.lpp_m = c.lpp_m;
  hull.beam_m = pc.breadth_m;
  hull.draft_m = c.draft_m - (pc.mesh_hydrostatics ? pc.mesh_hydrostatics->keel_z_m : 0.0);
  hull.block_coefficient = hd.volume_m3 / (hull.lpp_m * hull.beam_m * hull.draft_m);
  hull.rho_kg_m3 = c.fluid.rho_kg_m3;
  WindLoad wind;
  if (eq.wind) wind = {eq.wind_speed_m_s, eq.wind_from_deg, eq.wind_lateral_area_m2, eq.wind_length_m, eq.wind_c_y, eq.wind_c_n};
  const double max_drift = eq.max_drift_deg * M_PI / 180;
  std::ostringstream o;
  o << "froude,speed_m_s,found,drift_deg,load_y_n,given_y_n,wind_y_n,wave_y_n,hull_y_n,load_n_n_m,hull_n_n_m,rudder_moment_n_m\n";
  std::vector<std::pair<std::string, std::string>> figures;
  fs::create_directories(tmp / "plots");
  std::vector<std::pair<std::size_t, double>> found;  // speed index, beta
  // the case solved at one drift angle and speed (the refinement's solves, the motions at an equilibrium)
  auto solve_one = [&](double beta_deg, double speed) {
    SeakeepingCase at = sc;
    at.drift_deg = {beta_deg};
    at.speed_m_s = {speed};
    try {
      return solve_case(at, hooks);
    } catch (const Cancelled&) {
      throw Interrupted();
    }
  };
  std::vector<std::optional<SeakeepingResults>> at_equilibrium(res.speed_m_s.size());  // the last solve at each balance
  constexpr int kMaxRefinements = 6;
  for (std::size_t s = 0; s < res.speed_m_s.size(); ++s) {
    const double u = res.speed_m_s[s], fr = u / std::sqrt(c.fluid.g_m_s2 * c.lpp_m);
    bool outside = false;
    // the wave drift force in hull axes at beta: travel-frame (0, F_y) turned by beta, linear between the drift angles
    std::vector<std::tuple<double, double, double>> pts;  // beta, Y_hull, N at the case's drift angles
    for (const SeawayMeanForce& f : wave)
      if (f.speed == s && f.lateral) {
        const double b = res.drifts[f.drift].drift_rad();
        pts.emplace_back(b, std::cos(b) * f.sway_n, f.yaw_n_m);
      }
    std::sort(pts.begin(), pts.end());
    // the table: linear between the solved drift angles, held beyond them
    auto table_at = [&](double beta) -> std::pair<double, double> {
      if (pts.size() < 2) return pts.empty() ? std::make_pair(0.0, 0.0) : std::make_pair(std::get<1>(pts[0]), std::get<2>(pts[0]));
      if (beta < std::get<0>(pts.front()) || beta > std::get<0>(pts.back())) outside = true;
      const double bb = std::clamp(beta, std::get<0>(pts.front()), std::get<0>(pts.back()));
      std::size_t k = 0;
      while (k + 2 < pts.size() && std::get<0>(pts[k + 1]) < bb) ++k;
      const auto &p0 = pts[k], &p1 = pts[k + 1];
      const double t = (bb - std::get<0>(p0)) / (std::get<0>(p1) - std::get<0>(p0));
      return {std::get<1>(p0) + t * (std::get<1>(p1) - std::get<1>(p0)), std::get<2>(p0) + t * (std::get<2>(p1) - std::get<2>(p0))};
    };
    // The wave drift force depends on beta: the ship is solved at the balance's angle and balanced again until the
    // angle moves by less than 0.001 deg. From the second such solve on, the force is the line through the last two
    // (a secant step: the table's broken line through every angle converged only linearly, 0.27 a step on a steep
    // case); the motions of the last solve are those at the equilibrium.
    std::vector<std::tuple<double, double, double>> recent;  // the re-solves, in order
    auto wave_at = [&](double beta) -> std::pair<double, double> {
      if (recent.size() < 2) return table_at(beta);
      const auto &p0 = recent[recent.size() - 2], &p1 = recent.back();
      const double t = (beta - std::get<0>(p0)) / (std::get<0>(p1) - std::get<0>(p0));
      return {std::get<1>(p0) + t * (std::get<1>(p1) - std::get<1>(p0)), std::get<2>(p0) + t * (std::get<2>(p1) - std::get<2>(p0))};
    };
    const auto w = eq.wind ? wind.force() : std::make_pair(0.0, 0.0);
    auto load_with = [&](const std::pair<double, double>& wv) {
      return std::make_pair(eq.lateral_force_n + w.first + wv.first, eq.yaw_moment_n_m + w.second + wv.second);
    };
    auto load = [&](double beta) { return load_with(wave_at(beta)); };
    auto solve_at = [&](double beta_deg) { return solve_one(beta_deg, u); };
    DriftEquilibrium e = equilibrium_drift(hull, u, load, max_drift);
    double solved_deg = NAN;
    int refinements = 0;
    bool converged = sea.empty();
    while (!sea.empty() && refinements < kMaxRefinements && u > 0) {
      double target = 0;
      if (e.found) {
        target = e.drift_rad * 180 / M_PI;
        if (std::abs(target - solved_deg) < 1e-3) {
          converged = true;
          break;
        }
      } else {
        // no balance within the bracket with the table's force held beyond its angles: solve at the bracket's end
        // the load pushes towards, so that the force there is the ship's own, not the nearest angle's
        target = (load(0.0).first >= 0 ? 1.0 : -1.0) * eq.max_drift_deg;
        if (target == solved_deg) break;  // solved there already: no equilibrium within the bracket
      }
      at_equilibrium[s] = solve_at(target);
      solved_deg = target;
      ++refinements;
      for (const SeawayMeanForce& f : seaway_mean_forces(*at_equilibrium[s], sea))
        if (f.lateral) {
          const double b = at_equilibrium[s]->drifts[f.drift].drift_rad();
          pts.emplace_back(b, std::cos(b) * f.sway_n, f.yaw_n_m);
          recent.push_back(pts.back());
        }
      std::sort(pts.begin(), pts.end());
      pts.erase(std::unique(pts.begin(), pts.end(), [](const auto& p, const auto& q) { return std::get<0>(p) == std::get<0>(q); }), pts.end());
      if (recent.size() >= 2 && std::get<0>(recent[recent.size() - 2]) == std::get<0>(recent.back())) recent.pop_back();
      e = equilibrium_drift(hull, u, load, max_drift);
    }
    if (e.found && !converged && !sea.empty() && u > 0 && std::abs(e.drift_rad * 180 / M_PI - solved_deg) >= 1e-3)
      at_equilibrium[s] = solve_at(e.drift_rad * 180 / M_PI);  // the motions at the angle reported, converged or not
    outside = false;
    (void)wave_at(e.drift_rad);  // is the equilibrium itself inside the drift angles the wave force was solved at?
    if (!e.found) {
      fmt::print(stderr, "warning: Fn {:.3f}: the hull's side force within +-{} deg does not balance the load ({}): no equilibrium{}\n", fr,
                 eq.max_drift_deg, num10(load(0).first), u == 0 ? " at zero speed (a ship at rest drifts with any lateral load)" : "");
      at_equilibrium[s].reset();
    } else {
      if (outside && !converged)
        fmt::print(stderr, "warning: Fn {:.3f}: the equilibrium drift {:.3g} deg lies outside the drift angles solved; the wave drift force "
                           "there is the nearest one's\n",
                   fr, e.drift_rad * 180 / M_PI);
      if (!converged)
        fmt::print(stderr, "warning: Fn {:.3f}: the drift angle still moved by {:.3g} deg after {} solves at the balance's angle; the last "
                           "balance is reported, with the motions solved at it\n",
                   fr, std::abs(e.drift_rad * 180 / M_PI - solved_deg), refinements);
      found.emplace_back(s, e.drift_rad * 180 / M_PI);
      fmt::print("Fn {:.3f}: wave drift force re-solved at {} drift angle{} ({})\n", fr, refinements, refinements == 1 ? "" : "s",
                 converged ? (sea.empty() ? "no sea state in the load" : "the angle within 0.001 deg") : "not converged");
    }
    const auto wv = wave_at(e.drift_rad);
    o << num10(fr) << "," << num10(u) << "," << (e.found ? "true" : "false") << "," << num10(e.drift_rad * 180 / M_PI) << ","
      << num10(e.load_y_n) << "," << num10(eq.lateral_force_n) << "," << num10(w.first) << "," << num10(wv.first) << ","
      << num10(e.hull_y_n) << "," << num10(e.load_n_n_m) << "," << num10(e.hull_n_n_m) << "," << num10(e.rudder_moment_n_m) << "\n";
    if (!c.plots) continue;
    LinePlot plot;
    plot.title = fmt::format("steady lateral force balance, Fn {:.3f}{}", fr,
                             e.found ? fmt::format(": drift {:.3g} deg", e.drift_rad * 180 / M_PI) : std::string(": none"));
    plot.x_label = "drift angle beta (deg)";
    plot.y_label = "lateral force along +y (to port) (kN)";
    plot.y_from_zero = false;
    // the load's parts beside its total, so that one sees what drives the drift (kN: the ticks stay short)
    PlotSeries l{"load (total)", {}, {}}, h{"-hull force (Kijima)", {}, {}};
    PlotSeries pw{"wind", {}, {}}, pv{"wave drift", {}, {}}, pg{"given force", {}, {}};
    plot.footnote = "hull axes; hull: Kijima et al. 1990; wave drift linear between the solved drift angles, held beyond them; docs/conventions.md";
    // around the crossing: three times the angle, at least 5 deg, within the bracket
    const double span = std::min(max_drift, std::max(5 * M_PI / 180, 3 * std::abs(e.found ? e.drift_rad : 0.0)));
    for (int i = 0; i <= 60; ++i) {
      const double b = -span + 2 * span * i / 60, deg = b * 180 / M_PI;
      l.x.push_back(deg), l.y.push_back(1e-3 * load_with(table_at(b)).first);
      h.x.push_back(deg), h.y.push_back(-1e-3 * hull.hull_force(b, u).first);
      pw.x.push_back(deg), pw.y.push_back(1e-3 * w.first);
      pv.x.push_back(deg), pv.y.push_back(1e-3 * table_at(b).first);
      pg.x.push_back(deg), pg.y.push_back(1e-3 * eq.lateral_force_n);
    }
    plot.series = {l, h};
    if (eq.wind) plot.series.push_back(pw);
    if (!pts.empty()) plot.series.push_back(pv);
    if (eq.lateral_force_n != 0) plot.series.push_back(pg);
    const std::string name = fmt::format("plots/equilibrium_fn{:.3f}.svg", fr);
    write_file_atomic((tmp / name).string(), line_plot_svg(plot));
    figures.emplace_back(name, plot.title);
  }
  write_file_atomic((tmp / "equilibrium.csv").string(), o.str());
  // the motions at each equilibrium
  for (const auto& [s, beta] : found) {
    // the last refinement's solve (within 0.001 deg of beta), or, without a sea state in the load, a solve at beta
    if (!at_equilibrium[s]) {
      at_equilibrium[s] = solve_one(beta, res.speed_m_s[s]);
    }
    const SeakeepingResults& r = *at_equilibrium[s];
    SolveReport report;
    report.case_name = fs::path(c.case_path).filename().string();
    report.lpp_m = c.lpp_m;
    report.breadth_m = pc.breadth_m;
    report.fluid = c.fluid;
    report.results = &r;
    const fs::path sub = tmp / fmt::format("at_equilibrium_fn{:.3f}", r.speed_m_s[0] / std::sqrt(c.fluid.g_m_s2 * c.lpp_m));
    fs::create_directories(sub);
    write_tables(r, report, sub);
    if (!c.seaways.empty()) write_statistics(r, c, sub);  // how the ship moves at that angle, in the case's seas
  }
  std::string readme = fmt::format("driftstrip {} equilibrium of {}\n\nequilibrium.csv\n  per speed: the drift angle where the hull's side "
                                   "force balances the steady load, the load's parts, the hull's reaction and the rudder moment left "
                                   "(docs/formats.md#equilibrium-outputs)\nplots/equilibrium_fn*.svg\n  the force balance against beta\n"
                                   "at_equilibrium_fn*/\n  raos.csv, excitation.csv, coefficients.csv at that drift angle; statistics.csv in the case's sea states "
                                   "(docs/formats.md)\n",
                                   kVersion, c.case_path);
  write_file_atomic((tmp / "README.txt").string(), readme);
  nlohmann::json summary;
  summary["driftstrip_version"] = kVersion;
  summary["case"] = c.case_path;
  summary["conventions"] = "docs/conventions.md";
  summary["hull_side_force"] = {{"model", "Kijima et al. 1990, even keel"},     {"y_beta", hull.y_beta()},
                                {"y_beta_beta", hull.y_beta_beta()},          {"n_beta", hull.n_beta()},
                                {"n_beta_beta", hull.n_beta_beta()},          {"lpp_m", hull.lpp_m},
                                {"beam_m", hull.beam_m},                      {"draft_m", hull.draft_m},
                                {"block_coefficient", hull.block_coefficient}};
  for (const auto& [s, beta] : found) summary["equilibrium_drift_deg"].push_back({{"speed_m_s", res.speed_m_s[s]}, {"drift_deg", beta}});
  write_file_atomic((tmp / "summary.json").string(), summary.dump(2) + "\n");
  folder.commit();
  for (const auto& [s, beta] : found)
    fmt::print("Fn {:.3f}: equilibrium drift {:.4g} deg\n", res.speed_m_s[s] / std::sqrt(c.fluid.g_m_s2 * c.lpp_m), beta);
  fmt::print("results in {}\n", a.output);
  return 0;
}

}  // namespace

void add_equilibrium_command(CLI::App& app, int& exit_code) {
  auto ea = std::make_shared<EquilibriumArgs>();
  auto* s = app.add_subcommand("equilibrium", "the drift angle at which the hull's side force balances a steady load (wind, wave drift, given)");
  s->add_option("CASE", ea->case_file, "TOML case file with an [equilibrium] table (docs/formats.md)")->required();
  s->add_option("-o,--output", ea->output, "output folder (replaced if it holds an earlier driftstrip result)")->required();
  s->add_option("--threads", ea->threads, "worker threads (0: one per core)")->capture_default_str();
  s->callback([ea, &exit_code] { exit_code = run_equilibrium(*ea); });
}

}  // namespace driftstrip::app
