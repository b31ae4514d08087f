// SPDX-License-Identifier: GPL-3.0-or-later
// Subcommands on hull meshes: check, hydrostatics, loft, wigley.
#include <fmt/core.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "apps/cli_common.h"
#include "apps/commands.h"
#include "geometry/atomic_file.h"
#include "geometry/hydrostatics.h"
#include "geometry/loft.h"
#include "geometry/mesh_check.h"
#include "geometry/mesh_io.h"
#include "geometry/wigley.h"

namespace driftstrip::app {
namespace {

struct CheckArgs {
  std::string mesh;
  FrameArgs frame;
  double draft = NAN, waterline_z = NAN;
  bool no_repair = false;
  bool json = false;
  std::string output;
};

nlohmann::json defects_json(const std::vector<MeshDefect>& defects) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& d : defects) {
    nlohmann::json pts = nlohmann::json::array();
    for (const auto& p : d.points) pts.push_back({p.x(), p.y(), p.z()});
    out.push_back({{"kind", d.kind}, {"count", d.count}, {"faces", d.faces}, {"centroids_m", pts}, {"message", d.message}});
  }
  return out;
}

nlohmann::json report_json(const MeshReport& r) {
  return {{"triangles", r.triangles},
          {"vertices", r.vertices},
          {"bounding_box_min_m", {r.bounding_box[0].x(), r.bounding_box[0].y(), r.bounding_box[0].z()}},
          {"bounding_box_max_m", {r.bounding_box[1].x(), r.bounding_box[1].y(), r.bounding_box[1].z()}},
          {"connected_components", r.connected_components},
          {"border_edges", r.border_edges},
          {"border_z_min_m", r.border_z_min_m},
          {"non_manifold_edges", r.non_manifold_edges},
          {"inconsistently_oriented_edges", r.inconsistent_edges},
          {"degenerate_faces", r.degenerate_faces},
          {"duplicate_faces", r.duplicate_faces},
          {"self_intersecting_face_pairs", r.self_intersections},
          {"enclosed_volume_m3", r.signed_volume_m3},
          {"normals_were_inverted", r.inverted},
          {"defects", defects_json(r.defects)},
          {"errors", r.errors},
          {"warnings", r.warnings}};
}

int run_check(const CheckArgs& a) {
  LoadedMesh lm = load_mesh(a.mesh, a.frame.frame());
  MeshCheckOptions opt;
  opt.repair_orientation = !a.no_repair;
  opt.accept = a.frame.accept_defects;
  if (!std::isnan(a.draft) || !std::isnan(a.waterline_z)) opt.waterline_z_m = waterline_from_args(a.draft, a.waterline_z);
  const MeshReport r = check_mesh(lm.mesh, opt);
  if (a.json) {
    auto j = report_json(r);
    j["file"] = a.mesh;
    j["conventions"] = "docs/conventions.md";
    std::cout << j.dump(2) << "\n";
  } else {
    const auto& bb = r.bounding_box;
    fmt::print("mesh            {}\n", a.mesh);
    fmt::print("triangles       {} ({} vertices after welding {} file vertices)\n", r.triangles, r.vertices, lm.raw_vertices);
    fmt::print("bounding box    x {:.4f} .. {:.4f}  y {:.4f} .. {:.4f}  z {:.4f} .. {:.4f} m\n", bb[0].x(), bb[1].x(), bb[0].y(),
               bb[1].y(), bb[0].z(), bb[1].z());
    fmt::print("components      {}\n", r.connected_components);
    fmt::print("border edges    {}{}\n", r.border_edges,
               r.border_edges ? fmt::format(" (lowest at z = {:.4f} m)", r.border_z_min_m) : std::string(" (closed)"));
    fmt::print("non-manifold    {} edges\n", r.non_manifold_edges);
    fmt::print("orientation     {}\n", r.inconsistent_edges ? fmt::format("inconsistent on {} edges", r.inconsistent_edges)
                                       : r.inverted         ? std::string("inward (flipped)")
                                                            : std::string("outward"));
    fmt::print("degenerate      {} faces\n", r.degenerate_faces);
    fmt::print("duplicates      {} faces\n", r.duplicate_faces);
    fmt::print("self-intersect  {}\n",
               r.self_intersections < 0 ? std::string("not tested") : std::to_string(r.self_intersections) + " face pairs");
    fmt::print("volume          {:.6g} m^3 enclosed\n", r.signed_volume_m3);
    for (const auto& w : r.warnings) fmt::print(stderr, "warning: {}\n", w);
    for (const auto& e : r.errors) fmt::print(stderr, "error: {}\n", e);
    fmt::print("{}\n", r.errors.empty() ? "usable as a hull" : "NOT usable as a hull");
  }
  if (!a.output.empty() && r.errors.empty())
    write_file_atomic(a.output, mesh_to_string(lm.mesh, mesh_format_from_path(a.output), a.mesh));
  return r.errors.empty() ? kExitOk : kExitDefect;
}

