// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/design_frame.h"

#include <cmath>
#include <cstdio>

namespace driftstrip {
namespace {
std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}
}  // namespace

std::vector<std::string> design_frame_warnings(const TriangleMesh& mesh, const Hydrostatics& h, bool lpp_given,
                                               const DesignFrameLimits& lim) {
  std::vector<std::string> out;
  const auto bb = bounding_box(mesh);
  const Eigen::Vector3d ext = bb[1] - bb[0];
  const double height = ext.z();
  const Eigen::Vector3d& p = h.lowest_point_m;
  if (-h.keel_z_m > lim.keel_offset_fraction * height)
    out.push_back("the hull reaches " + num(-h.keel_z_m) + " m below the baseline z = 0 (lowest point at x = " + num(p.x()) +
                  ", y = " + num(p.y()) + " m): draft, KG and KB are measured from z = 0 (docs/conventions.md), so a dome, "
                  "bulb or skeg below the baseline is volume, not draft; if that point is the keel, put it on z = 0 with "
                  "--keel-to-zero");
  else if (h.keel_z_m > lim.keel_offset_fraction * height)
    out.push_back("the hull's lowest point is " + num(h.keel_z_m) + " m above the baseline z = 0 (at x = " + num(p.x()) +
                  " m): draft, KG and KB are measured from z = 0 (docs/conventions.md); if the keel is the baseline, use "
                  "--keel-to-zero");

  // Midship at x = 0: the form coefficients and the LCB need it.
  const double xmid = 0.5 * (h.waterline_x_min_m + h.waterline_x_max_m);
  const std::string translate = "--translate " + num(-xmid) + ",0,0";
  const double L = h.reference_length_m;
  struct Coefficient {
    const char* name;
    double value;
  };
  std::string bad;
  for (const Coefficient& c : {Coefficient{"Cb", h.block_coefficient}, Coefficient{"Cm", h.midship_coefficient},
                               Coefficient{"Cw", h.waterplane_coefficient}, Coefficient{"Cp", h.prismatic_coefficient}})
    if (!(c.value > 0 && c.value <= 1.0 + 1e-9)) bad += (bad.empty() ? "" : ", ") + std::string(c.name) + " " + num(c.value);
  // The drift rotation and the pitch and yaw moments are about x = 0, so it must be near midship.
  const bool midship_off = std::abs(xmid) > lim.lcb_fraction * h.waterline_length_m;
  if (!bad.empty())
    out.push_back("form coefficients outside (0, 1]: " + bad +
                  (midship_off || (lpp_given && std::abs(xmid) > 0.1 * L)
                       ? "; the waterline runs from x = " + num(h.waterline_x_min_m) + " to " + num(h.waterline_x_max_m) +
                             " m, so x = 0 is not midship (origin at the aft perpendicular?): " + translate
                       : "; check --lpp and the draft"));
  else if (midship_off)
    out.push_back("the waterline runs from x = " + num(h.waterline_x_min_m) + " to " + num(h.waterline_x_max_m) +
                  " m: x = 0, about which the hull is turned by the drift angle and the moments are taken, is not "
                  "midship (origin at the aft perpendicular?): " + translate);
  if (L > 0 && std::abs(h.center_of_buoyancy_m.x() - h.midship_x_m) > lim.lcb_fraction * L)
    out.push_back("the LCB x = " + num(h.center_of_buoyancy_m.x()) + " m lies " +
                  num(100 * std::abs(h.center_of_buoyancy_m.x() - h.midship_x_m) / L) +
                  " % of L from midship: is the origin at midship? " + translate);
  if (ext.y() > lim.flat_ratio * ext.z())
    out.push_back("the hull is " + num(ext.x()) + " m long (x), " + num(ext.y()) + " m wide (y) and " + num(ext.z()) +
                  " m high (z): it lies on its side; if the file has y up, give --up y");
  if (h.waterline_length_m < lim.model_length_m && h.rho_kg_m3 > 1010)
    out.push_back("the waterline is " + num(h.waterline_length_m) + " m long, a model, with sea-water density rho = " +
                  num(h.rho_kg_m3) + " kg/m^3: towing tanks use fresh water (--rho 1000, or [environment] rho_kg_m3)");
  return out;
}

}  // namespace driftstrip
