// SPDX-License-Identifier: GPL-3.0-or-later
// The tau strip method of a drifting ship; see tau_strip.h and docs/theory.md section 11.
#include "solver/seakeeping/tau_strip.h"

#include "solver/section/cross_flow_section.h"
#include "solver/section/section_panels.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace driftstrip {

Vector5cd hull_to_travel(const Vector5cd& h, double beta, Complex surge) {
  const double c = std::cos(beta), s = std::sin(beta);
  Vector5cd t = h;
  t(index(Mode::Sway)) = -s * surge + c * h(index(Mode::Sway));
  t(index(Mode::Roll)) = c * h(index(Mode::Roll)) + s * h(index(Mode::Pitch));
  t(index(Mode::Pitch)) = -s * h(index(Mode::Roll)) + c * h(index(Mode::Pitch));
  return t;
}

namespace {
/// The surge the rotations give the centre of gravity, (theta x r_G)_x = pitch z_G - yaw y_G (the rigid surge is not
/// solved), for the turn of its translations into the travel frame.
Complex surge_at(const Vector5cd& xi, const Eigen::Vector3d& cog) {
  return xi(index(Mode::Pitch)) * cog.z() - xi(index(Mode::Yaw)) * cog.y();
}

/// A section in a cross-flow as the strip sum takes it: its potentials psi and their -rho Int psi n dl as a, b, and
/// apart from them what the stream's convective pressure adds (StationCrossFlow, strip.h), which has no x-derivative.
RadiationSolution as_strip_section(const CrossFlowRadiation& c, const BemOptions& bem, StationCrossFlow& cross) {
  RadiationSolution r;
  r.omega_rad_s = c.omega_rad_s;
  r.wave_number_1_m = wave_number(c.omega_rad_s, bem);
  r.panels = c.panels;
  r.potential = c.potential;
  r.normal_velocity = c.normal_velocity;
  coefficients_from_potentials(r, bem.rho_kg_m3, r.added_mass, r.damping);
  const double w = c.omega_rad_s;
  const Complex iw(0.0, w);
  cross.convective_t = (w * w) * (c.added_mass - r.added_mass).cast<Complex>() - iw * (c.damping - r.damping).cast<Complex>();
  cross.diffraction = c.diffraction.front();
  cross.convective_diffraction = c.convective_diffraction.front();
  return r;
}
}  // namespace

TauStripSolver::TauStripSolver(SeakeepingProblem own_cut, ConvectivePressure convective)
    : p_(own_cut), convective_(convective), ordinary_(std::move(own_cut)) {
  if (p_.table.drift_deg != 0.0)
    throw std::invalid_argument("tau strip method: the hull's own sections are needed (a cut at drift 0, not " +
                                std::to_string(p_.table.drift_deg) + " deg)");
  strip_hull_ = std::make_unique<StripHull>(ordinary_.stations());
  mass_ = ordinary_.mass_matrix();
  restoring_ = ordinary_.restoring_matrix();
}

