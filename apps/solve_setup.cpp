// SPDX-License-Identifier: GPL-3.0-or-later
#include "apps/solve_setup.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "apps/cli_common.h"
#include "solver/motions/ikeda_roll_damping.h"
#include "solver/motions/simplified_ikeda.h"
#include "geometry/atomic_file.h"

namespace driftstrip::app {
MassProperties case_mass_properties(const SolveCase& c, double volume, const Eigen::Vector3d& cob) {
  return mass_from_gyradii(c.mass_kg.value_or(c.fluid.rho_kg_m3 * volume),
                           Eigen::Vector3d(c.lcg_m.value_or(cob.x()), 0.0, c.kg_m - c.draft_m),  // z_G from the waterline
                           c.radius_of_gyration_m, c.products_of_inertia_kg_m2);
}

std::vector<double> case_speeds(const SolveCase& c) {
  std::vector<double> speeds;
  for (double f : c.froude) speeds.push_back(f * std::sqrt(c.fluid.g_m_s2 * c.lpp_m));
  for (double kn : c.speed_kn) speeds.push_back(kn * 1852.0 / 3600.0);
  return speeds;
}

std::vector<double> case_frequencies(const SolveCase& c) {
  std::vector<double> omegas = c.omega_rad_s;
  for (double r : c.wavelength_over_lpp) omegas.push_back(wave_frequency_of_length(r * c.lpp_m, c.fluid));
  return omegas;
}

std::vector<Seaway> case_seaways(const SolveCase& c) {
  std::vector<Seaway> out;
  for (const SeawaySpec& w : c.seaways) {
    Seaway s;
    s.name = w.name;
    s.main_heading_deg = w.main_heading_deg;
    if (w.spectrum == "jonswap")
      s.spectrum = std::make_shared<Jonswap>(w.hs_m, *w.tp_s, w.gamma.value_or(Jonswap::default_gamma(w.hs_m, *w.tp_s)));
    else if (w.spectrum == "pierson-moskowitz")
      s.spectrum = std::make_shared<PiersonMoskowitz>(w.hs_m, *w.tp_s);
    else
      s.spectrum = std::make_shared<IttcTwoParameter>(w.t1_s ? IttcTwoParameter::from_t1(w.hs_m, *w.t1_s)
                                                            : IttcTwoParameter::from_tz(w.hs_m, *w.tz_s));
    try {
      if (w.spreading == "cos-2s") s.spreading = std::make_shared<Cos2sSpreading>(w.spreading_exponent);
      if (w.spreading == "cos-n") s.spreading = std::make_shared<CosNSpreading>(w.spreading_exponent);
    } catch (const std::invalid_argument& e) {
      throw InputError(c.case_path + ": [[seaway]] " + w.name + ": " + e.what());
    }
    out.push_back(std::move(s));
  }
  return out;
}

PreparedCase prepare_case(const SolveCase& c, int threads) {
  PreparedCase pc;
  SeakeepingCase& sc = pc.sc;
  sc.drift_deg = c.drift_deg;
  // the case's first drift method (driftstrip solve runs the others after it)
  sc.drift_method = !c.drift_method.empty() && c.drift_method.front() == "tau" ? DriftMethod::Tau : DriftMethod::Asm;
  sc.tau_convective = c.tau_pressure == "direct" ? ConvectivePressure::Direct : ConvectivePressure::Tuck;
  if (!c.offsets_path.empty()) {
    sc.table = parse_offset_table(read_file(c.offsets_path), c.offsets_path);
    const OffsetTable& t = *sc.table;
    if (c.drift_deg.size() != 1 || c.drift_deg[0] != t.drift_deg) {
      if (!(c.drift_deg.size() == 1 && c.drift_deg[0] == 0.0))  // 0 is the default: take the table's
        throw InputError(c.case_path + ": [conditions] drift_deg: the offset table " + c.offsets_path + " is cut at " +
                         num10(t.drift_deg) + " deg; give drift_deg = [" + num10(t.drift_deg) + "] or a mesh");
    }
    sc.drift_deg = {t.drift_deg};
    if (std::abs(t.draft_m - c.draft_m) > 1e-6 * c.draft_m)
      throw InputError(c.case_path + ": [hull] draft_m = " + num10(c.draft_m) + " m, but the offset table is cut at " + num10(t.draft_m) +
                       " m");
    sc.hydro_hull = table_hydrostatics_hull(t, c.fluid);
    for (const auto& st : t.stations) {
      const auto hb = half_breadths(st, 0.0);
      if (!std::isnan(hb[0])) pc.breadth_m = std::max(pc.breadth_m, hb[0] + hb[1]);
    }
    sc.source = c.offsets_path;
  } else {
    FrameArgs fa;
    fa.units = c.units;
    fa.up = c.up;
    fa.translate = fmt::format("{:.17g},{:.17g},{:.17g}", c.translate_m.x(), c.translate_m.y(), c.translate_m.z());
    fa.accept_defects = c.accept_defects;
    sc.waterline_z_m = c.draft_m;  // the draft is measured from the baseline z = 0: it is the waterline z
    sc.mesh = load_hull(c.mesh_path, fa, sc.waterline_z_m);
    HydrostaticsOptions hopt;
    hopt.rho_kg_m3 = c.fluid.rho_kg_m3;
    hopt.lpp_m = c.lpp_m;
    try {
      pc.mesh_hydrostatics = compute_hydrostatics(*sc.mesh, sc.waterline_z_m, hopt);
    } catch (const InputError& e) {
      throw InputError(c.where("hull", c.key_lines.count("hull.waterline_z_m") ? "waterline_z_m" : "draft_m") + ": " + e.what() +
                       " (mesh " + c.mesh_path + ")");
    }
    warn_design_frame(c.mesh_path, *sc.mesh, *pc.mesh_hydrostatics, true);
    sc.hydro_hull = hydrostatic_data(*pc.mesh_hydrostatics, c.fluid.rho_kg_m3, c.fluid.g_m_s2);
    pc.breadth_m = pc.mesh_hydrostatics->waterline_breadth_m;
    sc.source = c.mesh_path;
  }
  const HydrostaticData& hd = sc.hydro_hull;
  const double volume = hd.volume_m3;
  const Eigen::Vector3d cob = hd.centre_of_buoyancy_m;  // hull frame, z from the waterline
  const double z_g = c.kg_m - c.draft_m;                // centre of gravity from the waterline
  pc.gm_m = transverse_metacentric_height(hd, z_g);
  if (!(pc.gm_m > 0))
    throw UnusableInputError(c.where("mass", "kg_m") + " = " + num10(c.kg_m) + " m is at or above the transverse metacentre (KM = " +
                             num10(pc.gm_m + c.kg_m) + " m above the baseline): the ship is unstable (GM = " + num10(pc.gm_m) + " m)");
  sc.mass_hull = case_mass_properties(c, volume, cob);
  if (c.mass_kg) {
    // with a mass other than rho V the roll restoring is rho g (int y^2 dA + V z_B) - m g z_G
    const double c44 = hydrostatic_restoring(hd, sc.mass_hull)(2, 2);
    if (!(c44 > 0))
      throw UnusableInputError(c.where("mass", "mass_kg") + " = " + num10(*c.mass_kg) + " kg with kg_m = " + num10(c.kg_m) +
                               " m leaves no roll restoring (C44 = " + num10(c44) + " N m): the ship is unstable");
    if (std::abs(*c.mass_kg / (c.fluid.rho_kg_m3 * volume) - 1) > 0.01)
      fmt::print(stderr, "warning: mass_kg differs from rho V = {:.6g} kg by more than 1 %: the ship does not float at the given draft\n",
                 c.fluid.rho_kg_m3 * volume);
  }
  if (std::abs(sc.mass_hull.cog_m.x() - cob.x()) > 0.005 * c.lpp_m)
    fmt::print(stderr,
               "warning: LCG {:.3f} m differs from the LCB {:.3f} m: the ship would trim; the motions are linearised about even keel\n",
               sc.mass_hull.cog_m.x(), cob.x());
  sc.lpp_m = c.lpp_m;
  sc.fluid = c.fluid;
  sc.sections.stations = c.stations;
  sc.sections.panels = c.panels;
  sc.sections.spacing = c.spacing == "cosine" ? StationSpacing::Cosine : StationSpacing::Uniform;
  sc.sections.irregular_frequency_removal = c.irregular_frequency_removal;
  sc.heading_deg = c.heading_deg;
  sc.speed_m_s = case_speeds(c);
  sc.omega_rad_s = case_frequencies(c);
  sc.threads = threads;
  sc.roll_damping = case_roll_damping(c, sc);
  sc.roll_amplitude.fixed_roll_amplitude_rad = c.roll_amplitude_deg * M_PI / 180;
  sc.roll_amplitude.wave_amplitude_m = c.wave_amplitude_m;
  sc.roll_amplitude.wave_steepness = c.wave_steepness;
  sc.seaways = case_seaways(c);  // an amplitude-dependent roll damping is linearised in each
  if (!sc.seaways.empty() && c.auto_frequencies) {
    // the frequencies the sea states' statistics need: their spectra's range and the roll resonance
    const double roll_dry = std::sqrt(c.fluid.g_m_s2 * pc.gm_m) / c.radius_of_gyration_m.x();
    std::vector<double> all = sc.omega_rad_s;
    const std::size_t given = all.size();
    for (double w : seaway_frequencies(sc.seaways, sc.speed_m_s, sc.heading_deg, roll_dry, c.fluid))
      if (std::none_of(all.begin(), all.end(), [&](double v) { return std::abs(v - w) < 1e-9; })) all.push_back(w);
    std::sort(all.begin(), all.end());
    if (all.size() > given)
      fmt::print(stderr, "note: {} wave frequencies added for the sea states' spectra and the roll resonance (docs/theory.md section 7; "
                         "[conditions] auto_frequencies = false keeps the case's own)\n",
                 all.size() - given);
    sc.omega_rad_s = all;
  }
  return pc;
}

std::shared_ptr<const RollDampingModel> case_roll_damping(const SolveCase& c, const SeakeepingCase& sc) {
  if (c.damping_model == "fraction") return std::make_shared<FractionOfCriticalRollDamping>(c.roll_critical_fraction);
  // Ikeda's formulas see the hull's own sections: its cut across the centreline (drift angle 0)
  if (sc.table && std::abs(sc.table->drift_deg) > 1e-9)
    throw InputError(c.where("damping", "model") + " = \"" + c.damping_model + "\" needs the hull's own sections, but the offset table " +
                     c.offsets_path + " is cut at " + num10(sc.table->drift_deg) + " deg: solve from the mesh, or use model = \"fraction\"");
  const OffsetTable own = sc.table ? *sc.table : make_problem(sc, 0.0).table;
  std::vector<BilgeKeel> keels;
  for (const auto& k : c.bilge_keels) keels.push_back({k.x_aft_m, k.x_fore_m, k.breadth_m});
  IkedaHull h = ikeda_hull_from_table(own, c.lpp_m, sc.mass_hull.cog_m.z(), sc.fluid, keels);
  // ITTC 7.5-02-01-03 (2011): sea water 1.1883e-6, fresh water 1.1386e-6 m^2/s at 15 C
  h.kinematic_viscosity_m2_s = c.kinematic_viscosity_m2_s.value_or(c.fluid.rho_kg_m3 >= 1010 ? 1.1883e-6 : 1.1386e-6);
  for (const auto& k : c.bilge_keels) {
    double covered = 0;
    for (const auto& s : h.sections)
      covered += std::max(0.0, std::min(k.x_fore_m, s.x_m + 0.5 * s.length_m) - std::max(k.x_aft_m, s.x_m - 0.5 * s.length_m));
    if (covered < 0.999 * (k.x_fore_m - k.x_aft_m))
      fmt::print(stderr, "warning: {}: the bilge keel from x = {} to {} m lies partly outside the wetted length ({} of {} m on the hull)\n",
                 c.where("damping", "bilge_keel"), num10(k.x_aft_m), num10(k.x_fore_m), num10(covered), num10(k.x_fore_m - k.x_aft_m));
  }
  if (c.damping_model == "ikeda") return std::make_shared<IkedaRollDamping>(std::move(h));
  SimplifiedIkedaHull sh;
  sh.lpp_m = h.lpp_m, sh.beam_m = h.beam_m, sh.draft_m = h.draft_m;
  sh.block_coefficient = h.block_coefficient, sh.midship_coefficient = h.midship_coefficient;
  sh.og_m = h.og_m(), sh.rho_kg_m3 = h.rho_kg_m3, sh.g_m_s2 = h.g_m_s2;
  sh.kinematic_viscosity_m2_s = h.kinematic_viscosity_m2_s;
  // one pair of keels: the total length, the length-weighted breadth
  for (const auto& k : c.bilge_keels) {
    sh.bilge_keel_length_m += k.x_fore_m - k.x_aft_m;
    sh.bilge_keel_breadth_m += k.breadth_m * (k.x_fore_m - k.x_aft_m);
  }
  if (sh.bilge_keel_length_m > 0) sh.bilge_keel_breadth_m /= sh.bilge_keel_length_m;
  for (const std::string& w : simplified_ikeda_range(sh)) fmt::print(stderr, "warning: {}: {}\n", c.where("damping", "model"), w);
  const double wmax = simplified_ikeda_max_omega(sh);
  double we_max = 0;
  for (double u : sc.speed_m_s)
    for (double chi : sc.heading_deg)
      for (double w : sc.omega_rad_s) we_max = std::max(we_max, std::abs(make_wave_condition(w, u, chi * M_PI / 180, c.fluid.g_m_s2).omega_e_rad_s));
  if (we_max > wmax)
    fmt::print(stderr,
               "warning: {}: the simplified Ikeda method holds up to omega_hat = omega sqrt(B / 2g) = 1, omega_e = {:.3g} rad/s; "
               "the case's encounter frequencies reach {:.3g} rad/s (the roll natural frequency is usually well below it)\n",
               c.where("damping", "model"), wmax, we_max);
  return std::make_shared<SimplifiedIkedaRollDamping>(sh);
}

}  // namespace driftstrip::app
