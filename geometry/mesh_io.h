// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file mesh_io.h
/// Reading meshes of any format assimp knows (STL text and binary, OBJ, PLY, OFF, ...), gzip-compressed
/// or not. Writing: mesh_writers.h.
#include "geometry/mesh_writers.h"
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

}  // namespace driftstrip
