// SPDX-License-Identifier: GPL-3.0-or-later
// `driftstrip section`: 2D added mass, damping and exciting forces of one section.
#include <fmt/core.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "apps/cli_common.h"
#include "apps/commands.h"
#include "geometry/atomic_file.h"
#include "geometry/offset_table.h"
#include "solver/section/cross_flow_section.h"
#include "solver/section/section_bem.h"
#include "solver/section/section_panels.h"
#include "solver/strip/strip.h"

namespace driftstrip::app {
namespace {

struct SectionArgs {
  std::string contour;
  double semicircle = NAN;
  std::vector<double> rectangle;
  std::string offsets;
  int station = 0;
  int panels = 60;
  std::vector<double> omega;
  std::string roll_axis = "0,0";
  double rho = 1025, g = 9.81;
  bool no_removal = false;
  std::string output;
  std::vector<double> excitation_heading;
  std::string excitation_output;
  double cross_flow = 0.0;
  std::string convective = "tuck";
};

SectionGeometry build_geometry(const SectionArgs& a, std::string& what) {
  int given = (!a.contour.empty()) + (!std::isnan(a.semicircle)) + (!a.rectangle.empty()) + (!a.offsets.empty());
  if (given != 1) throw InputError("give exactly one of --contour, --semicircle, --rectangle and --offsets");
  if (a.panels < 4 || a.panels > 2000) throw InputError("--panels must be from 4 to 2000");
  SectionGeometry g;
  if (!std::isnan(a.semicircle)) {
    if (!(a.semicircle > 0)) throw InputError("--semicircle R must be positive");
    SectionContour c;
    for (int i = 0; i <= a.panels; ++i) {
      const double t = M_PI + M_PI * i / a.panels;
      c.points.emplace_back(a.semicircle * std::cos(t), a.semicircle * std::sin(t));
    }
    c.points.front().y() = c.points.back().y() = 0.0;
    g.pieces.push_back(c);
    what = fmt::format("semicircle R = {} m, {} panels", a.semicircle, a.panels);
    return g;
  }
  if (!a.rectangle.empty()) {
    if (a.rectangle.size() != 2 || !(a.rectangle[0] > 0) || !(a.rectangle[1] > 0))
      throw InputError("--rectangle takes B T, both positive");
    const double B = a.rectangle[0], T = a.rectangle[1];
    SectionPiece p;
    p.points = {{-B / 2, 0}, {-B / 2, -T}, {B / 2, -T}, {B / 2, 0}};
    g.pieces.push_back(panel_contour(p, a.panels, 30.0));
    what = fmt::format("rectangle B = {} m, T = {} m, {} panels", B, T, a.panels);
    return g;
  }
  if (!a.contour.empty()) {
    g.pieces.push_back(panel_contour(parse_contour_csv(read_file(a.contour), a.contour), a.panels));
    what = fmt::format("contour {}, {} panels", a.contour, a.panels);
    return g;
  }
  const OffsetTable t = parse_offset_table(read_file(a.offsets), a.offsets);
  if (a.station < 1 || a.station > static_cast<int>(t.stations.size()))
    throw InputError(fmt::format("--station must be from 1 to {} for {}", t.stations.size(), a.offsets));
  g = station_geometry(t.stations[a.station - 1], a.panels);
  what = fmt::format("{} station {} (x = {} m, drift {} deg), {} panels", a.offsets, a.station, t.stations[a.station - 1].x_m,
                     t.drift_deg, a.panels);
  return g;
}

int run_section(const SectionArgs& a) {
  std::string what;
  const SectionGeometry geom = build_geometry(a, what);
  validate_section(geom);
  if (a.omega.empty()) throw InputError("--omega needs at least one frequency");
  for (double w : a.omega)
    if (!(w > 0) || !std::isfinite(w)) throw InputError("--omega: frequencies must be positive, found " + std::to_string(w));
  if (!(a.rho > 0) || !(a.g > 0)) throw InputError("--rho and --g must be positive");
  const Eigen::Vector3d axis = parse_triple(a.roll_axis + ",0", "--roll-axis Y,Z");
  BemOptions opt;
  opt.rho_kg_m3 = a.rho;
  opt.g_m_s2 = a.g;
  opt.roll_axis_m = Eigen::Vector2d(axis.x(), axis.y());
  opt.remove_irregular_frequencies = !a.no_removal;
  if (!std::isfinite(a.cross_flow)) throw InputError("--cross-flow-m-s must be a finite speed");
  if (a.convective != "tuck" && a.convective != "direct")
    throw InputError("--convective-pressure must be tuck (Tuck's theorem, as STF's speed terms) or direct");
  const char* modes[3] = {"sway", "heave", "roll"};
  // Each table in a file of its own that starts with its header row; what it holds goes to standard error.
  fmt::print(stderr, "note: section coefficients per metre of length: {}; rho {}, g {}, roll axis ({}, {}), irregular-frequency "
             "removal {}; docs/conventions.md\n", what, a.rho, a.g, axis.x(), axis.y(), a.no_removal ? "off" : "on");
  if (!a.excitation_heading.empty())
    fmt::print(stderr, "note: sectional exciting force per unit wave amplitude and length (N/m per m; roll N m/m per m, about the "
               "roll axis); beam seas (90, 270): exact 2D diffraction; other headings: STF f_j + h_j at zero speed (with "
               "--cross-flow-m-s: every heading's diffraction solved in the stream); phase lead on the crest at the origin\n");
  std::ostringstream o;
  o << "omega_rad_s,mode_i,mode_j,added_mass,damping\n";
  std::ostringstream x;
  x << "omega_rad_s,heading_deg,mode,froude_krylov_re,froude_krylov_im,diffraction_re,diffraction_im,amplitude,phase_deg\n";
  if (a.cross_flow != 0.0)
    fmt::print(stderr, "note: in a steady cross-flow of {} m/s along +y (the water's velocity past the section), Neumann-Kelvin "
               "linearisation about the uniform stream, the pressure's convective term {}; docs/theory.md section 11\n", a.cross_flow,
               a.convective == "tuck" ? "in Tuck's form (as STF's speed terms)" : "integrated directly");
  bool noted_upstream = false;
  for (double w : a.omega) {
    RadiationSolution r;
    CrossFlowRadiation c;  // in a cross-flow: the radiation and the diffraction of each heading's wave in one system
    std::vector<double> headings;
    for (double h : a.excitation_heading) headings.push_back(std::fmod(std::fmod(h, 360.0) + 360.0, 360.0));
    if (a.cross_flow != 0.0) {
      std::vector<CrossFlowIncidentWave> incident;
      for (double hm : headings) incident.push_back({w * w / a.g, std::sin(hm * M_PI / 180.0), w});
      try {
        c = solve_cross_flow_radiation(geom, w, a.cross_flow, opt, incident,
                                       a.convective == "tuck" ? ConvectivePressure::Tuck : ConvectivePressure::Direct);
      } catch (const std::invalid_argument& e) {
        throw InputError(fmt::format("--omega {} with --cross-flow-m-s {}: {}", w, a.cross_flow, e.what()));
      }
      r.added_mass = c.added_mass;
      r.damping = c.damping;
      if (std::abs(c.tau) > 0.25 && !noted_upstream) {
        fmt::print(stderr, "note: tau = omega |W| / g = {:.3f} > 1/4 at omega = {} rad/s: the section radiates no upstream wave "
                   "there\n", std::abs(c.tau), w);
        noted_upstream = true;
      }
    } else {
      r = solve_radiation(geom, w, opt);
    }
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        if (!std::isfinite(r.added_mass(i, j)) || !std::isfinite(r.damping(i, j)))
          throw std::runtime_error(fmt::format("non-finite coefficient at omega = {} rad/s: stage 'section'", w));
        o << fmt::format("{:.10g},{},{},{:.10g},{:.10g}\n", w, modes[i], modes[j], r.added_mass(i, j), r.damping(i, j));
      }
    // the still-water solution the Froude-Krylov integrals of sectional_excitation take in a cross-flow (once per omega)
    const RadiationSolution still = a.cross_flow != 0.0 && !headings.empty() ? solve_radiation(geom, w, opt) : RadiationSolution{};
    for (std::size_t q = 0; q < headings.size(); ++q) {
      const double hm = headings[q];
      SectionExcitation e;
      if (a.cross_flow != 0.0) {
        // in the stream: the Froude-Krylov force of the undisturbed wave (the stream does not change it) and the
        // diffraction solved in the stream, its force rho i omega (D_b + its convective part) about the roll axis
        StripOptions so;
        so.rho_kg_m3 = a.rho;
        so.g_m_s2 = a.g;
        const SectionalExcitation f = sectional_excitation(geom, still, make_wave_condition(w, 0.0, hm * M_PI / 180.0, a.g), so);
        e.froude_krylov = f.froude_krylov;
        e.froude_krylov(2) -= axis.x() * e.froude_krylov(1) - axis.y() * e.froude_krylov(0);  // origin -> roll axis
        e.diffraction = std::complex<double>(0.0, a.rho * w) * (c.diffraction[q] + c.convective_diffraction[q]);
        e.total = e.froude_krylov + e.diffraction;
      } else if (std::abs(hm - 90) < 1e-9 || std::abs(hm - 270) < 1e-9) {
        // beam seas: the exact 2D diffraction problem
        e = solve_beam_diffraction(geom, w, std::abs(hm - 90) < 1e-9 ? +1 : -1, opt);
      } else {
        // oblique seas: STF's sectional f_j + h_j per unit length at x = 0, zero speed (strip.h)
        StripOptions so;
        so.rho_kg_m3 = a.rho;
        so.g_m_s2 = a.g;
        const SectionalExcitation f = sectional_excitation(geom, r, make_wave_condition(w, 0.0, hm * M_PI / 180.0, a.g), so);
        e.froude_krylov = f.froude_krylov;
        e.diffraction = f.diffraction;
        e.total = f.total;
        // strip.cpp takes roll about the origin; move it to the roll axis: M_c = M_O - (y_c F_z - z_c F_y)
        auto shift = [&](Eigen::Vector3cd& v) { v(2) -= axis.x() * v(1) - axis.y() * v(0); };
        shift(e.froude_krylov);
        shift(e.diffraction);
        shift(e.total);
      }
      for (int j = 0; j < 3; ++j)
        x << fmt::format("{:.10g},{:g},{},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g}\n", w, hm, modes[j],
                         e.froude_krylov(j).real(), e.froude_krylov(j).imag(), e.diffraction(j).real(), e.diffraction(j).imag(),
                         std::abs(e.total(j)), std::arg(e.total(j)) * 180 / M_PI);
    }
  }
  if (a.output.empty()) {
    std::cout << o.str();
    if (!a.excitation_heading.empty()) std::cout << "\n" << x.str();  // on a terminal: both, one after the other
  } else {
    write_file_atomic(a.output, o.str());
    if (!a.excitation_heading.empty()) {
      // FILE.csv -> FILE_excitation.csv unless --excitation-output names it
      std::filesystem::path xp = a.excitation_output;
      if (xp.empty()) {
        const std::filesystem::path op(a.output);
        xp = op.parent_path() / (op.stem().string() + "_excitation" + op.extension().string());
      }
      write_file_atomic(xp.string(), x.str());
      fmt::print(stderr, "wrote {} and {}\n", a.output, xp.string());
    }
  }
  return kExitOk;
}

}  // namespace

