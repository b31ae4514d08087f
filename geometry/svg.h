// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file svg.h
/// SVG drawings: body plans and plan views of offset tables, and line plots (RAOs, forces).
/// Plain text output, no dependencies; every drawing names docs/conventions.md.
#include <string>
#include <vector>

#include "geometry/offset_table.h"

namespace driftstrip {

/// One curve of a line plot.
struct PlotSeries {
  std::string label;
  std::vector<double> x, y;
};

/// A line plot with axes, ticks, grid and legend.
struct LinePlot {
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;
  std::string footnote = "conventions: docs/conventions.md";
};

/// @param[in] plot curves and labels @return the SVG document
std::string line_plot_svg(const LinePlot& plot);

/// Body plan (sections in the y-z plane, drawn whole, waterline and centreline marked, metres on
/// the axes) of one or more offset tables overlaid, one colour per table with a legend, above a
/// plan view of each table's waterline in the travel frame with its station lines.
/// @param[in] tables at least one table
/// @param[in] labels legend entry per table (e.g. "beta = 5 deg")
std::string offsets_svg(const std::vector<OffsetTable>& tables, const std::vector<std::string>& labels);

/// Escape &, <, > and quotes for SVG text.
std::string svg_escape(const std::string& s);

}  // namespace driftstrip