struct HydroArgs {
  std::string mesh;
  FrameArgs frame;
  double draft = NAN;
  double waterline_z = NAN;
  double rho = 1025.0;
  double lpp = NAN;
  bool json = false;
};

int run_hydrostatics(const HydroArgs& a) {
  const double zw = waterline_from_args(a.draft, a.waterline_z);
  if (!(a.rho > 0) || !std::isfinite(a.rho)) throw InputError("--rho must be a positive density in kg/m^3");
  const TriangleMesh mesh = load_hull(a.mesh, a.frame, zw);
  HydrostaticsOptions opt;
  opt.rho_kg_m3 = a.rho;
  if (!std::isnan(a.lpp)) {
    if (!(a.lpp > 0)) throw InputError("--lpp must be positive");
    opt.lpp_m = a.lpp;
  }
  const Hydrostatics h = compute_hydrostatics(mesh, zw, opt);
  warn_design_frame(a.mesh, mesh, h, opt.lpp_m.has_value());
  if (a.json) {
    nlohmann::json j = {
        {"file", a.mesh},
        {"conventions", "docs/conventions.md (mesh frame: x forward, y to port, z up; metres)"},
        {"waterline_z_m", h.waterline_z_m},
        {"draft_m", h.draft_m},
        {"draft_from", "the baseline z = 0 of the design frame"},
        {"lowest_point_z_m", h.keel_z_m},
        {"rho_kg_m3", h.rho_kg_m3},
        {"volume_m3", h.volume_m3},
        {"displacement_t", h.displacement_t},
        {"center_of_buoyancy_m", {h.center_of_buoyancy_m.x(), h.center_of_buoyancy_m.y(), h.center_of_buoyancy_m.z()}},
        {"kb_m", h.kb_m},
        {"waterplane_area_m2", h.waterplane_area_m2},
        {"center_of_flotation_m", {h.center_of_flotation_m.x(), h.center_of_flotation_m.y()}},
        {"bm_transverse_m", h.bm_transverse_m},
        {"bm_longitudinal_m", h.bm_longitudinal_m},
        {"km_transverse_m", h.km_transverse_m},
        {"km_longitudinal_m", h.km_longitudinal_m},
        {"block_coefficient", h.block_coefficient},
        {"midship_coefficient", h.midship_coefficient},
        {"waterplane_coefficient", h.waterplane_coefficient},
        {"prismatic_coefficient", h.prismatic_coefficient},
        {"reference_length_m", h.reference_length_m},
        {"waterline_length_m", h.waterline_length_m},
        {"waterline_breadth_m", h.waterline_breadth_m},
        {"wetted_surface_m2", h.wetted_surface_m2}};
    std::cout << j.dump(2) << "\n";
    return kExitOk;
  }
  // Six significant digits, so that a model-scale hull keeps its digits (0.826712 m^3, not 0.83).
  // A coordinate that is round-off of zero (the y of the centre of buoyancy of a symmetric hull, 1e-15 m) is 0.
  const double tiny = 1e-9 * h.waterline_length_m;
  auto g6 = [tiny](double v) { return fmt::format("{:.6g}", std::abs(v) < tiny ? 0.0 : v); };
  fmt::print("hydrostatics of {} (frame and units: docs/conventions.md)\n", a.mesh);
  fmt::print("  waterline z          {:>12} m    (draft above the baseline z = 0; lowest point z = {})\n", g6(zw), g6(h.keel_z_m));
  fmt::print("  volume               {:>12} m^3\n", g6(h.volume_m3));
  fmt::print("  displacement         {:>12} t    (rho = {} kg/m^3)\n", g6(h.displacement_t), h.rho_kg_m3);
  fmt::print("  centre of buoyancy   x {}  y {}  z {} m   (KB {} m)\n", g6(h.center_of_buoyancy_m.x()),
             g6(h.center_of_buoyancy_m.y()), g6(h.center_of_buoyancy_m.z()), g6(h.kb_m));
  fmt::print("  waterplane area      {:>12} m^2\n", g6(h.waterplane_area_m2));
  fmt::print("  centre of flotation  x {}  y {} m\n", g6(h.center_of_flotation_m.x()), g6(h.center_of_flotation_m.y()));
  fmt::print("  BM transverse        {:>12} m    KM {} m\n", g6(h.bm_transverse_m), g6(h.km_transverse_m));
  fmt::print("  BM longitudinal      {:>12} m    KM {} m\n", g6(h.bm_longitudinal_m), g6(h.km_longitudinal_m));
  fmt::print("  waterline length     {:>12} m    (x {} .. {})\n", g6(h.waterline_length_m), g6(h.waterline_x_min_m),
             g6(h.waterline_x_max_m));
  fmt::print("  waterline breadth    {:>12} m\n", g6(h.waterline_breadth_m));
  fmt::print("  wetted surface       {:>12} m^2\n", g6(h.wetted_surface_m2));
  fmt::print("  coefficients on L = {} m ({}):  Cb {:.4f}  Cm {:.4f}  Cw {:.4f}  Cp {:.4f}\n", g6(h.reference_length_m),
             opt.lpp_m ? "Lpp, midship at x = 0" : "waterline length", h.block_coefficient, h.midship_coefficient,
             h.waterplane_coefficient, h.prismatic_coefficient);
  return kExitOk;
}