void add_section_command(CLI::App& app, int& exit_code) {
  auto sa = std::make_shared<SectionArgs>();
  auto* s = app.add_subcommand("section", "2D added mass, damping (and beam-sea exciting forces) of one section");
  s->add_option("--contour", sa->contour, "CSV with header y_m,z_m, starboard waterline -> keel -> port waterline");
  s->add_option("--semicircle", sa->semicircle, "semicircle of radius R (m)");
  s->add_option("--rectangle", sa->rectangle, "rectangle B T (m)")->expected(2);
  s->add_option("--offsets", sa->offsets, "native offset file; with --station K");
  s->add_option("--station", sa->station, "station number in --offsets (1-based)");
  s->add_option("--panels", sa->panels, "panels on the contour")->capture_default_str();
  s->add_option("--omega", sa->omega, "frequencies (rad/s)")->required()->delimiter(',');
  s->add_option("--roll-axis", sa->roll_axis, "Y,Z of the roll axis (m)")->capture_default_str();
  s->add_option("--rho", sa->rho, "density (kg/m^3)")->capture_default_str();
  s->add_option("--g", sa->g, "gravity (m/s^2)")->capture_default_str();
  s->add_flag("--no-irregular-removal", sa->no_removal, "do not remove irregular frequencies (for comparison)");
  s->add_option("--excitation-heading", sa->excitation_heading, "also the sectional exciting forces at these headings (deg; 90, 270: exact 2D diffraction)")->delimiter(',');
  s->add_option("--excitation-output", sa->excitation_output,
                "file of the exciting-force table (default: beside -o FILE.csv as FILE_excitation.csv)");
  s->add_option("--cross-flow-m-s", sa->cross_flow,
                "steady cross-flow W (m/s): the water's velocity past the section along +y (port); all nine mode pairs")
      ->capture_default_str();
  s->add_option("--convective-pressure", sa->convective,
                "with --cross-flow-m-s: the pressure's convective term by Tuck's theorem (tuck, as STF's speed terms) or integrated "
                "directly (direct)")
      ->capture_default_str();
  s->add_option("-o,--output", sa->output, "CSV file (default: standard output)");
  s->callback([sa, &exit_code] { exit_code = run_section(*sa); });
}

}  // namespace driftstrip::app
