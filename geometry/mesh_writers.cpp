// SPDX-License-Identifier: GPL-3.0-or-later
// Writers for the mesh formats driftstrip produces; no assimp needed for these.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "geometry/mesh_writers.h"

namespace driftstrip {

MeshFormat mesh_format_from_path(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".stl") return MeshFormat::StlBinary;
  if (ext == ".obj") return MeshFormat::Obj;
  if (ext == ".ply") return MeshFormat::Ply;
  if (ext == ".off") return MeshFormat::Off;
  throw InputError(path + ": unknown mesh file ending '" + ext + "': expected .stl, .obj, .ply or .off");
}

namespace {
void put_float(std::string& s, float f) {
  char b[4];
  std::memcpy(b, &f, 4);
  s.append(b, 4);
}
}  // namespace

std::string mesh_to_string(const TriangleMesh& mesh, MeshFormat format, const std::string& name) {
  std::ostringstream o;
  o << std::setprecision(17);
  const auto& V = mesh.vertices;
  switch (format) {
    case MeshFormat::StlBinary: {
      std::string s(80, ' ');
      const std::string head = "binary STL written by driftstrip: " + name;
      s.replace(0, std::min<std::size_t>(head.size(), 80), head.substr(0, 80));
      const std::uint32_t n = static_cast<std::uint32_t>(mesh.faces.size());
      s.append(reinterpret_cast<const char*>(&n), 4);
      for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f) {
        Eigen::Vector3d nrm = face_area_vector(mesh, f);
        if (nrm.norm() > 0) nrm.normalize();
        for (int i = 0; i < 3; ++i) put_float(s, static_cast<float>(nrm[i]));
        for (int c = 0; c < 3; ++c)
          for (int i = 0; i < 3; ++i) put_float(s, static_cast<float>(V[mesh.faces[f][c]][i]));
        s.append(2, '\0');
      }
      return s;
    }
    case MeshFormat::StlAscii: {
      o << "solid " << name << "\n";
      for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f) {
        Eigen::Vector3d nrm = face_area_vector(mesh, f);
        if (nrm.norm() > 0) nrm.normalize();
        o << "facet normal " << nrm.x() << " " << nrm.y() << " " << nrm.z() << "\n outer loop\n";
        for (int c = 0; c < 3; ++c) {
          const auto& p = V[mesh.faces[f][c]];
          o << "  vertex " << p.x() << " " << p.y() << " " << p.z() << "\n";
        }
        o << " endloop\nendfacet\n";
      }
      o << "endsolid " << name << "\n";
      return o.str();
    }
    case MeshFormat::Obj:
      o << "# " << name << " (driftstrip); metres, x forward from midship, y to port, z up from the baseline\n";
      for (const auto& p : V) o << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
      for (const auto& t : mesh.faces) o << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
      return o.str();
    case MeshFormat::Ply:
      o << "ply\nformat ascii 1.0\ncomment " << name << " (driftstrip)\nelement vertex " << V.size()
        << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << mesh.faces.size()
        << "\nproperty list uchar int vertex_indices\nend_header\n";
      for (const auto& p : V) o << p.x() << " " << p.y() << " " << p.z() << "\n";
      for (const auto& t : mesh.faces) o << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
      return o.str();
    case MeshFormat::Off:
      o << "OFF\n" << V.size() << " " << mesh.faces.size() << " 0\n";
      for (const auto& p : V) o << p.x() << " " << p.y() << " " << p.z() << "\n";
      for (const auto& t : mesh.faces) o << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
      return o.str();
  }
  return {};
}

}  // namespace driftstrip
