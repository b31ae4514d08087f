// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file mesh_io.h
/// Reading meshes of any format assimp knows (STL text and binary, OBJ, PLY, OFF, ...) and
/// writing the few formats driftstrip produces.
#include "geometry/triangle_mesh.h"

#include <string>

namespace driftstrip {

/// Result of load_mesh.
struct LoadedMesh {
  TriangleMesh mesh;      ///< welded, in the design frame
  int raw_vertices = 0;   ///< vertices in the file, before welding
  int dropped_faces = 0;  ///< faces that collapsed when coincident vertices were welded
};

/// Read a mesh file, drop normals and other attributes, weld coincident vertices, and apply
/// the frame transform.
/// @param[in] path mesh file
/// @param[in] frame units, up axis and translation of the file
/// @throws InputError naming the file and what is wrong (missing, empty, unreadable, truncated,
///         no triangles, non-finite coordinates)
LoadedMesh load_mesh(const std::string& path, const MeshFrame& frame = {});

/// Mesh file formats driftstrip writes.
enum class MeshFormat { StlBinary, StlAscii, Obj, Ply, Off };
/// Format from a file name's ending (.stl is binary STL). @throws InputError for other endings.
MeshFormat mesh_format_from_path(const std::string& path);
/// The mesh as the bytes of a file of the given format (coordinates with 17 significant digits in text formats).
std::string mesh_to_string(const TriangleMesh& mesh, MeshFormat format, const std::string& name = "driftstrip");

}  // namespace driftstrip
