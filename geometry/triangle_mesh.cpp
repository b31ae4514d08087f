// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/triangle_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <numeric>
#include <tuple>

namespace driftstrip {

double metres_per_unit(LengthUnit u) {
  switch (u) {
    case LengthUnit::Millimetre:
      return 1e-3;
    case LengthUnit::Centimetre:
      return 1e-2;
    case LengthUnit::Metre:
      return 1.0;
    case LengthUnit::Inch:
      return 0.0254;
    case LengthUnit::Foot:
      return 0.3048;
  }
  return 1.0;
}

LengthUnit parse_length_unit(const std::string& s) {
  if (s == "mm") return LengthUnit::Millimetre;
  if (s == "cm") return LengthUnit::Centimetre;
  if (s == "m") return LengthUnit::Metre;
  if (s == "in") return LengthUnit::Inch;
  if (s == "ft") return LengthUnit::Foot;
  throw InputError("unknown length unit '" + s + "': expected one of mm, cm, m, in, ft");
}

void apply_frame(TriangleMesh& mesh, const MeshFrame& frame) {
  const double s = metres_per_unit(frame.unit);
  for (auto& v : mesh.vertices) {
    Eigen::Vector3d p = s * v;
    if (frame.up == 'y') p = Eigen::Vector3d(p.x(), -p.z(), p.y());
    v = p + frame.translate_m;
  }
  if (frame.keel_to_zero && !mesh.vertices.empty()) {
    const double zmin = bounding_box(mesh)[0].z();
    for (auto& v : mesh.vertices) v.z() -= zmin;
  }
}

int weld_vertices(TriangleMesh& mesh) {
  // An open-addressing hash of the coordinates gives each vertex the smallest index with the same
  // coordinates: time linear in the vertices (an STL of 1M triangles carries 3M), no node allocations.
  // Ids follow the first appearance in the file. Coordinates compare by value (-0.0 equals 0.0: the
  // hash is taken of x + 0.0, which turns -0.0 into +0.0; NaN never reaches here, load_mesh refuses it).
  const std::size_t n = mesh.vertices.size();
  std::size_t cap = 16;
  while (cap < 2 * n) cap <<= 1;
  std::vector<std::uint32_t> slot(cap, UINT32_MAX);
  auto bits = [](double v) {
    v += 0.0;
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
  };
  auto hash = [&](const Eigen::Vector3d& p) {
    std::uint64_t h = bits(p.x()) * 0x9E3779B97F4A7C15ull;
    h = (h ^ (h >> 29) ^ bits(p.y())) * 0xBF58476D1CE4E5B9ull;
    h = (h ^ (h >> 32) ^ bits(p.z())) * 0x94D049BB133111EBull;
    return static_cast<std::size_t>(h ^ (h >> 31));
  };
  std::vector<std::uint32_t> first(n);  // for each vertex, the smallest index with the same coordinates
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& p = mesh.vertices[i];
    for (std::size_t s = hash(p) & (cap - 1);; s = (s + 1) & (cap - 1)) {
      if (slot[s] == UINT32_MAX) {
        slot[s] = static_cast<std::uint32_t>(i);
        first[i] = static_cast<std::uint32_t>(i);
        break;
      }
      if (mesh.vertices[slot[s]] == p) {
        first[i] = slot[s];
        break;
      }
    }
  }
  std::vector<int> remap(n, -1);
  std::vector<Eigen::Vector3d> unique;
  unique.reserve(n / 2 + 1);
  for (std::size_t i = 0; i < n; ++i) {
    if (first[i] == i) {
      remap[i] = static_cast<int>(unique.size());
      unique.push_back(mesh.vertices[i]);
    }
  }
  for (std::size_t i = 0; i < n; ++i) remap[i] = remap[first[i]];
  std::vector<std::array<int, 3>> faces;
  faces.reserve(mesh.faces.size());
  int dropped = 0;
  for (const auto& f : mesh.faces) {
    std::array<int, 3> g{remap[f[0]], remap[f[1]], remap[f[2]]};
    if (g[0] == g[1] || g[1] == g[2] || g[0] == g[2]) {
      ++dropped;
      continue;
    }
    faces.push_back(g);
  }
  mesh.vertices = std::move(unique);
  mesh.faces = std::move(faces);
  return dropped;
}

std::vector<EdgeUse> sorted_edge_uses(const TriangleMesh& mesh) {
  // Counting sort by the smaller vertex a (O(faces + vertices); a comparison sort of 3 #faces entries with
  // every key twice was most of the hydrostatics' time), then each bucket (a handful of edges) by b.
  const std::size_t nv = mesh.vertices.size();
  std::vector<std::size_t> start(nv + 1, 0);
  for (const auto& t : mesh.faces)
    for (int i = 0; i < 3; ++i) ++start[static_cast<std::size_t>(std::min(t[i], t[(i + 1) % 3])) + 1];
  for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  std::vector<EdgeUse> uses(3 * mesh.faces.size());
  std::vector<std::size_t> next(start.begin(), start.end() - 1);
  for (const auto& t : mesh.faces)
    for (int i = 0; i < 3; ++i) {
      const int a = t[i], b = t[(i + 1) % 3];
      const EdgeUse e = a < b ? EdgeUse{a, b, true} : EdgeUse{b, a, false};
      uses[next[static_cast<std::size_t>(e.a)]++] = e;
    }
  for (std::size_t v = 0; v < nv; ++v)
    std::sort(uses.begin() + static_cast<std::ptrdiff_t>(start[v]), uses.begin() + static_cast<std::ptrdiff_t>(start[v + 1]),
              [](const EdgeUse& x, const EdgeUse& y) { return x.b < y.b; });
  return uses;
}

std::array<Eigen::Vector3d, 2> bounding_box(const TriangleMesh& mesh) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = Eigen::Vector3d::Constant(-INFINITY);
  for (const auto& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return {lo, hi};
}

Eigen::Vector3d face_area_vector(const TriangleMesh& mesh, int f) {
  const auto& t = mesh.faces[f];
  const auto& a = mesh.vertices[t[0]];
  return (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a);
}

double signed_volume(const TriangleMesh& mesh) {
  if (mesh.vertices.empty()) return 0.0;
  const double ztop = bounding_box(mesh)[1].z();
  double v = 0.0;
  for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f) {
    const auto& t = mesh.faces[f];
    // (z - ztop) is linear on the face: its mean is its centroid value; n_z dA = area_vector.z / 2.
    const double zc = (mesh.vertices[t[0]].z() + mesh.vertices[t[1]].z() + mesh.vertices[t[2]].z()) / 3.0;
    v += (zc - ztop) * 0.5 * face_area_vector(mesh, f).z();
  }
  return v;
}

void flip_orientation(TriangleMesh& mesh) {
  for (auto& f : mesh.faces) std::swap(f[1], f[2]);
}

TriangleMesh rotate_about_z(const TriangleMesh& mesh, double psi) {
  TriangleMesh out = mesh;
  const double c = std::cos(psi), s = std::sin(psi);
  for (auto& v : out.vertices) v = Eigen::Vector3d(c * v.x() - s * v.y(), s * v.x() + c * v.y(), v.z());
  return out;
}

std::string mesh_hash(const TriangleMesh& mesh) {
  std::uint64_t h = 1469598103934665603ULL;
  auto mix = [&h](const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      h ^= p[i];
      h *= 1099511628211ULL;
    }
  };
  for (const auto& v : mesh.vertices) mix(v.data(), 3 * sizeof(double));
  for (const auto& f : mesh.faces) mix(f.data(), 3 * sizeof(int));
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace driftstrip
