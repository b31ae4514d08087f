// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file mesh_writers.h
/// Writing the few mesh formats driftstrip produces (the welded, repaired hull of `check -o`, lofted hulls).
#include <string>

#include "geometry/triangle_mesh.h"

namespace driftstrip {

/// Mesh file formats driftstrip writes.
enum class MeshFormat { StlBinary, StlAscii, Obj, Ply, Off };
/// Format from a file name's ending (.stl is binary STL). @throws InputError for other endings.
MeshFormat mesh_format_from_path(const std::string& path);
/// The mesh as the bytes of a file of the given format (coordinates with 17 significant digits in text formats).
std::string mesh_to_string(const TriangleMesh& mesh, MeshFormat format, const std::string& name = "driftstrip");

}  // namespace driftstrip
