// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file cli_common.h
/// Options shared by the subcommands (mesh frame) and the exit-status convention:
/// 0 success, 1 the input is understood but unusable (e.g. a defective mesh), 2 bad input or usage.
#include <CLI/CLI.hpp>

#include <string>

#include "geometry/mesh_io.h"

namespace driftstrip::app {

constexpr int kExitOk = 0;
constexpr int kExitDefect = 1;
constexpr int kExitInput = 2;

/// Frame options as given on the command line.
struct FrameArgs {
  std::string units = "m";
  std::string up = "z";
  std::string translate;  ///< "dx,dy,dz" in metres
  bool keel_to_zero = false;
  /// Register --units, --up, --translate, --keel-to-zero on a subcommand.
  void add_to(CLI::App& cmd);
  /// Validated frame. @throws InputError
  MeshFrame frame() const;
};

/// Load a mesh, check it (without the self-intersection test) and print its warnings.
/// @throws InputError with the first defect when it cannot serve as a hull
TriangleMesh load_hull(const std::string& path, const FrameArgs& frame);

/// Waterline z in the mesh frame from --draft (above the lowest point) or --waterline-z.
double waterline_from_args(const TriangleMesh& mesh, double draft, double waterline_z);

/// Parse "a,b,c" into three finite numbers. @throws InputError naming the option.
Eigen::Vector3d parse_triple(const std::string& text, const std::string& option);

}  // namespace driftstrip::app
