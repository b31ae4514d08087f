// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file roll_damping.h
/// The roll-damping seam: viscous roll damping that potential flow does not give, as one interface with
/// one class per model (as xdyn's force models). The seakeeping solver asks the model for the ship's own
/// (hull-frame) B44 at each wave and turns it into the travel frame as a tensor (docs/theory.md section 4).
/// Models may depend on the frequency, the speed, the drift angle, the sections and the roll amplitude.
#include <memory>
#include <string>
#include <vector>

#include "solver/motions/modes.h"

namespace driftstrip {

struct StripStation;

/// What a roll-damping model may use at one wave. Hull axes, about the origin (midship, waterline).
struct RollDampingContext {
  double omega_e_rad_s = 0;   ///< |encounter frequency| of the wave
  double speed_m_s = 0;       ///< ship speed along its track
  double drift_rad = 0;       ///< beta
  double c44_n_m = 0;         ///< roll restoring
  double m44_kg_m2 = 0;       ///< rigid-body roll inertia
  double a44_kg_m2 = 0;       ///< roll added inertia at omega_e (strip theory)
  double b44_potential_n_m_s = 0;  ///< potential (wave) roll damping at omega_e (strip theory)
  double roll_amplitude_rad = 0;   ///< for amplitude-dependent models (0: not known)
  const std::vector<StripStation>* stations = nullptr;  ///< the sections, travel frame (may be null)
};

/// A model of the additional (viscous) roll damping.
class RollDampingModel {
 public:
  virtual ~RollDampingModel() = default;
  /// The model's name as a case file names it ("fraction", ...).
  virtual std::string name() const = 0;
  /// Additional hull-frame roll damping B44 (N m s) at one wave.
  /// @param[in] ctx the wave and the ship @throws std::runtime_error when the model cannot apply (e.g. C44 <= 0)
  virtual double b44(const RollDampingContext& ctx) const = 0;
};

/// A fraction zeta of critical damping of the ship's own roll, B44 = 2 zeta sqrt(C44 (M44 + A44))
/// (the usual placeholder of strip codes; e.g. Journee & Massie 2001, Offshore Hydromechanics, eq. 6.40).
class FractionOfCriticalRollDamping final : public RollDampingModel {
 public:
  /// @param[in] fraction zeta, from 0 to 1
  explicit FractionOfCriticalRollDamping(double fraction);
  std::string name() const override { return "fraction"; }
  double b44(const RollDampingContext& ctx) const override;
  double fraction() const { return fraction_; }

 private:
  double fraction_;
};

}  // namespace driftstrip
