// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/mesh_io.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <filesystem>
#include <functional>

namespace driftstrip {

LoadedMesh load_mesh(const std::string& path, const MeshFrame& frame) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path + ": no such file");
  if (fs::is_directory(path, ec)) throw InputError(path + ": is a directory, expected a mesh file");
  if (fs::file_size(path, ec) == 0) throw InputError(path + ": the file is empty, expected a triangle mesh");

  Assimp::Importer importer;
  // Drop normals, colours and texture coordinates before anything else: STL carries one normal
  // per facet, which would keep the three corners of every facet apart. We weld ourselves.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                                          aiComponent_COLORS | aiComponent_TEXCOORDS | aiComponent_MATERIALS);
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_RemoveComponent | aiProcess_Triangulate | aiProcess_PreTransformVertices);
  if (!scene) throw InputError(path + ": cannot read a mesh: " + importer.GetErrorString());

  LoadedMesh out;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* am = scene->mMeshes[m];
    const int base = static_cast<int>(out.mesh.vertices.size());
    for (unsigned v = 0; v < am->mNumVertices; ++v) {
      const aiVector3D& p = am->mVertices[v];
      Eigen::Vector3d q(p.x, p.y, p.z);
      if (!q.allFinite())
        throw InputError(path + ": vertex " + std::to_string(v) + " of mesh " + std::to_string(m) +
                         " has a non-finite coordinate (NaN or infinity)");
      out.mesh.vertices.push_back(q);
    }
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      out.mesh.faces.push_back({base + int(face.mIndices[0]), base + int(face.mIndices[1]), base + int(face.mIndices[2])});
    }
  }
  if (out.mesh.faces.empty()) throw InputError(path + ": the file holds no triangles, expected a surface mesh of the hull");
  out.raw_vertices = static_cast<int>(out.mesh.vertices.size());
  // assimp reads single precision for most formats; weld after the frame so that exact
  // coincidence is kept (the transform is the same for every vertex).
  apply_frame(out.mesh, frame);
  out.dropped_faces = weld_vertices(out.mesh);
  if (out.mesh.faces.empty()) throw InputError(path + ": every triangle is degenerate (all corners coincide)");
  return out;
}

}  // namespace driftstrip
