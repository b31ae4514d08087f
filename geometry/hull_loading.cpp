// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/hull_loading.h"

#include "geometry/mesh_check.h"
#include "geometry/mesh_io.h"

namespace driftstrip {

TriangleMesh load_checked_hull(const std::string& path, const MeshFrame& frame, const std::vector<std::string>& accept,
                               std::optional<double> waterline_z, std::vector<std::string>* warnings) {
  LoadedMesh lm = load_mesh(path, frame);
  MeshCheckOptions copt;
  copt.waterline_z_m = waterline_z;
  copt.accept = accept;
  const MeshReport r = check_mesh(lm.mesh, copt);
  if (warnings) warnings->insert(warnings->end(), r.warnings.begin(), r.warnings.end());
  if (!r.errors.empty()) {
    std::string all;
    for (const auto& e : r.errors) all += (all.empty() ? "" : "; ") + e;
    throw UnusableInputError(path + ": " + all + " (run 'driftstrip check " + path + "' for the full report)");
  }
  return std::move(lm.mesh);
}

}  // namespace driftstrip
