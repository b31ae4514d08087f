// SPDX-License-Identifier: GPL-3.0-or-later
// `driftstrip solve CASE.toml -o DIR`: the whole pipeline for every drift angle, speed, heading
// and wave of a case; writes tidy CSV, JSON and SVG plots (docs/formats.md#solve-outputs).
#include <fmt/core.h>

#include <filesystem>
#include <map>
#include <optional>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "apps/case_file.h"
#include "apps/cli_common.h"
#include "apps/commands.h"
#include "apps/interrupt.h"
#include "apps/progress.h"
#include "apps/solve_report.h"
#include "apps/solve_setup.h"
#include "apps/wamit_output.h"
#include "geometry/atomic_file.h"
#include "geometry/hydrostatics.h"
#include "geometry/slicing.h"
#include "geometry/svg.h"
#include "solver/seakeeping.h"

namespace driftstrip::app {
namespace {

namespace fs = std::filesystem;

const char* kModes[5] = {"sway", "heave", "roll", "pitch", "yaw"};

std::string g17(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

/// A 5x5 matrix as rows (sway, heave, roll, pitch, yaw), for summary.json.
nlohmann::json matrix_json(const Matrix5d& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 5; ++i) {
    std::vector<double> row;
    for (int j = 0; j < 5; ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

struct SolveArgs {
  std::string case_file;
  std::string output;
  int threads = 0;
};

/// Natural period of hull-frame mode j at zero speed by fixed-point iteration on
/// omega = sqrt(C/(M + A(omega))), with the added mass of the travel-frame strips turned into
/// hull axes: the travel-frame diagonal would mix the hull's roll and pitch at a drift angle.
double natural_period(SeakeepingSolver& s, int j, const Matrix5d& M, const Matrix5d& C, double beta) {
  if (!(C(j, j) > 0)) return NAN;
  double w = std::sqrt(C(j, j) / M(j, j));
  for (int it = 0; it < 40; ++it) {
    const double a = travel_to_hull_matrix(s.coefficients(w, 0.0).added_mass, beta)(j, j);
    if (!(M(j, j) + a > 0)) return NAN;
    const double wn = std::sqrt(C(j, j) / (M(j, j) + a));
    if (std::abs(wn - w) < 1e-6 * w) {
      w = wn;
      break;
    }
    w = 0.5 * (w + wn);
  }
  return 2 * M_PI / w;
}

/// Largest waterline breadth across the track over length along it for which the drift results are in the
/// method's range: strip theory assumes a hull slender along the direction of travel (Newman 1978, as Ramli 2009
/// ch. 1 states it); 1/3 is where ordinary strip theory is still used on full, beamy hulls (L/B about 3).
constexpr double kMaxTravelBreadthRatio = 1.0 / 3.0;


int run_solve(const SolveArgs& a) {
  const SolveCase c = read_case(a.case_file);
  const int threads = a.threads > 0 ? a.threads : std::max(1u, std::thread::hardware_concurrency());
  if (a.threads < 0 || a.threads > 256) throw InputError("--threads must be from 1 to 256 (0: the number of cores)");
  // Output goes to a temporary folder renamed into place at the end: a failed run leaves nothing.
  // Normalise the folder ("res/" and "res" are the same; "." or a parent of the working folder
  // would be deleted on replacement, so they are refused).
  fs::path out = fs::absolute(a.output).lexically_normal();
  if (!out.has_filename()) out = out.parent_path();
  const fs::path cwd = fs::current_path();
  for (fs::path p = cwd; !p.empty(); p = p.parent_path()) {
    if (p == out) throw InputError(a.output + ": the output folder would contain the working folder: choose a new folder for -o");
    if (p == p.parent_path()) break;
  }
  if (fs::exists(out) && !(fs::is_directory(out) && (fs::exists(out / "summary.json") || fs::is_empty(out))))
    throw InputError(a.output + ": exists and is not a driftstrip output folder (no summary.json): choose another -o");
  const fs::path tmp = out.parent_path() / (out.filename().string() + ".partial");
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  struct Cleanup {
    fs::path p;
    bool keep = false;
    ~Cleanup() {
      std::error_code ec;
      if (!keep) fs::remove_all(p, ec);
    }
  } cleanup{tmp};

  // The hull: a mesh (cut at every drift angle of the case) or one offset table (its own cut).
  // Both give the hull-frame waterplane and volume data about (0, 0, waterline).
  TriangleMesh mesh;
  double zw = 0, breadth = 0;
  std::optional<Hydrostatics> h0;
  std::optional<OffsetTable> table;
  HydrostaticData hd;
  std::vector<double> drift_deg = c.drift_deg;
  if (!c.offsets_path.empty()) {
    table = parse_offset_table(read_file(c.offsets_path), c.offsets_path);
    if (drift_deg.size() != 1 || drift_deg[0] != table->drift_deg) {
      if (!(drift_deg.size() == 1 && drift_deg[0] == 0.0))  // 0 is the default: take the table's
        throw InputError(c.case_path + ": [conditions] drift_deg: the offset table " + c.offsets_path + " is cut at " +
                         g17(table->drift_deg) + " deg; give drift_deg = [" + g17(table->drift_deg) + "] or a mesh");
      drift_deg = {table->drift_deg};
    }
    if (std::abs(table->draft_m - c.draft_m) > 1e-6 * c.draft_m)
      throw InputError(c.case_path + ": [hull] draft_m = " + g17(c.draft_m) + " m, but the offset table is cut at " +
                       g17(table->draft_m) + " m");
    hd = table_hydrostatics_hull(*table, c.fluid.rho_kg_m3, c.fluid.g_m_s2);
    for (const auto& st : table->stations) {
      const auto hb = half_breadths(st, 0.0);
      if (!std::isnan(hb[0])) breadth = std::max(breadth, hb[0] + hb[1]);
    }
  } else {
    FrameArgs fa;
    fa.units = c.units;
    fa.up = c.up;
    fa.translate = fmt::format("{:.17g},{:.17g},{:.17g}", c.translate_m.x(), c.translate_m.y(), c.translate_m.z());
    fa.accept_defects = c.accept_defects;
    zw = c.draft_m;  // the draft is measured from the baseline z = 0: it is the waterline z
    mesh = load_hull(c.mesh_path, fa, zw);
    HydrostaticsOptions hopt;
    hopt.rho_kg_m3 = c.fluid.rho_kg_m3;
    hopt.lpp_m = c.lpp_m;
    try {
      h0 = compute_hydrostatics(mesh, zw, hopt);
    } catch (const InputError& e) {
      throw InputError(c.where("hull", c.key_lines.count("hull.waterline_z_m") ? "waterline_z_m" : "draft_m") + ": " + e.what() +
                       " (mesh " + c.mesh_path + ")");
    }
    warn_design_frame(c.mesh_path, mesh, *h0, true);
    hd = hydrostatic_data(*h0, c.fluid.rho_kg_m3, c.fluid.g_m_s2);
    breadth = h0->waterline_breadth_m;
  }
  const double volume = hd.volume_m3;
  const Eigen::Vector3d cob = hd.centre_of_buoyancy_m;  // hull frame, z from the waterline
  const double z_g = c.kg_m - c.draft_m;                // centre of gravity from the waterline
  // GM_T = int y^2 dA / V + z_B - z_G about the centreline (C44 / (rho g V) for m = rho V).
  const double gm = (hd.int_y2_dA_m4 - hd.int_y_dA_m3 * hd.int_y_dA_m3 / hd.waterplane_area_m2) / volume + cob.z() - z_g;
  if (!(gm > 0))
    throw UnusableInputError(c.where("mass", "kg_m") + " = " + g17(c.kg_m) +
                             " m is at or above the transverse metacentre (KM = " + g17(gm + c.kg_m) +
                             " m above the baseline): the ship is unstable (GM = " + g17(gm) + " m)");
  if (c.mass_kg) {
    // with a mass other than rho V the roll restoring is rho g (int y^2 dA + V z_B) - m g z_G
    const double c44 = c.fluid.rho_kg_m3 * c.fluid.g_m_s2 * (hd.int_y2_dA_m4 + volume * cob.z()) - *c.mass_kg * c.fluid.g_m_s2 * z_g;
    if (!(c44 > 0))
      throw UnusableInputError(c.where("mass", "mass_kg") + " = " + g17(*c.mass_kg) + " kg with kg_m = " + g17(c.kg_m) +
                               " m leaves no roll restoring (C44 = " + g17(c44) + " N m): the ship is unstable");
    if (std::abs(*c.mass_kg / (c.fluid.rho_kg_m3 * volume) - 1) > 0.01)
      fmt::print(stderr, "warning: mass_kg differs from rho V = {:.6g} kg by more than 1 %: the ship does not float at the given draft\n",
                 c.fluid.rho_kg_m3 * volume);
  }

  const MassProperties mh = case_mass_properties(c, volume, cob);
  const Eigen::Vector3d& k = c.radius_of_gyration_m;
  if (std::abs(mh.cog_m.x() - cob.x()) > 0.005 * c.lpp_m)
    fmt::print(
        stderr,
        "warning: LCG {:.3f} m differs from the LCB {:.3f} m: the ship would trim; the motions are linearised about even keel\n",
        mh.cog_m.x(), cob.x());

  std::vector<double> speeds;
  for (double f : c.froude) speeds.push_back(f * std::sqrt(c.fluid.g_m_s2 * c.lpp_m));
  for (double kn : c.speed_kn) speeds.push_back(kn * 1852.0 / 3600.0);
  std::vector<double> omegas = c.omega_rad_s;
  for (double r : c.wavelength_over_lpp) omegas.push_back(std::sqrt(c.fluid.g_m_s2 * 2 * M_PI / (r * c.lpp_m)));

  std::ostringstream raos, exc, coef;
  const std::string keys = "drift_deg,heading_deg,froude,speed_m_s,omega_rad_s,omega_e_rad_s,wavelength_over_lpp,frame,mode,";
  // Every CSV starts with its header row (pandas.read_csv reads it as it is); what the columns mean is in
  // summary.json ("files"), README.txt beside them and docs/formats.md.
  raos << keys << "amplitude,phase_deg,amplitude_nondim\n";
  exc << keys << "amplitude,phase_deg,amplitude_nondim\n";
  coef << "drift_deg,froude,speed_m_s,omega_e_rad_s,mode_i,mode_j,added_mass,damping\n";

  SolveReport report;
  report.case_name = fs::path(c.case_path).filename().string();
  report.drift_deg = drift_deg;
  report.heading_deg = c.heading_deg;
  report.speed_m_s = speeds;
  report.lpp_m = c.lpp_m;
  report.breadth_m = breadth;
  report.fluid = c.fluid;
  nlohmann::json summary;
  summary["conventions"] = "docs/conventions.md";
  summary["driftstrip_version"] = kVersion;
  summary["files"] = {
      {"raos.csv",
       "motions at the centre of gravity per wave amplitude A: amplitude m/m (sway, heave) or rad/m (roll, pitch, yaw); "
       "amplitude_nondim per A or per kA; phase_deg a lead on the wave crest at the origin (0 below 1e-9 of the wave's "
       "largest response); frame travel or hull; overtaken waves at |omega_e| with conjugated amplitudes"},
      {"excitation.csv",
       "exciting forces (N/m) and moments (N m/m) about the origin per wave amplitude; amplitude_nondim: sway, heave / "
       "(rho g A L B), roll / (rho g A L B^2), pitch, yaw / (rho g A L^2 B)"},
      {"coefficients.csv", "3D added mass and damping, travel axes, about the origin (midship, waterline), SI"}};
  summary["case"] = c.case_path;
  summary["hull"] = c.mesh_path.empty() ? c.offsets_path : c.mesh_path;
  summary["hydrostatics"] = {
      {"draft_m", c.draft_m},
      {"volume_m3", volume},
      {"displacement_t", c.fluid.rho_kg_m3 * volume / 1000},
      {"center_of_buoyancy_m_from_waterline", {cob.x(), cob.y(), cob.z()}},
      {"waterplane_area_m2", hd.waterplane_area_m2},
      {"center_of_flotation_m", {hd.int_x_dA_m3 / hd.waterplane_area_m2, hd.int_y_dA_m3 / hd.waterplane_area_m2}},
      {"gm_transverse_m", gm},
      {"from", h0 ? "mesh" : "offset table stations"}};
  if (h0) {
    summary["hydrostatics"]["bm_transverse_m"] = h0->bm_transverse_m;
    summary["hydrostatics"]["bm_longitudinal_m"] = h0->bm_longitudinal_m;
    summary["hydrostatics"]["block_coefficient"] = h0->block_coefficient;
  }
  summary["mass"] = {{"mass_kg", mh.mass_kg},
                     {"mass_matrix_hull", matrix_json(rigid_body_mass_matrix(mh))},
                     {"restoring_matrix_hull", matrix_json(hydrostatic_restoring(hd, mh))},
                     {"matrices", "about the origin (midship, waterline), modes sway, heave, roll, pitch, yaw; SI"},
                     {"cog_m_hull_frame_from_waterline", {mh.cog_m.x(), mh.cog_m.y(), mh.cog_m.z()}},
                     {"kg_m", c.kg_m},
                     {"radius_of_gyration_m", {k.x(), k.y(), k.z()}}};
  summary["inputs"] = {{"lpp_m", c.lpp_m},
                       {"rho_kg_m3", c.fluid.rho_kg_m3},
                       {"g_m_s2", c.fluid.g_m_s2},
                       {"stations", c.stations},
                       {"panels", c.panels},
                       {"spacing", c.spacing},
                       {"irregular_frequency_removal", c.irregular_frequency_removal},
                       {"roll_critical_fraction", c.roll_critical_fraction},
                       {"drift_deg", drift_deg},
                       {"heading_deg", c.heading_deg},
                       {"speed_m_s", speeds},
                       {"omega_rad_s", omegas}};
  nlohmann::json per_drift = nlohmann::json::array();

  // results[(beta, heading, speed)] -> per omega
  std::map<std::tuple<double, double, double>, std::vector<ConditionResult>> results;
  const long total = static_cast<long>(drift_deg.size() * c.heading_deg.size() * speeds.size() * omegas.size());
  Progress progress(total, "solve");
  long done = 0, skipped = 0;
  std::vector<OffsetTable> tables;
  std::vector<std::string> table_labels;
  if (c.offsets) fs::create_directories(tmp / "offsets");
  ProblemOptions po;
  po.stations = c.stations;
  po.panels = c.panels;
  po.spacing = c.spacing == "cosine" ? StationSpacing::Cosine : StationSpacing::Uniform;
  po.rho_kg_m3 = c.fluid.rho_kg_m3;
  po.g_m_s2 = c.fluid.g_m_s2;
  po.irregular_frequency_removal = c.irregular_frequency_removal;
  po.roll_damping = std::make_shared<FractionOfCriticalRollDamping>(c.roll_critical_fraction);
  po.lpp_m = c.lpp_m;
  po.source = c.mesh_path;
  // Hull-frame mass and restoring: the natural periods are the ship's own. At zero speed the drift
  // angle only turns the cut, and an oblique cut approximates the hull's own sections less well the
  // larger beta (roll period 2.49 s at beta 0, 4.37 s from an 80-degree cut of the same Wigley hull):
  // so they come from the hull cut across its own centreline, once for every drift angle of the case.
  const Matrix5d M = rigid_body_mass_matrix(mh);
  const Matrix5d C = hydrostatic_restoring(hd, mh);
  auto natural_periods = [&](SeakeepingSolver& s, double beta) {
    return nlohmann::json{{"heave", natural_period(s, 1, M, C, beta)},
                          {"roll", natural_period(s, 2, M, C, beta)},
                          {"pitch", natural_period(s, 3, M, C, beta)}};
  };
  nlohmann::json natural;
  if (!table) {
    SeakeepingSolver own(make_problem(mesh, zw, 0.0, mh, po));
    natural = natural_periods(own, 0.0);
  }
  long overtaken = 0;
  for (double beta_deg : drift_deg) {
    const double beta = beta_deg * M_PI / 180.0;
    SeakeepingProblem p = table ? make_problem(*table, mh, po) : make_problem(mesh, zw, beta_deg, mh, po);
    for (const auto& n : p.table.notes) fmt::print(stderr, "note: drift {} deg: {}\n", beta_deg, n);
    {
      // Strip theory rests on a hull slender along the direction of travel (docs/theory.md, range of
      // validity): the cut hull's waterline breadth across the track against its length along it.
      double ymin = INFINITY, ymax = -INFINITY;
      for (const auto& st : p.table.stations)
        for (const auto& piece : st.pieces)
          if (!piece.submerged && !piece.points.empty()) {
            ymin = std::min({ymin, piece.points.front().x(), piece.points.back().x()});
            ymax = std::max({ymax, piece.points.front().x(), piece.points.back().x()});
          }
      const double ratio = (ymax - ymin) / (p.table.x_max_m - p.table.x_min_m);
      if (ratio > kMaxTravelBreadthRatio)
        fmt::print(stderr,
                   "warning: drift {} deg: the hull is {:.3g} times as wide across its track as it is long along it (above "
                   "{:.3g}): strip theory's slenderness no longer holds and the drift results are outside the method's range "
                   "(docs/theory.md, range of validity)\n",
                   beta_deg, ratio, kMaxTravelBreadthRatio);
    }
    if (c.offsets) {
      const std::string name = fmt::format("offsets/beta_{:g}.off", beta_deg);
      write_file_atomic((tmp / name).string(), offset_table_to_text(p.table));
      tables.push_back(p.table);
      table_labels.push_back(fmt::format("beta = {:g} deg", beta_deg));
    }
    SeakeepingSolver solver(std::move(p));
    {
      // All encounter frequencies of this drift angle, solved up front on the worker threads.
      std::vector<double> we;
      for (double speed : speeds)
        for (double chi : c.heading_deg)
          for (double w : omegas) we.push_back(make_wave_condition(w, speed, chi * M_PI / 180.0, c.fluid.g_m_s2).omega_e_rad_s);
      check_interrupt();
      try {
        solver.precompute(we, threads, [] { return interrupted(); });
      } catch (const Cancelled&) {
        throw Interrupted();
      }
      check_interrupt();
    }
    std::set<std::pair<double, double>> coef_done;
    for (double speed : speeds)
      for (double chi : c.heading_deg) {
        auto& list = results[{beta_deg, chi, speed}];
        for (double w : omegas) {
          check_interrupt();
          ConditionResult r = solver.solve(speed, chi, w);
          progress.update(++done);
          if (!r.solved) {
            ++skipped;  // only |omega_e| < kMinEncounterFrequency
            fmt::print(stderr, "note: drift {} deg, heading {} deg, Fn {:.3f}, omega {:.4f} rad/s: {}\n", beta_deg, chi, r.froude,
                       w, r.note);
            list.push_back(r);
            continue;
          }
          overtaken += r.encounter_reversed;
          const double kw = r.wave_number_1_m;
          auto row = [&](std::ostringstream& o, const char* frame, int j, std::complex<double> v, double nondim, double largest) {
            // The phase of a response that is round-off (a sway of 1e-14 in head seas at beta = 0) is noise:
            // below kPhaseFloor of the wave's largest nondimensional response it is written as 0.
            const double phase = nondim > kPhaseFloor * largest ? std::arg(v) * 180 / M_PI : 0.0;
            o << g17(beta_deg) << "," << g17(chi) << "," << g17(r.froude) << "," << g17(speed) << "," << g17(w) << ","
              << g17(r.omega_e_rad_s) << "," << g17(r.wavelength_over_lpp) << "," << frame << "," << kModes[j] << ","
              << g17(std::abs(v)) << "," << g17(phase) << "," << g17(nondim) << "\n";
          };
          for (const char* frame : {"travel", "hull"}) {
            const Vector5cd& m = frame[0] == 't' ? r.motion_travel : r.motion_hull;
            const Vector5cd& f = frame[0] == 't' ? r.force_travel : r.force_hull;
            const std::array<double, 5> nm = nondimensional(report, m, true, kw), nf = nondimensional(report, f, false, kw);
            const double mmax = *std::max_element(nm.begin(), nm.end()), fmax = *std::max_element(nf.begin(), nf.end());
            for (int j = 0; j < 5; ++j) {
              row(raos, frame, j, m(j), nm[j], mmax);
              row(exc, frame, j, f(j), nf[j], fmax);
            }
          }
          if (coef_done.insert({speed, r.omega_e_rad_s}).second)
            for (int i = 0; i < 5; ++i)
              for (int j = 0; j < 5; ++j)
                coef << g17(beta_deg) << "," << g17(r.froude) << "," << g17(speed) << "," << g17(r.omega_e_rad_s) << ","
                     << kModes[i] << "," << kModes[j] << "," << g17(r.added_mass(i, j)) << "," << g17(r.damping(i, j)) << "\n";
          list.push_back(r);
        }
      }
    if (table) natural = natural_periods(solver, beta);  // a table has only its own cut
    if (c.wamit) {
      // one WAMIT file set per drift angle and speed (the format has no speed: docs/formats.md#wamit-files)
      fs::create_directories(tmp / "wamit");
      for (double speed : speeds) {
        WamitSet ws;
        ws.fluid = c.fluid;
        ws.mass = rotate_mass_about_z(mh, -beta);
        ws.restoring = solver.restoring_matrix();
        for (double chi : c.heading_deg)
          for (const auto& r : results[{beta_deg, chi, speed}])
            if (r.solved) ws.waves.push_back(&r);
        write_wamit(tmp / "wamit", fmt::format("beta{:g}_fn{:.3f}", beta_deg, speed / std::sqrt(c.fluid.g_m_s2 * c.lpp_m)), ws);
      }
    }

    nlohmann::json d;
    d["drift_deg"] = beta_deg;
    d["stations"] = solver.stations().size();
    d["section_solves"] = solver.section_solves();
    d["mass_matrix_travel"] = matrix_json(solver.mass_matrix());
    d["restoring_matrix_travel"] = matrix_json(solver.restoring_matrix());
    per_drift.push_back(d);
  }
  progress.finish();
  summary["drift"] = per_drift;
  summary["skipped_waves"] = skipped;
  summary["skipped_below_omega_e_rad_s"] = kMinEncounterFrequency;
  summary["overtaken_waves"] = overtaken;
  summary["natural_period_s"] = natural;
  summary["natural_period_note"] =
      "zero speed, hull frame, from the hull's own sections (cut across its centreline); the same for every drift angle";
  // Closed form without added mass, T = 2 pi kxx / sqrt(g GM) (e.g. Lewis 1989, PNA III, ch. 8).
  summary["roll_natural_period_closed_form_no_added_mass_s"] = 2 * M_PI * k.x() / std::sqrt(c.fluid.g_m_s2 * gm);
  write_file_atomic((tmp / "raos.csv").string(), raos.str());
  write_file_atomic((tmp / "excitation.csv").string(), exc.str());
  write_file_atomic((tmp / "coefficients.csv").string(), coef.str());
  if (c.offsets && !tables.empty())
    write_file_atomic((tmp / "offsets/body_plan.svg").string(), offsets_svg(tables, table_labels));

  if (c.plots) {
    report.body_plan = c.offsets && !tables.empty();
    report.results = std::move(results);
    summary["plots"] = write_solve_report(report, tmp);
  }
  write_file_atomic((tmp / "summary.json").string(), summary.dump(2) + "\n");
  {
    // A short guide beside the results, for whoever opens the folder first.
    std::string readme = fmt::format(
        "driftstrip {} results of {}\nhull {}\n\nAxes, units, signs and phases: docs/conventions.md of driftstrip; file formats: "
        "docs/formats.md.\nInputs, hydrostatics, GM, natural periods and what every column means: summary.json.\n\n",
        kVersion, c.case_path, summary["hull"].get<std::string>());
    for (const auto& [name, what] : summary["files"].items()) readme += name + "\n  " + what.get<std::string>() + "\n";
    readme += "plots/\n  SVG plots of the RAOs and exciting forces, one curve per drift angle (index.html shows them all)\n";
    if (c.offsets) readme += "offsets/\n  the offset table of each drift angle (docs/formats.md) and their body plans\n";
    if (c.wamit)
      readme += "wamit/\n  WAMIT-format files beta{B}_fn{FN}.1 .3 .4 .hst .frc per drift angle and speed, travel axes, ULEN = 1\n";
    write_file_atomic((tmp / "README.txt").string(), readme);
  }
  // Replace an earlier result only once the new one is complete: move it aside, move the new one in.
  const fs::path old_result = out.parent_path() / (out.filename().string() + ".old");
  fs::remove_all(old_result);
  if (fs::exists(out)) fs::rename(out, old_result);
  fs::rename(tmp, out);
  fs::remove_all(old_result);
  cleanup.keep = true;
  fmt::print(stderr, "GM {:.4g} m; natural periods at zero speed: heave {:.3g} s, roll {:.3g} s, pitch {:.3g} s\n", gm,
             natural["heave"].get<double>(), natural["roll"].get<double>(), natural["pitch"].get<double>());
  fmt::print(stderr, "solved {} waves ({} overtaken by the ship, {} skipped with |omega_e| < {} rad/s) for {} drift angles; results in {}\n",
             done - skipped, overtaken, skipped, kMinEncounterFrequency, drift_deg.size(), a.output);
  return kExitOk;
}

}  // namespace

void add_solve_command(CLI::App& app, int& exit_code) {
  auto sa = std::make_shared<SolveArgs>();
  auto* s = app.add_subcommand("solve", "ship motions in regular waves for every drift angle, speed, heading and wave of a case");
  s->add_option("CASE", sa->case_file, "TOML case file (docs/formats.md)")->required();
  s->add_option("-o,--output", sa->output, "output folder (replaced if it holds an earlier driftstrip result)")->required();
  s->add_option("--threads", sa->threads,
                "worker threads for the section solves (0: one per core); results are identical for any number")
      ->capture_default_str();
  s->callback([sa, &exit_code] { exit_code = run_solve(*sa); });
}

}  // namespace driftstrip::app
