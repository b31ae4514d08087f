// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file case_file.h
/// The TOML case file of `driftstrip solve` (docs/formats.md#case-file), read with toml++ and
/// validated: every error names the key (and line) and what was expected.
#include <Eigen/Dense>

#include "solver/waves/waves.h"
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace driftstrip::app {

/// A sea state of the case file's [[seaway]] list (docs/formats.md#case-file).
struct SeawaySpec {
  std::string name;
  std::string spectrum = "jonswap";  ///< jonswap, pierson-moskowitz, ittc
  double hs_m = 0;
  std::optional<double> tp_s, tz_s, t1_s, gamma;
  double main_heading_deg = 180;
  std::string spreading = "long-crested";  ///< long-crested, cos-2s, cos-n
  double spreading_exponent = 0;           ///< s of cos-2s, n of cos-n
};

/// A criterion of the case file's [[operability.criterion]] list (docs/formats.md#case-file).
struct CriterionSpec {
  std::string name;
  std::string quantity;  ///< a mode at G (sway .. yaw) or a point quantity (acceleration_z, relative_motion_z, ...)
  std::string point;     ///< the [[points]] name for point quantities
  std::optional<double> rms_limit;          ///< SI units (m, rad, m/s^2) ...
  std::optional<double> probability_limit;  ///< ... or a probability per cycle of exceeding level_m
  double level_m = 0, velocity_m_s = 0;
};

/// The case file's [operability] table.
struct OperabilitySpec {
  std::string criteria;  ///< "" or "nordforsk-merchant"
  std::string bridge = "bridge";        ///< the [[points]] name of the bridge (preset criteria)
  std::optional<double> bow_freeboard_m;  ///< for the preset's deck wetness at the forward perpendicular
  std::string spectrum = "jonswap";     ///< jonswap (Tp), pierson-moskowitz (Tp), ittc (Tz)
  std::optional<double> gamma;
  std::vector<double> periods_s;        ///< Tp or Tz
  std::string scatter_path;             ///< CSV hs_m,period_s,weight (absolute path) or empty
  std::vector<CriterionSpec> criterion;
};

/// The case file's [equilibrium] table: the steady load whose balance sets the drift angle.
struct EquilibriumSpec {
  double lateral_force_n = 0, yaw_moment_n_m = 0;  ///< a given steady load, hull axes (to port, bow to port)
  bool wind = false;
  double wind_speed_m_s = 0, wind_from_deg = 90, wind_lateral_area_m2 = 0, wind_length_m = 0, wind_c_y = 0, wind_c_n = 0;
  std::string seaway;  ///< a [[seaway]] name whose mean drift force joins ("" none)
  double max_drift_deg = 30;
};

/// A validated case. Paths are absolute (resolved against the case file's folder).
struct SolveCase {
  std::string case_path;
  // [hull]
  std::string mesh_path;     ///< either a mesh ...
  std::string offsets_path;  ///< ... or a native offset file (drift 0 only)
  double draft_m = 0;        ///< above the baseline z = 0: the waterline z of the design frame (draft_m or waterline_z_m)
  std::vector<std::string> accept_defects;  ///< mesh defects taken as warnings (mesh_defect_kinds())
  double lpp_m = 0;
  std::string units = "m", up = "z";
  Eigen::Vector3d translate_m{0, 0, 0};
  // [mass]
  double kg_m = 0;                                     ///< centre of gravity above the baseline
  std::optional<double> lcg_m;                         ///< design frame; default: the LCB
  Eigen::Vector3d radius_of_gyration_m{0, 0, 0};       ///< roll, pitch, yaw
  Eigen::Vector3d products_of_inertia_kg_m2{0, 0, 0};  ///< Ixy, Ixz, Iyz about G, hull axes
  std::optional<double> mass_kg;                       ///< default rho * volume
  // [environment]
  Fluid fluid;  ///< rho_kg_m3, g_m_s2
  // [sections]
  int stations = 24;
  int panels = 60;
  std::string spacing = "uniform";
  bool irregular_frequency_removal = true;
  // [damping]
  std::string damping_model = "fraction";  ///< fraction, ikeda, simplified-ikeda
  double roll_critical_fraction = 0.05;    ///< the fraction model's zeta
  double roll_amplitude_deg = 0;           ///< fixed roll amplitude of the amplitude-dependent models ...
  double wave_amplitude_m = 0;             ///< ... or iterated per wave in waves of this amplitude ...
  double wave_steepness = 0;               ///< ... or of this steepness H / lambda
  std::optional<double> kinematic_viscosity_m2_s;  ///< default: sea water at 15 C (fresh below 1010 kg/m^3)
  struct BilgeKeelSpec {
    double x_aft_m = 0, x_fore_m = 0, breadth_m = 0;  ///< design frame x (from midship), height of the keel
  };
  std::vector<BilgeKeelSpec> bilge_keels;  ///< [[damping.bilge_keel]]
  // [conditions]
  std::vector<double> froude;  ///< or from speed_kn
  std::vector<double> speed_kn;
  std::vector<double> drift_deg{0.0};
  /// The drift methods to solve the case by ("asm", "tau"; docs/formats.md#case-file): the first one's results are the
  /// main outputs, a second one's go to a folder of its own beside a comparison of the two.
  std::vector<std::string> drift_method{"asm"};
  /// The tau method's convective pressure: "tuck" (Tuck's theorem, as STF's speed terms) or "direct" (theory.md §11).
  std::string tau_pressure = "tuck";
  std::vector<double> heading_deg{180.0};
  std::vector<double> wavelength_over_lpp;  ///< either these ...
  std::vector<double> omega_rad_s;          ///< ... or these
  bool auto_frequencies = true;             ///< with [[seaway]]: add the frequencies the spectra and the roll resonance need
  // [output]
  bool plots = true;
  bool offsets = true;  ///< write the offset table and body plan per drift angle
  bool wamit = false;   ///< write WAMIT-format files per drift angle and speed (docs/formats.md#wamit-files)
  // [[seaway]], [[points]]
  std::vector<SeawaySpec> seaways;  ///< sea states for statistics.csv
  struct Point {
    std::string name;
    Eigen::Vector3d design_m;  ///< design frame: x from midship, y to port, z above the baseline
  };
  std::vector<Point> points;  ///< where statistics.csv gives displacements and accelerations
  std::optional<OperabilitySpec> operability;  ///< [operability]
  std::optional<EquilibriumSpec> equilibrium;  ///< [equilibrium]
  /// Line of each key given, as "table.key" (e.g. "hull.draft_m"), for messages about values that are
  /// read correctly but turn out unusable later (an unstable KG, a draft above the deck).
  std::map<std::string, int> key_lines;
  /// "FILE:LINE: [table] key" for such a message. @param[in] table table name @param[in] key key
  std::string where(const std::string& table, const std::string& key) const;
};

/// Read and validate a case file.
/// @throws InputError naming the file, the key and the line
SolveCase read_case(const std::string& path);

/// Parse case-file text as if read from `path` (relative paths resolve against its folder).
/// @param[in] check_files when false, missing mesh files are not an error (fuzzing, tests)
SolveCase parse_case(const std::string& text, const std::string& path, bool check_files = true);

}  // namespace driftstrip::app
