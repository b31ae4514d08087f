// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file cli_common.h
/// Options shared by the subcommands (mesh frame) and the exit-status convention:
/// 0 success, 1 the input is understood but unusable (e.g. a defective mesh), 2 bad input or usage.
#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

#include "geometry/hydrostatics.h"
#include "geometry/mesh_io.h"

namespace driftstrip::app {

/// The program's version, printed by --version and written into summary.json.
inline constexpr const char* kVersion = "0.2.0";

constexpr int kExitOk = 0;
constexpr int kExitDefect = 1;
constexpr int kExitInput = 2;

/// Frame options as given on the command line.
struct FrameArgs {
  std::string units = "m";
  std::string up = "z";
  std::string translate;  ///< "dx,dy,dz" in metres
  bool keel_to_zero = false;
  std::vector<std::string> accept_defects;  ///< mesh defect kinds taken as warnings (mesh_defect_kinds())
  /// Register --units, --up, --translate, --keel-to-zero, --accept-defects on a subcommand.
  void add_to(CLI::App& cmd);
  /// Validated frame. @throws InputError
  MeshFrame frame() const;
};

/// Load a mesh and run the same check as `driftstrip check` (self-intersections included); print its
/// warnings. Every command that takes a hull calls this, so none takes a mesh that check refuses.
/// @param[in] path mesh file
/// @param[in] frame units, axes, translation and accepted defects
/// @param[in] waterline_z_m the waterline, when known: self-intersections wholly above it are warnings
/// @throws UnusableInputError naming the file and every defect that is not accepted
TriangleMesh load_hull(const std::string& path, const FrameArgs& frame, std::optional<double> waterline_z_m = std::nullopt);

/// Print design_frame_warnings (geometry/design_frame.h) for a hull, prefixed with its file.
void warn_design_frame(const std::string& path, const TriangleMesh& mesh, const Hydrostatics& h, bool lpp_given);

/// Waterline z in the design frame from --draft (above the baseline z = 0, so equal to it) or --waterline-z.
/// @throws InputError unless exactly one is given, or when the draft is not positive
double waterline_from_args(double draft, double waterline_z);

/// A number as the CSV files and messages write it: 10 significant digits (%.10g).
std::string num10(double v);

/// Parse "a,b,c" into three finite numbers. @throws InputError naming the option.
Eigen::Vector3d parse_triple(const std::string& text, const std::string& option);

}  // namespace driftstrip::app