ConditionResult TauStripSolver::solve(double drift_deg, double speed, double heading_deg, double omega) {
  const double beta = drift_deg * M_PI / 180.0;
  const double W = -speed * std::sin(beta);  // the water past the section along +y: the ship moves to port at beta > 0
  const double u = speed * std::cos(beta);   // along the hull
  const double g = p_.bem.g_m_s2;
  if (W == 0.0) {
    // no cross-flow: the ordinary strip method on the hull's own sections, the wave at its hull-frame heading and the
    // ship at its speed along the hull (u = U at beta = 0; at U = 0 the heading alone turns)
    ConditionResult r = ordinary_.solve(u, heading_deg + drift_deg, omega);
    r.drift_deg = drift_deg;
    r.heading_deg = heading_deg;
    r.speed_m_s = speed;
    r.motion_hull = r.motion_travel;
    r.force_hull = r.force_travel;
    r.motion_travel = hull_to_travel(r.motion_hull, beta, surge_at(r.motion_hull, p_.mass_travel.cog_m));
    r.force_travel = hull_to_travel(r.force_hull, beta);
    r.froude_krylov_travel = hull_to_travel(r.froude_krylov_travel, beta);
    r.diffraction_travel = hull_to_travel(r.diffraction_travel, beta);
    r.added_mass = travel_to_hull_matrix(r.added_mass, -beta);
    r.damping = travel_to_hull_matrix(r.damping, -beta);
    r.mean_forces = MeanWaveForces{};
    return r;
  }

  ConditionResult r;
  r.drift_deg = drift_deg;
  r.heading_deg = heading_deg;
  r.speed_m_s = speed;
  r.froude = p_.lpp_m > 0 ? speed / std::sqrt(g * p_.lpp_m) : 0.0;
  const double chi = heading_deg * M_PI / 180.0, chi_hull = chi + beta;
  // the hull-frame wave: heading chi + beta, the speed along the hull u; its encounter frequency is the whole
  // velocity's, omega - k U cos chi (encounter_frequency_hull)
  WaveCondition wave = make_wave_condition(omega, u, chi_hull, g);
  wave.omega_e_rad_s = encounter_frequency_hull(omega, wave.wave_number_1_m, u, -W, chi_hull);
  if (!wave_columns(wave, p_.lpp_m, r)) return r;
  // A wave the ship overtakes (omega_e < 0) is solved as the conjugate problem at |omega_e|, as SeakeepingSolver does
  // (docs/theory.md section 5): the stream's free-surface operator (i omega_e + W d/dy)^2 conjugates with the time
  // factor into the one at |omega_e| in the same stream, so the sections are those at |omega_e|, and the wave becomes the
  // one at chi_h + pi with -omega; the motions are reported conjugated at |omega_e| (encounter_reversed).
  if (std::abs(std::abs(wave.omega_e_rad_s * W / g) - 0.25) < 1e-6) {
    std::ostringstream o;
    o << "tau = |omega_e W| / g = " << std::abs(wave.omega_e_rad_s * W / g)
      << " is at the critical 1/4 of the sections' upstream waves: not solved";
    r.note = o.str();
    return r;
  }
  r.encounter_reversed = wave.omega_e_rad_s < 0;
  if (r.encounter_reversed) {
    wave.omega_e_rad_s = -wave.omega_e_rad_s;
    wave.omega_rad_s = -wave.omega_rad_s;
    wave.heading_rad += M_PI;
    r.omega_e_rad_s = wave.omega_e_rad_s;
  }
  const double we = wave.omega_e_rad_s;
  BemOptions bem = p_.bem;
  bem.roll_axis_m = Eigen::Vector2d::Zero();  // the strips' roll about the origin
  const std::vector<StripStation>& stations = ordinary_.stations();
  std::vector<RadiationSolution> sections(stations.size());
  std::vector<StationCrossFlow> cross(stations.size());
  const CrossFlowIncidentWave incident{wave.wave_number_1_m, std::sin(wave.heading_rad), wave.omega_rad_s};
  for (std::size_t k = 0; k < stations.size(); ++k) {
    const CrossFlowRadiation c = solve_cross_flow_radiation(stations[k].geometry, we, W, bem, {incident}, convective_);
    if (!c.added_mass.allFinite() || !c.damping.allFinite() || !c.diffraction.front().allFinite() ||
        !c.convective_diffraction.front().allFinite())
      throw std::runtime_error("non-finite section coefficients at stage 'section in a cross-flow', station x = " +
                               std::to_string(stations[k].x_m) + " m, omega_e = " + std::to_string(we) + " rad/s");
    sections[k] = as_strip_section(c, bem, cross[k]);
    ++cross_flow_solves_;
  }
  StripOptions so;
  static_cast<Fluid&>(so) = p_.bem;
  so.transom_terms = p_.transom_terms;
  so.symmetrize_section_coefficients = false;  // the stream makes the sections' a_jk != a_kj (theory.md section 11)
  const StripCondition strip = strip_condition_in_cross_flow(*strip_hull_, sections, wave, cross, so);
  const StripCoefficients& coef = strip.coefficients;
  const WaveExcitation& exc = strip.excitation;

  // the roll damping model on the hull's own roll (hull axes are the equations' axes here)
  const int roll = index(Mode::Roll);
  RollDampingContext ctx = hull_roll_context(we, speed, beta, mass_, restoring_, coef.added_mass, coef.damping, &stations);
  auto motions_at = [&](double phi) {
    ctx.roll_amplitude_rad = phi;
    const Matrix5d b_add = hull_roll_damping_matrix(p_.roll_damping.get(), ctx, r);
    return solve_motions(mass_, coef.added_mass, coef.damping + b_add, restoring_, exc.total, wave);
  };
  const double wave_amp = regular_wave_amplitude(p_.roll_amplitude, wave.wave_number_1_m);
  auto roll_of = [&](const MotionResponse& m) { return wave_amp * std::abs(m.xi(roll)); };
  const MotionResponse resp = motions_with_roll_amplitude(p_.roll_damping.get(), p_.roll_amplitude, wave_amp, we, motions_at, roll_of, r);

  const Eigen::Vector3cd tg = translation_at_point(resp, p_.mass_travel.cog_m);  // hull axes at beta = 0's cut
  r.motion_hull = resp.xi;
  r.motion_hull(index(Mode::Sway)) = tg.y();
  r.motion_hull(index(Mode::Heave)) = tg.z();
  r.motion_travel = hull_to_travel(r.motion_hull, beta, tg.x());
  r.force_hull = exc.total;
  r.force_travel = hull_to_travel(exc.total, beta);
  r.froude_krylov_travel = hull_to_travel(exc.froude_krylov, beta);
  r.diffraction_travel = hull_to_travel(exc.diffraction, beta);
  r.added_mass = travel_to_hull_matrix(coef.added_mass, -beta);  // hull -> travel
  r.damping = travel_to_hull_matrix(coef.damping, -beta);
  for (int j = 0; j < 5; ++j)
    if (!std::isfinite(std::abs(r.motion_hull(j))) || !std::isfinite(std::abs(r.force_hull(j))))
      throw std::runtime_error("non-finite motion or force at omega = " + std::to_string(omega) + " rad/s, heading " +
                               std::to_string(heading_deg) + " deg, drift " + std::to_string(drift_deg) +
                               " deg: stage 'motions in a cross-flow'");
  r.solved = true;
  return r;
}

}  // namespace driftstrip
