// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file hull_loading.h
/// A hull from a mesh file as every entry point takes it (the command line, Python): read, brought into the
/// design frame, welded, and put through the same check (self-intersections included), so that none takes a
/// mesh that `driftstrip check` refuses (docs/conventions.md#mesh-defects).
#include <optional>
#include <string>
#include <vector>

#include "geometry/triangle_mesh.h"

namespace driftstrip {

/// @param[in] path mesh file (any assimp format, gzip or not)
/// @param[in] frame units, axes, translation
/// @param[in] accept defect kinds taken as warnings (mesh_defect_kinds())
/// @param[in] waterline_z_m the waterline, when known: only faces reaching below it are tested for self-intersections
/// @param[out] warnings what was tolerated, accepted or repaired (may be null)
/// @return the welded (and repaired) hull
/// @throws UnusableInputError naming the file and every defect that is not accepted; InputError for a file that cannot be read
TriangleMesh load_checked_hull(const std::string& path, const MeshFrame& frame, const std::vector<std::string>& accept,
                               std::optional<double> waterline_z_m, std::vector<std::string>* warnings);

}  // namespace driftstrip
