// SPDX-License-Identifier: GPL-3.0-or-later
#include "apps/solve_outputs.h"

#include <fmt/core.h>

#include <algorithm>
#include <set>
#include <sstream>

#include "apps/cli_common.h"
#include "apps/wamit_output.h"
#include "geometry/atomic_file.h"
#include "solver/motions/frames.h"

namespace driftstrip::app {
namespace {

const char* kModes[5] = {"sway", "heave", "roll", "pitch", "yaw"};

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

}  // namespace

void write_tables(const SeakeepingResults& res, const SolveReport& scales, const std::filesystem::path& dir) {
  // Every CSV starts with its header row (pandas.read_csv reads it as it is); what the columns mean is in
  // summary.json ("files"), README.txt beside them and docs/formats.md.
  std::ostringstream raos, exc, coef;
  const std::string keys = "drift_deg,heading_deg,froude,speed_m_s,omega_rad_s,omega_e_rad_s,wavelength_over_lpp,frame,mode,";
  raos << keys << "amplitude,phase_deg,amplitude_nondim\n";
  exc << keys << "amplitude,phase_deg,amplitude_nondim\n";
  coef << "drift_deg,froude,speed_m_s,omega_e_rad_s,mode_i,mode_j,added_mass,damping\n";
  for (std::size_t d = 0; d < res.drift_deg.size(); ++d) {
    const double beta_deg = res.drift_deg[d];
    std::set<std::pair<double, double>> coef_done;  // one coefficient block per speed and encounter frequency
    for (std::size_t s = 0; s < res.speed_m_s.size(); ++s)
      for (std::size_t h = 0; h < res.heading_deg.size(); ++h)
        for (std::size_t wi = 0; wi < res.omega_rad_s.size(); ++wi) {
          const ConditionResult& r = res.at(d, s, h, wi);
          const double speed = res.speed_m_s[s], chi = res.heading_deg[h], w = res.omega_rad_s[wi];
          if (!r.solved) {
            fmt::print(stderr, "note: drift {} deg, heading {} deg, Fn {:.3f}, omega {:.4f} rad/s: {}\n", beta_deg, chi, r.froude, w,
                       r.note);
            continue;
          }
          const double kw = r.wave_number_1_m;
          auto row = [&](std::ostringstream& o, const char* frame, int j, std::complex<double> v, double nondim, double largest) {
            // The phase of a response that is round-off (a sway of 1e-14 in head seas at beta = 0) is noise:
            // below kPhaseFloor of the wave's largest nondimensional response it is written as 0.
            const double phase = nondim > kPhaseFloor * largest ? std::arg(v) * 180 / M_PI : 0.0;
            o << num10(beta_deg) << "," << num10(chi) << "," << num10(r.froude) << "," << num10(speed) << "," << num10(w) << ","
              << num10(r.omega_e_rad_s) << "," << num10(r.wavelength_over_lpp) << "," << frame << "," << kModes[j] << ","
              << num10(std::abs(v)) << "," << num10(phase) << "," << num10(nondim) << "\n";
          };
          for (const char* frame : {"travel", "hull"}) {
            const Vector5cd& m = frame[0] == 't' ? r.motion_travel : r.motion_hull;
            const Vector5cd& f = frame[0] == 't' ? r.force_travel : r.force_hull;
            const std::array<double, 5> nm = nondimensional(scales, m, true, kw), nf = nondimensional(scales, f, false, kw);
            const double mmax = *std::max_element(nm.begin(), nm.end()), fmax = *std::max_element(nf.begin(), nf.end());
            for (int j = 0; j < 5; ++j) {
              row(raos, frame, j, m(j), nm[j], mmax);
              row(exc, frame, j, f(j), nf[j], fmax);
            }
          }
          if (coef_done.insert({speed, r.omega_e_rad_s}).second)
            for (int i = 0; i < 5; ++i)
              for (int j = 0; j < 5; ++j)
                coef << num10(beta_deg) << "," << num10(r.froude) << "," << num10(speed) << "," << num10(r.omega_e_rad_s) << "," << kModes[i]
                     << "," << kModes[j] << "," << num10(r.added_mass(i, j)) << "," << num10(r.damping(i, j)) << "\n";
        }
  }
  write_file_atomic((dir / "raos.csv").string(), raos.str());
  write_file_atomic((dir / "excitation.csv").string(), exc.str());
  write_file_atomic((dir / "coefficients.csv").string(), coef.str());
}

void write_roll_damping(const SeakeepingResults& res, const PreparedCase& pc, const SolveCase& c, const std::filesystem::path& dir) {
  std::ostringstream o;
  o << "drift_deg,froude,speed_m_s,heading_deg,omega_rad_s,omega_e_rad_s,model,roll_amplitude_deg,iterations,converged,"
       "b44_potential_n_m_s,b44_friction_n_m_s,b44_eddy_n_m_s,b44_lift_n_m_s,b44_bilge_keel_n_m_s,b44_other_n_m_s,b44_added_n_m_s,"
       "b44_total_n_m_s,b44_hat_total,fraction_of_critical_total\n";
  const double rho = c.fluid.rho_kg_m3, g = c.fluid.g_m_s2, V = pc.sc.hydro_hull.volume_m3, B = pc.breadth_m;
  const double hat = std::sqrt(B / (2 * g)) / (rho * V * B * B);
  const double c44 = res.restoring_matrix_hull(2, 2), m44 = res.mass_matrix_hull(2, 2);
  const std::string model = pc.sc.roll_damping ? pc.sc.roll_damping->name() : "none";
  for (std::size_t d = 0; d < res.drift_deg.size(); ++d) {
    const double beta = res.drifts[d].drift_rad();
    for (std::size_t s = 0; s < res.speed_m_s.size(); ++s)
      for (std::size_t h = 0; h < res.heading_deg.size(); ++h)
        for (std::size_t w = 0; w < res.omega_rad_s.size(); ++w) {
          const ConditionResult& r = res.at(d, s, h, w);
          if (!r.solved) continue;
          const double bp = travel_to_hull_matrix(r.damping, beta)(2, 2), a44 = travel_to_hull_matrix(r.added_mass, beta)(2, 2);
          const double total = bp + r.added_roll_damping;
          const double critical = 2 * std::sqrt(std::max(0.0, c44 * (m44 + a44)));
          o << num10(res.drift_deg[d]) << "," << num10(r.froude) << "," << num10(res.speed_m_s[s]) << "," << num10(res.heading_deg[h]) << ","
            << num10(res.omega_rad_s[w]) << "," << num10(r.omega_e_rad_s) << "," << model << ","
            << num10(r.roll_amplitude_rad * 180 / M_PI) << "," << r.roll_iterations << "," << (r.roll_converged ? "true" : "false")
            << "," << num10(bp) << "," << num10(r.roll_damping_parts.friction) << "," << num10(r.roll_damping_parts.eddy) << ","
            << num10(r.roll_damping_parts.lift) << "," << num10(r.roll_damping_parts.bilge_keel) << ","
            << num10(r.roll_damping_parts.other) << "," << num10(r.added_roll_damping) << "," << num10(total) << ","
            << num10(total * hat) << ","
            << num10(critical > 0 ? total / critical : 0.0) << "\n";
        }
  }
  write_file_atomic((dir / "roll_damping.csv").string(), o.str());
}

std::size_t write_drift_forces(const SeakeepingResults& res, const PreparedCase& pc, const SolveCase& c, const std::filesystem::path& dir) {
  std::ostringstream o;
  o << "drift_deg,froude,speed_m_s,heading_deg,omega_rad_s,wavelength_over_lpp,method,frame,quantity,value,nondimensional\n";
  const double rho = c.fluid.rho_kg_m3, g = c.fluid.g_m_s2, B = pc.breadth_m, L = c.lpp_m;
  const double force_scale = rho * g * B * B / L, moment_scale = rho * g * B * B;
  std::size_t rows = 0;
  for (std::size_t d = 0; d < res.drift_deg.size(); ++d) {
    // the tau method has no mean wave forces yet (theory.md section 11): its drift angles have no rows
    if (res.drifts[d].in_cross_flow()) continue;
    const double beta = res.drifts[d].drift_rad();
    // the short-wave limit is frequency independent: one row set per speed and heading, at its first solved wave
    std::vector<char> asymptote_written(res.speed_m_s.size() * res.heading_deg.size(), 0);
    for (std::size_t s = 0; s < res.speed_m_s.size(); ++s)
      for (std::size_t h = 0; h < res.heading_deg.size(); ++h)
        for (std::size_t w = 0; w < res.omega_rad_s.size(); ++w) {
          const ConditionResult& r = res.at(d, s, h, w);
          if (!r.solved) continue;
          // a travel-frame force (F_x, F_y) and moment, and the same in hull axes (v_h = R(beta) v_t)
          auto put = [&](const std::string& method, const std::string& omega, const std::string& lambda, double fx, double fy, double mz,
                         bool surge, bool sway) {
            const std::string head = num10(res.drift_deg[d]) + "," + num10(r.froude) + "," + num10(res.speed_m_s[s]) + "," +
                                     num10(res.heading_deg[h]) + "," + omega + "," + lambda + "," + method + ",";
            const double fx_h = std::cos(beta) * fx - std::sin(beta) * fy, fy_h = std::sin(beta) * fx + std::cos(beta) * fy;
            auto row = [&](const char* frame, const char* what, double v, double scale) {
              o << head << frame << "," << what << "," << num10(v) << "," << num10(v / scale) << "\n";
              ++rows;
            };
            if (surge) row("travel", "surge", fx, force_scale);
            if (sway) row("travel", "sway", fy, force_scale), row("travel", "yaw", mz, moment_scale);
            row("hull", "surge", fx_h, force_scale);
            row("hull", "sway", fy_h, force_scale);
            if (sway) row("hull", "yaw", mz, moment_scale);
          };
          const std::string om = num10(res.omega_rad_s[w]), lam = num10(r.wavelength_over_lpp);
          if (r.mean_forces.lateral) put("beam-sea-far-field", om, lam, 0.0, r.mean_forces.sway_n_m2, r.mean_forces.yaw_n_m_m2, false, true);
          if (r.mean_forces.added_resistance) put("radiated-energy", om, lam, -r.mean_forces.added_resistance_n_m2, 0.0, 0.0, true, false);
          if (r.mean_forces.far_field) {
            const Eigen::Vector3d& f = r.mean_forces.far_field_force;
            put("far-field", om, lam, f.x(), f.y(), f.z(), true, true);
          }
          if (!asymptote_written[s * res.heading_deg.size() + h]) {  // at lambda -> 0
            asymptote_written[s * res.heading_deg.size() + h] = 1;
            const Eigen::Vector3d& f = r.mean_forces.short_wave;
            put("short-wave-asymptote", "", "0", f.x(), f.y(), f.z(), true, true);
          }
        }
  }
  if (rows > 0) write_file_atomic((dir / "drift_forces.csv").string(), o.str());
  return rows;
}

std::vector<std::pair<std::string, std::string>> write_drift_force_plots(const SeakeepingResults& res, const PreparedCase& pc,
                                                                         const SolveCase& c, const std::filesystem::path& dir) {
  std::vector<std::pair<std::string, std::string>> figures;
  const double rho = c.fluid.rho_kg_m3, g = c.fluid.g_m_s2, B = pc.breadth_m, L = c.lpp_m;
  const double scale = rho * g * B * B / L;
  std::filesystem::create_directories(dir / "plots");
  for (std::size_t s = 0; s < res.speed_m_s.size(); ++s)
    for (std::size_t h = 0; h < res.heading_deg.size(); ++h)
      for (int m = 0; m < 2; ++m) {  // 0: added resistance (radiated energy), 1: lateral drift force (beam-sea far field);
                                     // both with the far field of the strips at zero speed
        LinePlot plot;
        const double fr = res.speed_m_s[s] / std::sqrt(g * L);
        plot.title = m == 0 ? fmt::format("added resistance, heading {:g} deg, Fn {:.3f}", res.heading_deg[h], fr)
                            : fmt::format("lateral drift force, heading {:g} deg, Fn {:.3f}", res.heading_deg[h], fr);
        plot.x_label = "wave length / Lpp";
        plot.y_label = m == 0 ? "sigma_aw = R_aw / (rho g A^2 B^2 / L)" : "F_y / (rho g A^2 B^2 / L), travel frame";
        plot.y_from_zero = m == 0;
        for (std::size_t d = 0; d < res.drift_deg.size(); ++d) {
          PlotSeries ser{fmt::format("{}, beta = {:g} deg", m == 0 ? "radiated energy" : "beam-sea far field", res.drift_deg[d]), {}, {}};
          PlotSeries far{fmt::format("far field, beta = {:g} deg", res.drift_deg[d]), {}, {}};
          for (std::size_t w = 0; w < res.omega_rad_s.size(); ++w) {
            const ConditionResult& r = res.at(d, s, h, w);
            if (!r.solved) continue;
            if (m == 0 && r.mean_forces.added_resistance) ser.x.push_back(r.wavelength_over_lpp), ser.y.push_back(r.mean_forces.added_resistance_n_m2 / scale);
            if (m == 1 && r.mean_forces.lateral) ser.x.push_back(r.wavelength_over_lpp), ser.y.push_back(r.mean_forces.sway_n_m2 / scale);
            if (r.mean_forces.far_field)
              far.x.push_back(r.wavelength_over_lpp),
                  far.y.push_back((m == 0 ? -r.mean_forces.far_field_force.x() : r.mean_forces.far_field_force.y()) / scale);
          }
          if (!ser.x.empty()) plot.series.push_back(ser);
          if (!far.x.empty()) plot.series.push_back(far);
        }
        if (plot.series.empty()) continue;
        const std::string name =
            fmt::format("plots/drift_force_{}_heading{:g}_fn{:.3f}.svg", m == 0 ? "surge" : "sway", res.heading_deg[h], fr);
        write_file_atomic((dir / name).string(), line_plot_svg(plot));
        figures.emplace_back(name, plot.title);
      }
  return figures;
}

std::vector<std::pair<std::string, std::string>> write_drift_method_comparison(
    const std::vector<std::pair<std::string, const SeakeepingResults*>>& sets, const SolveReport& report,
    const std::filesystem::path& dir, bool plots) {
  std::ostringstream o;
  o << "method,drift_deg,heading_deg,froude,speed_m_s,omega_rad_s,omega_e_rad_s,wavelength_over_lpp,frame,mode,amplitude,phase_deg,"
       "amplitude_nondim\n";
  // translations per A, rotations per k A (docs/conventions.md), as raos.csv
  auto nondim = [&](const ConditionResult& r, const Vector5cd& v) { return nondimensional(report, v, true, r.wave_number_1_m); };
  for (const auto& [name, res] : sets)
    for (std::size_t d = 0; d < res->drift_deg.size(); ++d)
      for (std::size_t s = 0; s < res->speed_m_s.size(); ++s)
        for (std::size_t h = 0; h < res->heading_deg.size(); ++h)
          for (std::size_t w = 0; w < res->omega_rad_s.size(); ++w) {
            const ConditionResult& r = res->at(d, s, h, w);
            if (!r.solved) continue;
            for (int f = 0; f < 2; ++f) {
              const Vector5cd& motion = f == 0 ? r.motion_hull : r.motion_travel;
              const std::array<double, 5> amp = nondim(r, motion);
              for (int j = 0; j < 5; ++j) {
                const Complex v = motion(j);
                o << name << "," << num10(res->drift_deg[d]) << "," << num10(res->heading_deg[h]) << "," << num10(r.froude) << ","
                  << num10(res->speed_m_s[s]) << "," << num10(res->omega_rad_s[w]) << "," << num10(r.omega_e_rad_s) << ","
                  << num10(r.wavelength_over_lpp) << "," << (f == 0 ? "hull" : "travel") << "," << kModes[j] << "," << num10(std::abs(v))
                  << "," << num10(std::abs(v) > 0 ? std::arg(v) * 180 / M_PI : 0.0) << "," << num10(amp[j]) << "\n";
              }
            }
          }
  write_file_atomic((dir / "drift_methods.csv").string(), o.str());
  std::vector<std::pair<std::string, std::string>> figures;
  if (!plots || sets.empty()) return figures;
  std::filesystem::create_directories(dir / "plots");
  const SeakeepingResults& ref = *sets.front().second;
  const double g = report.fluid.g_m_s2, L = report.lpp_m;
  const char* units[5] = {"|sway| / A", "|heave| / A", "|roll| / kA", "|pitch| / kA", "|yaw| / kA"};
  for (std::size_t s = 0; s < ref.speed_m_s.size(); ++s)
    for (std::size_t h = 0; h < ref.heading_deg.size(); ++h)
      for (int j = 0; j < 5; ++j) {
        const double fr = ref.speed_m_s[s] / std::sqrt(g * L);
        LinePlot plot;
        plot.title = fmt::format("{} by drift method, heading {:g} deg, Fn {:.3f}, hull axes", kModes[j], ref.heading_deg[h], fr);
        plot.x_label = "wave length / Lpp";
        plot.y_label = units[j];
        for (std::size_t d = 0; d < ref.drift_deg.size(); ++d)
          for (std::size_t m = 0; m < sets.size(); ++m) {
            if (ref.drift_deg[d] == 0.0 && m > 0) continue;  // at beta = 0 the methods are the same strip method
            const SeakeepingResults& res = *sets[m].second;
            PlotSeries ser{ref.drift_deg[d] == 0.0 ? std::string("beta = 0 (both methods)")
                                                   : fmt::format("{}, beta = {:g} deg", sets[m].first, ref.drift_deg[d]),
                           {}, {}};
            for (std::size_t w = 0; w < res.omega_rad_s.size(); ++w) {
              const ConditionResult& r = res.at(d, s, h, w);
              if (!r.solved) continue;
              ser.x.push_back(r.wavelength_over_lpp);
              ser.y.push_back(nondim(r, r.motion_hull)[static_cast<std::size_t>(j)]);
            }
            if (!ser.x.empty()) plot.series.push_back(ser);
          }
        if (plot.series.empty()) continue;
        const std::string name = fmt::format("plots/drift_methods_{}_heading{:g}_fn{:.3f}.svg", kModes[j], ref.heading_deg[h], fr);
        write_file_atomic((dir / name).string(), line_plot_svg(plot));
        figures.emplace_back(name, plot.title);
      }
  return figures;
}

LinePlot roll_damping_stack_plot(const std::string& title, const std::vector<double>& omega, const std::vector<double>& potential,
                                 const std::vector<RollDampingParts>& parts, const std::function<double(double)>& hat) {
  const char* names[] = {"wave (section BEM)", "+ friction", "+ eddy making", "+ hull lift", "+ bilge keels", "+ other"};
  std::vector<PlotSeries> stack(6);
  for (int k = 0; k < 6; ++k) stack[static_cast<std::size_t>(k)].label = names[k];
  for (std::size_t i = 0; i < omega.size(); ++i) {
    const RollDampingParts& p = parts[i];
    const double part[] = {potential[i], p.friction, p.eddy, p.lift, p.bilge_keel, p.other};
    double cum = 0;
    for (int k = 0; k < 6; ++k) {
      cum += part[k];
      stack[static_cast<std::size_t>(k)].x.push_back(omega[i]);
      stack[static_cast<std::size_t>(k)].y.push_back(hat(cum));
    }
  }
  LinePlot plot;
  plot.title = title;
  plot.x_label = "roll frequency omega (rad/s)";
  plot.y_label = "B44_hat = B44 / (rho V B^2) sqrt(B / 2g), components stacked";
  plot.series.push_back(stack.front());
  for (std::size_t k = 1; k < stack.size(); ++k)
    if (stack[k].y != stack[k - 1].y) plot.series.push_back(stack[k]);
  return plot;
}

std::vector<std::pair<std::string, std::string>> write_roll_damping_plots(const SeakeepingResults& res, const PreparedCase& pc,
                                                                          const SolveCase& c, const std::filesystem::path& dir) {
  std::vector<std::pair<std::string, std::string>> figures;
  const double rho = c.fluid.rho_kg_m3, g = c.fluid.g_m_s2, V = pc.sc.hydro_hull.volume_m3, B = pc.breadth_m;
  std::size_t h = 0;  // the heading nearest beam seas
  for (std::size_t k = 0; k < res.heading_deg.size(); ++k)
    if (std::abs(std::abs(std::remainder(res.heading_deg[k], 180.0)) - 90) < std::abs(std::abs(std::remainder(res.heading_deg[h], 180.0)) - 90))
      h = k;
  std::filesystem::create_directories(dir / "plots");
  for (std::size_t d = 0; d < res.drift_deg.size(); ++d) {
    const double beta = res.drifts[d].drift_rad();
    for (std::size_t s = 0; s < res.speed_m_s.size(); ++s) {
      std::vector<std::tuple<double, double, RollDampingParts>> rows;
      for (std::size_t w = 0; w < res.omega_rad_s.size(); ++w) {
        const ConditionResult& r = res.at(d, s, h, w);
        if (r.solved) rows.emplace_back(r.omega_e_rad_s, travel_to_hull_matrix(r.damping, beta)(2, 2), r.roll_damping_parts);
      }
      std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return std::get<0>(a) < std::get<0>(b); });
      std::vector<double> om, pot;
      std::vector<RollDampingParts> parts;
      for (const auto& [w, bp, p] : rows) om.push_back(w), pot.push_back(bp), parts.push_back(p);
      const double fr = res.speed_m_s[s] / std::sqrt(g * c.lpp_m);
      const std::string title = fmt::format("roll damping ({}) used, heading {:g} deg, drift {:g} deg, Fn {:.3f}", pc.sc.roll_damping->name(),
                                            res.heading_deg[h], res.drift_deg[d], fr);
      LinePlot plot = roll_damping_stack_plot(title, om, pot, parts, [&](double b) { return nondimensional_roll_damping(b, rho, g, V, B); });
      plot.x_label = "encounter frequency |omega_e| (rad/s), the roll amplitude of each wave as roll_damping.csv gives it";
      const std::string name = fmt::format("plots/roll_damping_beta{:g}_fn{:.3f}.svg", res.drift_deg[d], fr);
      write_file_atomic((dir / name).string(), line_plot_svg(plot));
      figures.emplace_back(name, title);
    }
  }
  return figures;
}