struct LoftArgs {
  std::string sections;
  std::string output;
  int points = 48;
  double spacing = 1.0;
};

int run_loft(const LoftArgs& a) {
  const std::string ext = std::filesystem::path(a.sections).extension().string();
  SectionOffsets off = ext == ".csv" ? parse_offsets_csv(read_file(a.sections), a.sections) : read_mgf(a.sections);
  LoftOptions opt;
  opt.points_per_side = a.points;
  if (!(a.spacing > 0)) throw InputError("--spacing must be positive");
  opt.max_station_spacing_m = a.spacing;
  TriangleMesh mesh = loft(off, opt);
  MeshReport r = check_mesh(mesh);
  for (const auto& w : r.warnings) fmt::print(stderr, "warning: {}\n", w);
  for (const auto& e : r.errors) fmt::print(stderr, "error: lofted mesh: {}\n", e);
  if (!r.errors.empty()) return kExitDefect;
  write_file_atomic(a.output, mesh_to_string(mesh, mesh_format_from_path(a.output), off.name));
  fmt::print("lofted {} sections of {} into {} ({} triangles, {} vertices, closed: {})\n", off.sections.size(), a.sections,
             a.output, mesh.faces.size(), mesh.vertices.size(), r.border_edges == 0 ? "yes" : "no");
  return kExitOk;
}

struct WigleyArgs {
  int model = 3;
  bool classic = false;
  int stations = 121;
  int points = 41;
  std::string output;
};

