// SPDX-License-Identifier: GPL-3.0-or-later
// Subcommands on offset tables: offsets (cut a mesh at a drift angle), svg (draw tables).
#include <fmt/core.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include "apps/cli_common.h"
#include "apps/commands.h"
#include "apps/case_file.h"
#include "apps/pdstrip_input.h"
#include "apps/solve_setup.h"
#include "geometry/atomic_file.h"
#include "geometry/hydrostatics.h"
#include "geometry/mesh_check.h"
#include "geometry/mesh_io.h"
#include "geometry/slicing.h"
#include "geometry/svg.h"

namespace driftstrip::app {
namespace {

struct OffsetsArgs {
  std::string mesh;
  FrameArgs frame;
  double draft = NAN;
  double waterline_z = NAN;
  double drift = 0;
  int stations = 24;
  std::string spacing = "uniform";
  std::string output;
  std::string format = "native";
  bool table = false;
  int waterlines = 6;
  int points = 60;           ///< PDStrip: points per section
  std::string pdstrip_case;  ///< PDStrip: write pdstrip.inp from this case beside the geometry
};

int run_offsets(const OffsetsArgs& a) {
  if (a.format != "native" && a.format != "csv" && a.format != "pdstrip")
    throw InputError("--format must be native, csv or pdstrip, not '" + a.format + "'");
  if (a.spacing != "uniform" && a.spacing != "cosine") throw InputError("--spacing must be uniform or cosine");
  if (a.waterlines < 2 || a.waterlines > 50) throw InputError("--waterlines must be from 2 to 50");
  const double zw = waterline_from_args(a.draft, a.waterline_z);
  const TriangleMesh mesh = load_hull(a.mesh, a.frame, zw);
  const Hydrostatics hydro = compute_hydrostatics(mesh, zw);
  warn_design_frame(a.mesh, mesh, hydro, false);
  if (!a.pdstrip_case.empty() && (a.format != "pdstrip" || a.output.empty()))
    throw InputError("--pdstrip-case writes pdstrip.inp beside the geometry: give it with --format pdstrip -o FILE");
  SlicingOptions opt;
  opt.drift_deg = a.drift;
  opt.waterline_z_m = zw;
  opt.stations = a.stations;
  opt.spacing = a.spacing == "cosine" ? StationSpacing::Cosine : StationSpacing::Uniform;
  opt.source = a.mesh;
  const OffsetTable t = slice_hull(mesh, opt);
  for (const auto& n : t.notes) fmt::print(stderr, "note: {}\n", n);
  std::string text;
  int written = static_cast<int>(t.stations.size());
  if (a.format == "native") {
    text = offset_table_to_text(t);
  } else if (a.format == "csv") {
    text = offset_table_to_csv(t);
  } else {
    PdstripGeometryOptions po;
    po.points = a.points;
    const PdstripGeometry pd = offset_table_to_pdstrip(t, po);
    for (const auto& w : pd.warnings) fmt::print(stderr, "warning: {}\n", w);
    text = pd.text;
    written = pd.sections;
    fmt::print(stderr,
               "note: PDStrip geometry: {} sections (the {} stations and a tiny section at each end of the wetted length), {} points "
               "each; volume by PDStrip's trapezoidal rule {:.6g} m^3 against {:.6g} m^3 of the mesh; z from the waterline (zwl = 0)\n",
               pd.sections, t.stations.size(), a.points, pd.trapezoid_volume_m3, hydro.volume_m3);
    if (!a.pdstrip_case.empty()) {
      const SolveCase c = read_case(a.pdstrip_case);
      if (std::abs(c.draft_m - zw) > 1e-6 * zw)
        throw InputError(c.where("hull", "draft_m") + " = " + std::to_string(c.draft_m) + " m, but the cut is at " + std::to_string(zw) + " m");
      const MassProperties mh =
          case_mass_properties(c, hydro.volume_m3, hydro.center_of_buoyancy_m - Eigen::Vector3d(0, 0, zw));
      std::vector<std::string> notes;
      const std::filesystem::path geo(a.output);
      const std::string inp = pdstrip_input(c, t, mh, geo.filename().string(), pd.sections, &notes);
      const std::string inp_path = (geo.parent_path() / "pdstrip.inp").string();
      write_file_atomic(inp_path, inp);
      for (const auto& n : notes) fmt::print(stderr, "note: {}\n", n);
      fmt::print(stderr, "wrote {} (run pdstrip in that folder)\n", inp_path);
    }
  }
  if (a.table) std::cout << offset_table_to_half_breadth_table(t, a.waterlines);
  if (!a.output.empty()) {
    write_file_atomic(a.output, text);
    fmt::print(stderr, "wrote {} stations at drift {} deg to {} (volume by stations {:.6g} m^3)\n", written, a.drift, a.output,
               t.volume_m3());
  } else if (!a.table) {
    std::cout << text;
  }
  return kExitOk;
}

struct SvgArgs {
  std::vector<std::string> files;
  std::string output;
};

int run_svg(const SvgArgs& a) {
  std::vector<OffsetTable> tables;
  std::vector<std::string> labels;
  for (const auto& f : a.files) {
    tables.push_back(parse_offset_table(read_file(f), f));
    labels.push_back(fmt::format("beta = {:g} deg, T = {:g} m ({})", tables.back().drift_deg, tables.back().draft_m, f));
  }
  write_file_atomic(a.output, offsets_svg(tables, labels));
  fmt::print(stderr, "wrote {}\n", a.output);
  return kExitOk;
}

}  // namespace

void add_offset_commands(CLI::App& app, int& exit_code) {
  auto oa = std::make_shared<OffsetsArgs>();
  auto* o = app.add_subcommand("offsets", "cut a hull at a drift angle across its direction of travel: the New Offset Table");
  o->add_option("MESH", oa->mesh, "hull mesh")->required();
  oa->frame.add_to(*o);
  o->add_option("--draft", oa->draft, "draft (m) above the baseline z = 0 (the waterline z)");
  o->add_option("--waterline-z", oa->waterline_z, "waterline z (m) in the mesh frame, instead of --draft");
  o->add_option("--drift", oa->drift, "drift angle beta (deg), > 0: velocity to port of the bow")->capture_default_str();
  o->add_option("--stations", oa->stations, "number of stations over the wetted length")->capture_default_str();
  o->add_option("--spacing", oa->spacing, "uniform, or cosine (clustered at the ends)")->capture_default_str();
  o->add_option("-o,--output", oa->output, "file to write (default: standard output)");
  o->add_option("--format", oa->format, "native, csv or pdstrip")->capture_default_str();
  o->add_flag("--table", oa->table, "print the classic table of starboard/port half-breadths per waterline");
  o->add_option("--waterlines", oa->waterlines, "waterlines in --table, keel to draft")->capture_default_str();
  o->add_option("--points", oa->points, "pdstrip: points per section, evenly spaced (PDStrip takes at most 100)")->capture_default_str();
  o->add_option("--pdstrip-case", oa->pdstrip_case,
                "pdstrip: also write pdstrip.inp beside -o FILE from this case (mass, speeds, wave lengths)");
  o->callback([oa, &exit_code] { exit_code = run_offsets(*oa); });

  auto sa = std::make_shared<SvgArgs>();
  auto* s = app.add_subcommand("svg", "draw offset files: body plan overlay and plan view of the waterline");
  s->add_option("FILES", sa->files, "native offset files")->required();
  s->add_option("-o,--output", sa->output, "SVG file")->required();
  s->callback([sa, &exit_code] { exit_code = run_svg(*sa); });
}

}  // namespace driftstrip::app