void write_statistics(const SeakeepingResults& res, const SolveCase& c, const std::filesystem::path& dir) {
  const std::vector<Seaway> seaways = case_seaways(c);
  std::vector<std::string> warnings;
  std::vector<SeawayResponse> stats;
  try {
    std::vector<ResponsePoint> points;
    for (const auto& p : c.points) points.push_back({p.name, p.design_m - Eigen::Vector3d(0, 0, c.draft_m)});  // hull frame
    stats = seaway_statistics(res, seaways, c.fluid, &warnings, points);
  } catch (const std::invalid_argument& e) {
    throw InputError(c.case_path + ": [[seaway]]: " + e.what());
  }
  for (const auto& w : warnings) fmt::print(stderr, "warning: {}\n", w);
  // a response resting on one frequency interval: the grid does not resolve it (one warning per sea state)
  std::vector<bool> told(c.seaways.size(), false);
  for (const SeawayResponse& s : stats)
    if (!told[s.seaway] && s.point < 0 && s.stats.m0 > 0 && s.stats.largest_interval_share > 1.0 / 3) {
      told[s.seaway] = true;
      fmt::print(stderr,
                 "warning: seaway '{}': {:.0f} % of the {} variance (drift {:g} deg) comes from one frequency interval near {:.3g} rad/s: "
                 "add frequencies there (omega_rad_s) or refine the grid\n",
                 c.seaways[s.seaway].name, 100 * s.stats.largest_interval_share, kModes[s.mode], res.drift_deg[s.drift],
                 s.stats.largest_interval_omega);
    }
  std::ostringstream o;
  o << "seaway,spectrum,hs_m,main_heading_deg,drift_deg,froude,speed_m_s,point,frame,quantity,unit,rms,significant,tz_s,mpm_3h\n";
  const auto& point_quantities = kPointQuantityNames;
  for (const SeawayResponse& s : stats) {
    const SeawaySpec& w = c.seaways[s.seaway];
    const double fr = res.speed_m_s[s.speed] / std::sqrt(c.fluid.g_m_s2 * c.lpp_m);
    o << w.name << "," << w.spectrum << "," << num10(w.hs_m) << "," << num10(w.main_heading_deg) << "," << num10(res.drift_deg[s.drift])
      << "," << num10(fr) << "," << num10(res.speed_m_s[s.speed]) << "," << (s.point < 0 ? "G" : c.points[s.point].name) << ","
      << (s.hull_frame ? "hull" : "travel") << "," << (s.point < 0 ? kModes[s.mode] : point_quantities[s.mode]) << ","
      << (s.point < 0 ? (s.mode < 2 ? "m" : "rad") : point_quantity_unit(s.mode)) << "," << num10(s.stats.rms()) << "," << num10(s.stats.significant()) << ","
      << num10(s.stats.zero_crossing_period_s()) << "," << num10(s.stats.most_probable_maximum(3 * 3600.0)) << "\n";
  }
  write_file_atomic((dir / "statistics.csv").string(), o.str());
  // mean wave forces in each sea state where a method covers its headings
  std::ostringstream m;
  m << "seaway,drift_deg,froude,speed_m_s,method,frame,quantity,value\n";
  std::size_t mean_rows = 0;
  for (const SeawayMeanForce& f : seaway_mean_forces(res, seaways)) {
    const double u = res.speed_m_s[f.speed];
    const std::string head = c.seaways[f.seaway].name + "," + num10(res.drift_deg[f.drift]) + "," +
                             num10(u / std::sqrt(c.fluid.g_m_s2 * c.lpp_m)) + "," + num10(u) + ",";
    if (f.surge) m << head << "radiated-energy,travel,surge," << num10(f.surge_n) << "\n", ++mean_rows;
    if (f.lateral)
      m << head << "beam-sea-far-field,travel,sway," << num10(f.sway_n) << "\n" << head << "beam-sea-far-field,travel,yaw," << num10(f.yaw_n_m)
        << "\n", mean_rows += 2;
    if (f.far_field)
      m << head << "far-field,travel,surge," << num10(f.far_surge_n) << "\n" << head << "far-field,travel,sway," << num10(f.far_sway_n)
        << "\n" << head << "far-field,travel,yaw," << num10(f.far_yaw_n_m) << "\n", mean_rows += 3;
  }
  if (mean_rows > 0) write_file_atomic((dir / "seaway_drift_forces.csv").string(), m.str());
  if (res.seaway_solutions.empty()) return;
  // the roll damping's stochastic linearisation per sea state, drift angle and speed (docs/theory.md section 8)
  std::ostringstream l;
  l << "seaway,drift_deg,froude,speed_m_s,roll_velocity_std_rad_s,roll_std_deg,sweeps,converged\n";
  for (std::size_t q = 0; q < res.seaway_solutions.size(); ++q)
    for (const SeawayLinearisation& x : res.seaway_solutions[q].roll) {
      const double u = res.speed_m_s[x.speed];
      l << c.seaways[q].name << "," << num10(res.drift_deg[x.drift]) << "," << num10(u / std::sqrt(c.fluid.g_m_s2 * c.lpp_m)) << ","
        << num10(u) << "," << num10(x.roll_velocity_std_rad_s) << "," << num10(x.roll_std_rad * 180 / M_PI) << "," << x.evaluations << ","
        << (x.converged ? "true" : "false") << "\n";
      if (!x.converged)
        fmt::print(stderr, "warning: seaway '{}', drift {} deg, speed {} m/s: the roll damping's linearisation did not converge\n",
                   c.seaways[q].name, num10(res.drift_deg[x.drift]), num10(u));
    }
  write_file_atomic((dir / "seaway_roll.csv").string(), l.str());
}

