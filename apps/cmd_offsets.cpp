// SPDX-License-Identifier: GPL-3.0-or-later
// Subcommands on offset tables: offsets (cut a mesh at a drift angle), svg (draw tables).
#include <fmt/core.h>

#include <iostream>
#include <memory>

#include "apps/cli_common.h"
#include "apps/commands.h"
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
};

int run_offsets(const OffsetsArgs& a) {
  if (a.format != "native" && a.format != "csv" && a.format != "pdstrip")
    throw InputError("--format must be native, csv or pdstrip, not '" + a.format + "'");
  if (a.spacing != "uniform" && a.spacing != "cosine") throw InputError("--spacing must be uniform or cosine");
  if (a.waterlines < 2 || a.waterlines > 50) throw InputError("--waterlines must be from 2 to 50");
  const double zw = waterline_from_args(a.draft, a.waterline_z);
  const TriangleMesh mesh = load_hull(a.mesh, a.frame, zw);
  warn_design_frame(a.mesh, mesh, compute_hydrostatics(mesh, zw), false);
  SlicingOptions opt;
  opt.drift_deg = a.drift;
  opt.waterline_z_m = zw;
  opt.stations = a.stations;
  opt.spacing = a.spacing == "cosine" ? StationSpacing::Cosine : StationSpacing::Uniform;
  opt.source = a.mesh;
  const OffsetTable t = slice_hull(mesh, opt);
  for (const auto& n : t.notes) fmt::print(stderr, "note: {}\n", n);
  std::string text;
  std::vector<std::string> warnings;
  if (a.format == "native")
    text = offset_table_to_text(t);
  else if (a.format == "csv")
    text = offset_table_to_csv(t);
  else
    text = offset_table_to_pdstrip(t, &warnings);
  for (const auto& w : warnings) fmt::print(stderr, "warning: {}\n", w);
  if (a.format == "pdstrip") fmt::print(stderr, "note: z is measured from the waterline: set zwl = 0 in pdstrip.inp\n");
  if (a.table) std::cout << offset_table_to_half_breadth_table(t, a.waterlines);
  if (!a.output.empty()) {
    write_file_atomic(a.output, text);
    fmt::print(stderr, "wrote {} stations at drift {} deg to {} (volume by stations {:.6g} m^3)\n", t.stations.size(), a.drift,
               a.output, t.volume_m3());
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
  o->callback([oa, &exit_code] { exit_code = run_offsets(*oa); });

  auto sa = std::make_shared<SvgArgs>();
  auto* s = app.add_subcommand("svg", "draw offset files: body plan overlay and plan view of the waterline");
  s->add_option("FILES", sa->files, "native offset files")->required();
  s->add_option("-o,--output", sa->output, "SVG file")->required();
  s->callback([sa, &exit_code] { exit_code = run_svg(*sa); });
}

}  // namespace driftstrip::app
