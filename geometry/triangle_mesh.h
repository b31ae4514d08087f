// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file triangle_mesh.h
/// The plain triangle-mesh value type that every geometry stage passes on, and the frame
/// transform that brings an imported mesh into the project's design frame
/// (docs/conventions.md: metres, x forward from midship, y to port, z up from the baseline).
#include <Eigen/Dense>
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/errors.h"

namespace driftstrip {

/// An indexed triangle mesh.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;  ///< #V vertex positions (m)
  std::vector<std::array<int, 3>> faces;  ///< #F triangles, indices into vertices, counter-clockwise seen from outside
};

/// Length units a mesh file may be written in.
enum class LengthUnit { Millimetre, Centimetre, Metre, Inch, Foot };

/// How an imported mesh maps to the design frame.
struct MeshFrame {
  LengthUnit unit = LengthUnit::Metre;   ///< unit of the file's coordinates
  char up = 'z';                         ///< the file's vertical axis: 'z' (as is) or 'y'
  Eigen::Vector3d translate_m{0, 0, 0};  ///< added after scaling and axis swap (m)
  bool keel_to_zero = false;             ///< shift z so that the lowest point lies on z = 0 (baseline)
};

/// Metres per unit. @param[in] u unit. @return scale factor to metres.
double metres_per_unit(LengthUnit u);
/// Parse "mm", "cm", "m", "in", "ft". @throws InputError naming the accepted values.
LengthUnit parse_length_unit(const std::string& s);

/// Bring a mesh into the design frame.
/// With up = 'y' the file axes (x, y, z) become (x, -z, y): a proper rotation of +90 deg about x,
/// so a file with x forward, y up and z to starboard arrives with y to port and z up.
/// @param[in,out] mesh mesh to transform in place
/// @param[in] frame units, up axis and translation
void apply_frame(TriangleMesh& mesh, const MeshFrame& frame);

/// Merge vertices with identical coordinates (STL stores three vertices per facet) and drop the
/// faces that become degenerate by repeated indices. Exact comparison: text and binary STL
/// write shared corners with identical digits.
/// @param[in,out] mesh mesh to weld in place
/// @return number of faces removed because two of their corners coincide
int weld_vertices(TriangleMesh& mesh);

/// One use of an undirected edge by a face: vertices a < b, and whether the face runs it a -> b.
struct EdgeUse {
  int a, b;
  bool forward;
};

/// Every edge of every face, sorted by (a, b), so that the uses of one edge are adjacent (a sorted array
/// instead of a node-based map: a 1M-triangle hull has 3M uses). A closed, consistently oriented mesh has
/// each edge twice, once forward; a border edge appears once.
/// @param[in] mesh  triangle mesh.
/// @return 3 #faces edge uses.
std::vector<EdgeUse> sorted_edge_uses(const TriangleMesh& mesh);

/// Axis-aligned bounding box. @param[in] mesh non-empty mesh. @return {min, max}.
std::array<Eigen::Vector3d, 2> bounding_box(const TriangleMesh& mesh);

/// Outward unit normal times twice the area of face f (right-hand rule on the corner order).
Eigen::Vector3d face_area_vector(const TriangleMesh& mesh, int f);

/// Signed volume enclosed by the mesh below its highest point: positive when the faces are
/// oriented outward. Valid for a closed mesh and for a hull with an open deck at its top (the
/// missing deck lies in the reference plane and contributes nothing). Divergence theorem with
/// F = (0, 0, z - z_top).
double signed_volume(const TriangleMesh& mesh);

/// Reverse the orientation of every face. @param[in,out] mesh mesh
void flip_orientation(TriangleMesh& mesh);

/// Rotate about the vertical axis through (x, y) = (0, 0) by angle psi (rad, counter-clockwise
/// seen from above, i.e. bow towards port for psi > 0). @param[in] mesh input. @return rotated copy.
TriangleMesh rotate_about_z(const TriangleMesh& mesh, double psi_rad);

/// FNV-1a 64-bit hash of the vertex coordinates and face indices, as 16 hex digits: names the
/// source mesh in offset-file headers.
std::string mesh_hash(const TriangleMesh& mesh);

}  // namespace driftstrip