void write_wamit_sets(const SeakeepingResults& res, const SeakeepingCase& sc, const std::filesystem::path& dir) {
  // one file set per drift angle and speed (the format has no speed: docs/formats.md#wamit-files)
  std::filesystem::create_directories(dir / "wamit");
  for (std::size_t d = 0; d < res.drift_deg.size(); ++d)
    for (std::size_t s = 0; s < res.speed_m_s.size(); ++s) {
      WamitSet ws;
      ws.fluid = sc.fluid;
      ws.mass = res.drifts[d].mass_travel;
      ws.restoring = res.drifts[d].restoring_matrix_travel;
      for (std::size_t h = 0; h < res.heading_deg.size(); ++h)
        for (std::size_t w = 0; w < res.omega_rad_s.size(); ++w)
          if (res.at(d, s, h, w).solved) ws.waves.push_back(&res.at(d, s, h, w));
      write_wamit(dir / "wamit", fmt::format("beta{:g}_fn{:.3f}", res.drift_deg[d], res.speed_m_s[s] / std::sqrt(sc.fluid.g_m_s2 * sc.lpp_m)),
                  ws);
    }
}

nlohmann::json summary_json(const SolveCase& c, const PreparedCase& pc, const SeakeepingResults& res) {
  const SeakeepingCase& sc = pc.sc;
  const HydrostaticData& hd = sc.hydro_hull;
  const MassProperties& mh = sc.mass_hull;
  const Eigen::Vector3d cob = hd.centre_of_buoyancy_m;
  const Eigen::Vector3d& k = c.radius_of_gyration_m;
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
      {"coefficients.csv", "3D added mass and damping, travel axes, about the origin (midship, waterline), SI"},
      {"roll_damping.csv",
       "hull-frame roll damping per wave: the roll amplitude the [damping] model was evaluated at (and the motion solves of its "
       "iteration), the potential part (strip theory), the model's components (friction, eddy making, hull lift, bilge keels, "
       "other), B44_hat = B44 / (rho V B^2) sqrt(B / (2 g)) and the equivalent fraction of critical B44 / (2 sqrt(C44 (M44 + A44)))"}};
  if (!c.seaways.empty()) {
    summary["files"]["statistics.csv"] = "per sea state, drift angle and speed: RMS, significant amplitude, Tz and the most probable largest "
                                         "amplitude in 3 h of the motions at G and the [[points]] quantities";
    summary["files"]["seaway_drift_forces.csv"] = "mean wave forces in each sea state where one method covers its headings (N, N m; "
                                                  "docs/theory.md section 9); absent when none does";
    if (!res.seaway_solutions.empty())
      summary["files"]["seaway_roll.csv"] = "the roll damping linearised stochastically in each sea state: the fixed point of the roll "
                                            "velocity's standard deviation, the roll's, the sweeps it took";
  }
  const bool any_mean_forces =
      std::any_of(res.drifts.begin(), res.drifts.end(), [](const DriftResult& d) { return !d.in_cross_flow(); });
  if (any_mean_forces && res.size() > 0 && std::any_of(res.data(), res.data() + res.size(), [](const ConditionResult& r) { return r.solved; }))
    summary["files"]["drift_forces.csv"] = "mean second-order wave forces per A^2 by method (beam-sea-far-field, far-field at zero speed, radiated-energy added "
                                           "resistance, short-wave-asymptote; docs/theory.md section 9), travel and hull frames, "
                                           "sigma = F / (rho g A^2 B^2 / L), N / (rho g A^2 B^2)";
  if (c.drift_method.size() > 1)
    summary["files"]["drift_methods.csv"] = "the motions at G of every drift method side by side (asm: the hull turned by beta and cut "
                                            "across its track; tau: the hull's own sections in the cross-flow, docs/theory.md section "
                                            "11), hull and travel frames; the other methods' full outputs in their folders";
  if (c.operability) {
    std::string what = "the limiting significant wave height per drift angle, speed, heading and period, and the criterion that sets it";
    if (c.damping_model != "fraction")
      what += "; the roll damping is the case's own linearisation ([damping]), not re-linearised at each Hs: roll-governed limits are "
              "approximate (docs/theory.md section 7)";
    summary["files"]["operability.csv"] = what;
    if (!c.operability->scatter_path.empty())
      summary["files"]["operability_scatter.csv"] = "the share of the scatter diagram's time with Hs below the limiting Hs, per drift angle, speed "
                                                    "and heading";
  }
  summary["case"] = c.case_path;
  summary["hull"] = c.mesh_path.empty() ? c.offsets_path : c.mesh_path;
  summary["hydrostatics"] = {
      {"draft_m", c.draft_m},
      {"volume_m3", hd.volume_m3},
      {"displacement_t", c.fluid.rho_kg_m3 * hd.volume_m3 / 1000},
      {"center_of_buoyancy_m_from_waterline", {cob.x(), cob.y(), cob.z()}},
      {"waterplane_area_m2", hd.waterplane_area_m2},
      {"center_of_flotation_m", {hd.int_x_dA_m3 / hd.waterplane_area_m2, hd.int_y_dA_m3 / hd.waterplane_area_m2}},
      {"gm_transverse_m", pc.gm_m},
      {"from", pc.mesh_hydrostatics ? "mesh" : "offset table stations"}};
  if (pc.mesh_hydrostatics) {
    summary["hydrostatics"]["bm_transverse_m"] = pc.mesh_hydrostatics->bm_transverse_m;
    summary["hydrostatics"]["bm_longitudinal_m"] = pc.mesh_hydrostatics->bm_longitudinal_m;
    summary["hydrostatics"]["block_coefficient"] = pc.mesh_hydrostatics->block_coefficient;
  }
  summary["mass"] = {{"mass_kg", mh.mass_kg},
                     {"mass_matrix_hull", matrix_json(res.mass_matrix_hull)},
                     {"restoring_matrix_hull", matrix_json(res.restoring_matrix_hull)},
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
                       {"drift_deg", res.drift_deg},
                       {"heading_deg", res.heading_deg},
                       {"speed_m_s", res.speed_m_s},
                       {"omega_rad_s", res.omega_rad_s}};
  nlohmann::json per_drift = nlohmann::json::array();
  for (const DriftResult& d : res.drifts)
    per_drift.push_back({{"drift_deg", d.drift_deg},
                         {"method", d.method},
                         {"stations", d.stations},
                         {"section_solves", d.section_solves},
                         {"mass_matrix_travel", matrix_json(d.mass_matrix_travel)},
                         {"restoring_matrix_travel", matrix_json(d.restoring_matrix_travel)}});
  summary["drift"] = per_drift;
  summary["skipped_waves"] = res.skipped;
  summary["skipped_below_omega_e_rad_s"] = kMinEncounterFrequency;
  summary["overtaken_waves"] = res.overtaken;
  summary["natural_period_s"] = {
      {"heave", res.natural_periods.heave_s}, {"roll", res.natural_periods.roll_s}, {"pitch", res.natural_periods.pitch_s}};
  summary["natural_period_note"] =
      "zero speed, hull frame, from the hull's own sections (cut across its centreline); the same for every drift angle";
  // Closed form without added mass, T = 2 pi kxx / sqrt(g GM) (e.g. Lewis 1989, PNA III, ch. 8).
  summary["roll_natural_period_closed_form_no_added_mass_s"] = 2 * M_PI * k.x() / std::sqrt(c.fluid.g_m_s2 * pc.gm_m);
  return summary;
}

std::string folder_readme(const SolveCase& c, const nlohmann::json& summary) {
  std::string readme = fmt::format(
      "driftstrip {} results of {}\nhull {}\n\nAxes, units, signs and phases: docs/conventions.md of driftstrip; file formats: "
      "docs/formats.md.\nInputs, hydrostatics, GM, natural periods and what every column means: summary.json.\n\n",
      kVersion, c.case_path, summary["hull"].get<std::string>());
  for (const auto& [name, what] : summary["files"].items()) readme += name + "\n  " + what.get<std::string>() + "\n";
  readme += "plots/\n  SVG plots of the RAOs and exciting forces, one curve per drift angle, and of the roll damping, the mean wave forces and "
            "operability where the case has them (index.html shows them all)\n";
  if (c.offsets) readme += "offsets/\n  the offset table of each drift angle (docs/formats.md) and their body plans\n";
  if (c.wamit)
    readme += "wamit/\n  WAMIT-format files beta{B}_fn{FN}.1 .3 .4 .hst .frc per drift angle and speed, travel axes, ULEN = 1\n";
  return readme;
}

}  // namespace driftstrip::app
