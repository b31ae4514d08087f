// SPDX-License-Identifier: GPL-3.0-or-later
// `driftstrip solve CASE.toml -o DIR`: case file -> the library's pipeline (solve_case) -> results ->
// writers (tidy CSV, JSON, SVG plots, index.html, WAMIT files; docs/formats.md#solve-outputs).
#include <fmt/core.h>

#include <algorithm>
#include <memory>
#include <thread>

#include "apps/case_file.h"
#include "apps/cli_common.h"
#include "apps/commands.h"
#include "apps/interrupt.h"
#include "apps/netcdf_output.h"
#include "apps/operability_output.h"
#include "apps/output_folder.h"
#include "apps/progress.h"
#include "apps/solve_outputs.h"
#include "apps/solve_report.h"
#include "apps/solve_setup.h"
#include "geometry/atomic_file.h"
#include "geometry/svg.h"

namespace driftstrip::app {
namespace {

namespace fs = std::filesystem;

struct SolveArgs {
  std::string case_file;
  std::string output;
  int threads = 0;
  std::string netcdf;  ///< also write the results as NetCDF (docs/python.md)
};

/// The tables of one result set into dir: RAOs, exciting forces, coefficients, roll damping, drift forces, the WAMIT
/// files and the sea-state statistics where the case asks for them (the first drift method's folder and the others').
void write_result_tables(const SeakeepingResults& res, const SolveReport& report, const PreparedCase& pc, const SolveCase& c,
                         const fs::path& dir) {
  write_tables(res, report, dir);
  write_roll_damping(res, pc, c, dir);
  write_drift_forces(res, pc, c, dir);
  if (c.wamit) write_wamit_sets(res, pc.sc, dir);
  if (!c.seaways.empty()) write_statistics(res, c, dir);
}

int run_solve(const SolveArgs& a) {
  const SolveCase c = read_case(a.case_file);
  if (a.threads < 0 || a.threads > 256) throw InputError("--threads must be from 1 to 256 (0: the number of cores)");
  const int threads = a.threads > 0 ? a.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // the scatter diagram read (and a bad one told) before the solve, not after it
  const std::vector<ScatterCell> scatter =
      c.operability && !c.operability->scatter_path.empty() ? read_scatter_diagram(c.operability->scatter_path) : std::vector<ScatterCell>{};
  OutputFolder folder(a.output);  // a failed or interrupted run leaves nothing
  const fs::path& tmp = folder.staging();
  const PreparedCase pc = prepare_case(c, threads);

  std::vector<OffsetTable> tables;
  std::vector<std::string> table_labels;
  if (c.offsets) fs::create_directories(tmp / "offsets");
  PipelineHooks hooks;
  const long waves = static_cast<long>(pc.sc.drift_deg.size() * pc.sc.speed_m_s.size() * pc.sc.heading_deg.size() *
                                       pc.sc.omega_rad_s.size());
  Progress progress(waves * static_cast<long>(c.drift_method.size()), "solve");
  std::size_t method = 0;  // the drift method being solved (c.drift_method)
  hooks.progress = [&](long done, long) { progress.update(done + static_cast<long>(method) * waves); };
  hooks.cancel = [] { return interrupted(); };
  hooks.cut = [&](const DriftResult& d) {
    for (const auto& n : d.table.notes) fmt::print(stderr, "note: drift {} deg: {}\n", d.drift_deg, n);
    for (const auto& w : d.warnings) fmt::print(stderr, "warning: drift {} deg: {}\n", d.drift_deg, w);
    // the cuts across the track once: the tau method's sections are the cut at 0 deg, which either method writes
    if (!c.offsets || d.in_cross_flow()) return;
    const std::string label = fmt::format("beta = {:g} deg", d.drift_deg);
    if (std::find(table_labels.begin(), table_labels.end(), label) != table_labels.end()) return;
    write_file_atomic((tmp / fmt::format("offsets/beta_{:g}.off", d.drift_deg)).string(), offset_table_to_text(d.table));
    tables.push_back(d.table);
    table_labels.push_back(label);
  };
  // one solve per drift method: the first one's results are the folder's, a second one's go to a folder of its own
  std::vector<SeakeepingResults> by_method;
  try {
    for (method = 0; method < c.drift_method.size(); ++method) {
      SeakeepingCase sc = pc.sc;
      sc.drift_method = c.drift_method[method] == "tau" ? DriftMethod::Tau : DriftMethod::Asm;
      by_method.push_back(solve_case(sc, hooks));
    }
  } catch (const Cancelled&) {
    throw Interrupted();
  }
  progress.finish();
  SeakeepingResults& res = by_method.front();

  SolveReport report;
  report.case_name = fs::path(c.case_path).filename().string();
  report.lpp_m = c.lpp_m;
  report.breadth_m = pc.breadth_m;
  report.fluid = c.fluid;
  report.results = &res;
  report.body_plan = c.offsets && !tables.empty();
  write_result_tables(res, report, pc, c, tmp);
  if (c.operability) report.figures = write_operability(res, c, scatter, tmp, c.plots);
  if (c.plots) {
    const auto df = write_drift_force_plots(res, pc, c, tmp);
    report.figures.insert(report.figures.end(), df.begin(), df.end());
  }
  if (c.plots && pc.sc.roll_damping && c.damping_model != "fraction") {
    const auto rd = write_roll_damping_plots(res, pc, c, tmp);
    report.figures.insert(report.figures.begin(), rd.begin(), rd.end());
  }
  if (report.body_plan) write_file_atomic((tmp / "offsets/body_plan.svg").string(), offsets_svg(tables, table_labels));
  // the other drift methods: their tables in a folder each, and the comparison beside the first one's
  for (std::size_t m = 1; m < by_method.size(); ++m) {
    const fs::path sub = tmp / c.drift_method[m];
    fs::create_directories(sub);
    SolveReport other = report;
    other.results = &by_method[m];
    write_result_tables(by_method[m], other, pc, c, sub);
    if (c.operability) write_operability(by_method[m], c, scatter, sub, false);
    nlohmann::json s_m = summary_json(c, pc, by_method[m]);
    s_m["drift_method"] = c.drift_method[m];
    s_m["files"].erase("drift_methods.csv");
    write_file_atomic((sub / "summary.json").string(), s_m.dump(2) + "\n");
    write_file_atomic((sub / "README.txt").string(), folder_readme(c, s_m));
  }
  if (by_method.size() > 1) {
    std::vector<std::pair<std::string, const SeakeepingResults*>> sets;
    for (std::size_t m = 0; m < by_method.size(); ++m) sets.emplace_back(c.drift_method[m], &by_method[m]);
    const auto figs = write_drift_method_comparison(sets, report, tmp, c.plots);
    report.figures.insert(report.figures.end(), figs.begin(), figs.end());
  }
  nlohmann::json summary = summary_json(c, pc, res);
  summary["drift_method"] = c.drift_method.front();
  if (by_method.size() > 1) summary["other_drift_methods"] = std::vector<std::string>(c.drift_method.begin() + 1, c.drift_method.end());
  if (c.plots) summary["plots"] = write_solve_report(report, tmp);
  write_file_atomic((tmp / "summary.json").string(), summary.dump(2) + "\n");
  write_file_atomic((tmp / "README.txt").string(), folder_readme(c, summary));
  if (!a.netcdf.empty()) {
    write_file_atomic(a.netcdf, results_netcdf(res, c.fluid, c.lpp_m));
    // the other drift methods beside it: FILE.nc -> FILE_<method>.nc
    for (std::size_t m = 1; m < by_method.size(); ++m) {
      const fs::path nc(a.netcdf);
      write_file_atomic((nc.parent_path() / (nc.stem().string() + "_" + c.drift_method[m] + nc.extension().string())).string(),
                        results_netcdf(by_method[m], c.fluid, c.lpp_m));
    }
  }
  folder.commit();

  const NaturalPeriods& t = res.natural_periods;
  fmt::print(stderr, "GM {:.4g} m; natural periods at zero speed: heave {:.3g} s, roll {:.3g} s, pitch {:.3g} s\n", pc.gm_m, t.heave_s,
             t.roll_s, t.pitch_s);
  fmt::print(stderr,
             "solved {} waves ({} overtaken by the ship, {} skipped with |omega_e| < {} rad/s) for {} drift angles; results in {}\n",
             static_cast<long>(res.size()) - res.skipped, res.overtaken, res.skipped, kMinEncounterFrequency, res.drift_deg.size(),
             a.output);
  if (by_method.size() > 1)
    fmt::print(stderr, "(those of drift method {}; the others' in {}/<method>/, all of them side by side in drift_methods.csv{})\n",
               c.drift_method.front(), a.output, a.netcdf.empty() ? "" : "; the others' NetCDF files beside the first as FILE_<method>.nc");
  return kExitOk;
}

}  // namespace

void add_solve_command(CLI::App& app, int& exit_code) {
  auto sa = std::make_shared<SolveArgs>();
  auto* s = app.add_subcommand("solve", "ship motions for every drift angle, speed, heading and wave of a case, and their statistics, mean forces and operability where the case asks");
  s->add_option("CASE", sa->case_file, "TOML case file (docs/formats.md)")->required();
  s->add_option("-o,--output", sa->output, "output folder (replaced if it holds an earlier driftstrip result)")->required();
  s->add_option("--threads", sa->threads,
                "worker threads for the section solves (0: one per core); results are identical for any number")
      ->capture_default_str();
  s->add_option("--netcdf", sa->netcdf, "also write the results to this NetCDF file (the Dataset of driftstrip.to_xarray, docs/python.md)");
  s->callback([sa, &exit_code] { exit_code = run_solve(*sa); });
}

}  // namespace driftstrip::app
