// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/hydrostatics.h"

#include <cmath>
#include <sstream>
#include <utility>

namespace driftstrip {
namespace {

/// Part of a triangle below z = zw, as 0, 1 or 2 triangles (same orientation as the input).
int clip_below(const Eigen::Vector3d (&p)[3], double zw, Eigen::Vector3d (&out)[2][3]) {
  Eigen::Vector3d poly[4];
  int n = 0;
  for (int i = 0; i < 3; ++i) {
    const auto& a = p[i];
    const auto& b = p[(i + 1) % 3];
    const bool ain = a.z() <= zw, bin = b.z() <= zw;
    if (ain) poly[n++] = a;
    if (ain != bin) {
      const double t = (zw - a.z()) / (b.z() - a.z());
      Eigen::Vector3d q = a + t * (b - a);
      q.z() = zw;  // exactly on the plane, so the waterplane integrand vanishes there
      poly[n++] = q;
    }
  }
  if (n < 3) return 0;
  for (int k = 0; k + 2 < n; ++k) {
    out[k][0] = poly[0];
    out[k][1] = poly[k + 1];
    out[k][2] = poly[k + 2];
  }
  return n - 2;
}

/// Accumulated surface integrals over the wetted faces. With n the outward normal:
///   V      = int (z - zw) n_z dS         (F = (0, 0, z - zw), div F = 1, F = 0 on the waterplane)
///   V x_B  = int x (z - zw) n_z dS,  V y_B = int y (z - zw) n_z dS
///   V z_B  = int (z^2 - zw^2)/2 n_z dS
///   Awp    = -int n_z dS, and Awp x_F = -int x n_z dS, ... (int over the closed surface of any
///            z-independent field times n_z is zero, and the waterplane has n_z = +1)
struct Moments {
  double V = 0, Vx = 0, Vy = 0, Vz = 0;
  double A = 0, Ax = 0, Ay = 0, Axx = 0, Ayy = 0, Axy = 0;
  double S = 0;
};

void add_triangle(const Eigen::Vector3d (&t)[3], double zw, Moments& m) {
  const Eigen::Vector3d av = (t[1] - t[0]).cross(t[2] - t[0]);
  const double area = 0.5 * av.norm();
  const double nz_dA = 0.5 * av.z();
  m.S += area;
  // Edge-midpoint rule: exact for polynomials of degree 2 on a triangle.
  const Eigen::Vector3d q[3] = {0.5 * (t[0] + t[1]), 0.5 * (t[1] + t[2]), 0.5 * (t[2] + t[0])};
  for (const auto& p : q) {
    const double w = nz_dA / 3.0;
    const double h = p.z() - zw;
    m.V += w * h;
    m.Vx += w * p.x() * h;
    m.Vy += w * p.y() * h;
    m.Vz += w * 0.5 * (p.z() * p.z() - zw * zw);
    m.A -= w;
    m.Ax -= w * p.x();
    m.Ay -= w * p.y();
    m.Axx -= w * p.x() * p.x();
    m.Ayy -= w * p.y() * p.y();
    m.Axy -= w * p.x() * p.y();
  }
}

std::string fmt3(const Eigen::Vector3d& p) {
  std::ostringstream s;
  s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

}  // namespace

Hydrostatics compute_hydrostatics(const TriangleMesh& mesh, double zw, const HydrostaticsOptions& opt) {
  if (mesh.faces.empty()) throw InputError("the mesh has no faces");
  if (!std::isfinite(zw)) throw InputError("the waterline height is not a finite number");
  const auto bb = bounding_box(mesh);
  if (zw <= bb[0].z())
    throw InputError("the waterline z = " + std::to_string(zw) +
                     " m is at or below the keel (lowest point z = " + std::to_string(bb[0].z()) + " m): give a positive draft");
  if (zw <= 0)
    throw InputError("the waterline z = " + std::to_string(zw) +
                     " m is at or below the baseline z = 0: the draft is measured from the baseline of the design frame "
                     "(docs/conventions.md); put the keel on z = 0 with --keel-to-zero, or move the mesh with --translate 0,0,DZ");
  if (zw >= bb[1].z())
    throw InputError("the waterline z = " + std::to_string(zw) + " m is at or above the top of the hull (z = " +
                     std::to_string(bb[1].z()) + " m): the draft is above the deck");
  // An opening below the waterline lets water in: the volume integral would be meaningless.
  // A border edge is an edge used by one face only.
  const std::vector<EdgeUse> uses = sorted_edge_uses(mesh);
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i + 1;
    while (j < uses.size() && uses[j].a == uses[i].a && uses[j].b == uses[i].b) ++j;
    const Eigen::Vector3d &pa = mesh.vertices[uses[i].a], &pb = mesh.vertices[uses[i].b];
    if (j - i == 1 && std::min(pa.z(), pb.z()) < zw) {
      throw InputError("the hull has an opening below the waterline: border edge from " + fmt3(pa) + " to " + fmt3(pb) +
                       "; close the hole (run 'driftstrip check' for the list of border edges)");
    }
    i = j;
  }