int run_wigley(const WigleyArgs& a) {
  WigleyHull h = journee_wigley(a.model);
  if (a.classic) {
    h.alpha = 0;
    h.c = 0;
  }
  TriangleMesh mesh = wigley_mesh(h, a.stations, a.points);
  write_file_atomic(a.output, mesh_to_string(mesh, mesh_format_from_path(a.output), "wigley"));
  fmt::print("Wigley {} (L {} m, B {} m, T {} m, alpha {}, c {}) -> {} ({} triangles)\n",
             a.classic ? "classic" : std::to_string(a.model), h.length_m, h.beam_m, h.draft_m, h.alpha, h.c, a.output,
             mesh.faces.size());
  return kExitOk;
}

}  // namespace

void add_mesh_commands(CLI::App& app, int& exit_code) {
  auto check = std::make_shared<CheckArgs>();
  auto* c = app.add_subcommand("check", "load a hull mesh and report what would make it unusable");
  c->add_option("MESH", check->mesh, "mesh file (STL, OBJ, PLY, OFF, ... via assimp)")->required();
  check->frame.add_to(*c);
  c->add_flag("--no-repair", check->no_repair, "refuse inward normals instead of flipping them");
  c->add_option("--draft", check->draft, "draft (m) above the baseline: defects wholly above this waterline are warnings");
  c->add_option("--waterline-z", check->waterline_z, "waterline z (m), instead of --draft");
  c->add_flag("--json", check->json, "print the report as JSON");
  c->add_option("-o,--output", check->output, "write the welded (and repaired) mesh in the design frame (.stl .obj .ply .off)");
  c->callback([check, &exit_code] { exit_code = run_check(*check); });

  auto hydro = std::make_shared<HydroArgs>();
  auto* h = app.add_subcommand("hydrostatics", "volume, centres, waterplane, BM, KM and form coefficients at a draft");
  h->add_option("MESH", hydro->mesh, "mesh file")->required();
  hydro->frame.add_to(*h);
  h->add_option("--draft", hydro->draft, "draft (m) above the baseline z = 0 (= the waterline z)");
  h->add_option("--waterline-z", hydro->waterline_z, "waterline height z (m) in the mesh frame, instead of --draft");
  h->add_option("--rho", hydro->rho, "water density (kg/m^3)")->capture_default_str();
  h->add_option("--lpp", hydro->lpp, "length between perpendiculars (m) for Cb and Cw; midship section at x = 0");
  h->add_flag("--json", hydro->json, "print one JSON object");
  h->callback([hydro, &exit_code] { exit_code = run_hydrostatics(*hydro); });

  auto lo = std::make_shared<LoftArgs>();
  auto* l = app.add_subcommand("loft", "loft a closed hull mesh from section offsets (VERES .mgf or CSV x_m,y_m,z_m)");
  l->add_option("SECTIONS", lo->sections, "section offsets file")->required();
  l->add_option("-o,--output", lo->output, "mesh to write (.stl binary, .obj, .ply, .off)")->required();
  l->add_option("--points", lo->points, "points per half section after resampling")->capture_default_str();
  l->add_option("--spacing", lo->spacing, "largest distance between lofted stations (m)")->capture_default_str();
  l->callback([lo, &exit_code] { exit_code = run_loft(*lo); });

  auto wi = std::make_shared<WigleyArgs>();
  auto* w = app.add_subcommand("wigley", "write a Wigley hull mesh (Journee 1992 models 1-4, or the classic form)");
  w->add_option("--model", wi->model, "Journee's model number 1..4")->capture_default_str();
  w->add_flag("--classic", wi->classic, "the classic parabolic Wigley hull eta = (1 - xi^2)(1 - zeta^2)");
  w->add_option("--stations", wi->stations, "stations along the length")->capture_default_str();
  w->add_option("--points", wi->points, "points per half section")->capture_default_str();
  w->add_option("-o,--output", wi->output, "mesh to write")->required();
  w->callback([wi, &exit_code] { exit_code = run_wigley(*wi); });
}

}  // namespace driftstrip::app