  Moments m;
  double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
  for (const auto& f : mesh.faces) {
    const Eigen::Vector3d p[3] = {mesh.vertices[f[0]], mesh.vertices[f[1]], mesh.vertices[f[2]]};
    Eigen::Vector3d tri[2][3];
    const int n = clip_below(p, zw, tri);
    for (int k = 0; k < n; ++k) {
      add_triangle(tri[k], zw, m);
      for (const auto& q : tri[k])
        if (q.z() == zw) {
          xmin = std::min(xmin, q.x());
          xmax = std::max(xmax, q.x());
          ymin = std::min(ymin, q.y());
          ymax = std::max(ymax, q.y());
        }
    }
  }
  if (m.V <= 0)
    throw InputError("the underwater volume is not positive (" + std::to_string(m.V) +
                     " m^3): the faces are oriented inward; run 'driftstrip check --repair' or flip the normals");

  Hydrostatics h;
  h.waterline_z_m = zw;
  h.draft_m = zw;  // above the baseline z = 0, not above the lowest point (a dome is not draft)
  h.keel_z_m = bb[0].z();
  for (const auto& v : mesh.vertices)
    if (v.z() == bb[0].z()) {
      h.lowest_point_m = v;
      break;
    }
  h.rho_kg_m3 = opt.rho_kg_m3;
  h.volume_m3 = m.V;
  h.displacement_t = opt.rho_kg_m3 * m.V / 1000.0;
  h.center_of_buoyancy_m = Eigen::Vector3d(m.Vx / m.V, m.Vy / m.V, m.Vz / m.V);
  h.waterplane_area_m2 = m.A;
  h.center_of_flotation_m = Eigen::Vector2d(m.Ax / m.A, m.Ay / m.A);
  const double xf = h.center_of_flotation_m.x(), yf = h.center_of_flotation_m.y();
  h.waterplane_ixx_m4 = m.Ayy - m.A * yf * yf;
  h.waterplane_iyy_m4 = m.Axx - m.A * xf * xf;
  h.waterplane_ixy_m4 = m.Axy - m.A * xf * yf;
  h.bm_transverse_m = h.waterplane_ixx_m4 / m.V;
  h.bm_longitudinal_m = h.waterplane_iyy_m4 / m.V;
  h.kb_m = h.center_of_buoyancy_m.z();
  h.km_transverse_m = h.kb_m + h.bm_transverse_m;
  h.km_longitudinal_m = h.kb_m + h.bm_longitudinal_m;
  h.waterline_x_min_m = xmin;
  h.waterline_x_max_m = xmax;
  h.waterline_length_m = xmax - xmin;
  h.waterline_breadth_m = ymax - ymin;
  h.wetted_surface_m2 = m.S;
  h.reference_length_m = opt.lpp_m ? *opt.lpp_m : h.waterline_length_m;
  h.midship_x_m = opt.lpp_m ? 0.0 : 0.5 * (xmin + xmax);
  h.midship_area_m2 = section_area(mesh, h.midship_x_m, zw);
  const double L = h.reference_length_m, B = h.waterline_breadth_m, T = h.draft_m;
  h.block_coefficient = m.V / (L * B * T);
  h.midship_coefficient = h.midship_area_m2 / (B * T);
  h.waterplane_coefficient = m.A / (L * B);
  h.prismatic_coefficient = h.midship_coefficient > 0 ? h.block_coefficient / h.midship_coefficient : 0.0;
  return h;
}

double section_area(const TriangleMesh& mesh, double x0, double zw) {
  // Green's theorem in the (y, z) plane: area = -oint (z - zw) dy over the counter-clockwise
  // boundary seen from +x; the waterline part has z = zw and contributes nothing. The cut of an
  // outward-oriented face runs along e_x x n, which is counter-clockwise seen from +x.
  double area = 0.0;
  for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f) {
    const auto& t = mesh.faces[f];
    Eigen::Vector3d pts[2];
    int n = 0;
    for (int i = 0; i < 3 && n < 2; ++i) {
      const auto& a = mesh.vertices[t[i]];
      const auto& b = mesh.vertices[t[(i + 1) % 3]];
      const double da = a.x() - x0, db = b.x() - x0;
      if ((da < 0) != (db < 0)) {
        const double s = da / (da - db);
        pts[n++] = a + s * (b - a);
      }
    }
    if (n < 2) continue;
    const Eigen::Vector3d nrm = face_area_vector(mesh, f);
    Eigen::Vector3d d = pts[1] - pts[0];
    if (Eigen::Vector3d::UnitX().cross(nrm).dot(d) < 0) std::swap(pts[0], pts[1]);
    // Clip the oriented segment to z <= zw.
    Eigen::Vector3d a = pts[0], b = pts[1];
    if (a.z() > zw && b.z() > zw) continue;
    if (a.z() > zw) a = b + (zw - b.z()) / (a.z() - b.z()) * (a - b);
    if (b.z() > zw) b = a + (zw - a.z()) / (b.z() - a.z()) * (b - a);
    const double zm = 0.5 * (a.z() + b.z()) - zw;
    area -= zm * (b.y() - a.y());
  }
  return area;
}

}  // namespace driftstrip
