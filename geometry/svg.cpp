// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace driftstrip {
namespace {

const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf"};

std::string f2(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

/// "Nice" tick step for a range (1, 2, 5 times a power of ten), about n ticks.
double nice_step(double range, int n) {
  if (!(range > 0)) return 1;
  const double raw = range / n;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

std::string tick_label(double v, double step) {
  char b[32];
  const int dec = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  std::snprintf(b, sizeof b, "%.*f", dec, std::abs(v) < 1e-12 * step ? 0.0 : v);
  return b;
}

/// A rectangular panel mapping data (x, y) to pixels, with axes drawn by `axes`.
struct Panel {
  double px, py, pw, ph;  // pixel box
  double x0, x1, y0, y1;  // data box
  bool equal = false;     // equal scales in x and y
  void fit_equal() {
    const double sx = pw / (x1 - x0), sy = ph / (y1 - y0);
    const double s = std::min(sx, sy);
    const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
    x0 = cx - 0.5 * pw / s;
    x1 = cx + 0.5 * pw / s;
    y0 = cy - 0.5 * ph / s;
    y1 = cy + 0.5 * ph / s;
  }
  double X(double x) const { return px + (x - x0) / (x1 - x0) * pw; }
  double Y(double y) const { return py + ph - (y - y0) / (y1 - y0) * ph; }
  void axes(std::ostringstream& o, const std::string& xl, const std::string& yl) const {
    o << "<rect x='" << f2(px) << "' y='" << f2(py) << "' width='" << f2(pw) << "' height='" << f2(ph)
      << "' fill='none' stroke='#444' stroke-width='1'/>\n";
    const double sx = nice_step(x1 - x0, 8), sy = nice_step(y1 - y0, 6);
    for (double t = std::ceil(x0 / sx) * sx; t <= x1 + 1e-9 * sx; t += sx) {
      o << "<line x1='" << f2(X(t)) << "' y1='" << f2(py) << "' x2='" << f2(X(t)) << "' y2='" << f2(py + ph)
        << "' stroke='#ddd' stroke-width='0.5'/>\n";
      o << "<text x='" << f2(X(t)) << "' y='" << f2(py + ph + 14) << "' font-size='11' text-anchor='middle'>" << tick_label(t, sx)
        << "</text>\n";
    }
    for (double t = std::ceil(y0 / sy) * sy; t <= y1 + 1e-9 * sy; t += sy) {
      o << "<line x1='" << f2(px) << "' y1='" << f2(Y(t)) << "' x2='" << f2(px + pw) << "' y2='" << f2(Y(t))
        << "' stroke='#ddd' stroke-width='0.5'/>\n";
      o << "<text x='" << f2(px - 5) << "' y='" << f2(Y(t) + 4) << "' font-size='11' text-anchor='end'>" << tick_label(t, sy)
        << "</text>\n";
    }
    o << "<text x='" << f2(px + pw / 2) << "' y='" << f2(py + ph + 32) << "' font-size='12' text-anchor='middle'>"
      << svg_escape(xl) << "</text>\n";
    o << "<text transform='translate(" << f2(px - 42) << "," << f2(py + ph / 2)
      << ") rotate(-90)' font-size='12' text-anchor='middle'>" << svg_escape(yl) << "</text>\n";
  }
};

void legend(std::ostringstream& o, double x, double y, const std::vector<std::string>& labels) {
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const double yy = y + 16 * i;
    o << "<line x1='" << f2(x) << "' y1='" << f2(yy) << "' x2='" << f2(x + 24) << "' y2='" << f2(yy) << "' stroke='"
      << kColours[i % 8] << "' stroke-width='2'/>\n";
    o << "<text x='" << f2(x + 30) << "' y='" << f2(yy + 4) << "' font-size='11'>" << svg_escape(labels[i]) << "</text>\n";
  }
}

}  // namespace

std::string svg_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '\'':
        o += "&apos;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

std::string line_plot_svg(const LinePlot& plot) {
  const double W = 720, H = 440;
  Panel p{70, 40, 460, 330, INFINITY, -INFINITY, INFINITY, -INFINITY};
  for (const auto& s : plot.series)
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      p.x0 = std::min(p.x0, s.x[i]);
      p.x1 = std::max(p.x1, s.x[i]);
      p.y0 = std::min(p.y0, s.y[i]);
      p.y1 = std::max(p.y1, s.y[i]);
    }
  if (!std::isfinite(p.x0)) p.x0 = 0, p.x1 = 1, p.y0 = 0, p.y1 = 1;
  if (p.y0 > 0) p.y0 = 0;  // amplitudes from zero
  if (p.y1 - p.y0 < 1e-12) p.y1 = p.y0 + 1;
  if (p.x1 - p.x0 < 1e-12) p.x1 = p.x0 + 1;
  p.y1 += 0.05 * (p.y1 - p.y0);
  std::ostringstream o;
  o << "<?xml version='1.0' encoding='UTF-8'?>\n<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H
    << "' viewBox='0 0 " << W << " " << H << "' font-family='sans-serif'>\n<rect width='100%' height='100%' fill='white'/>\n";
  o << "<text x='" << W / 2 << "' y='22' font-size='14' text-anchor='middle'>" << svg_escape(plot.title) << "</text>\n";
  p.axes(o, plot.x_label, plot.y_label);
  for (std::size_t k = 0; k < plot.series.size(); ++k) {
    const auto& s = plot.series[k];
    o << "<polyline fill='none' stroke='" << kColours[k % 8] << "' stroke-width='1.8' points='";
    for (std::size_t i = 0; i < s.x.size(); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) o << f2(p.X(s.x[i])) << "," << f2(p.Y(s.y[i])) << " ";
    o << "'/>\n";
  }
  std::vector<std::string> labels;
  for (const auto& s : plot.series) labels.push_back(s.label);
  legend(o, 545, 60, labels);
  o << "<text x='" << W - 8 << "' y='" << H - 8 << "' font-size='10' text-anchor='end' fill='#666'>" << svg_escape(plot.footnote)
    << "</text>\n";
  o << "</svg>\n";
  return o.str();
}

std::string offsets_svg(const std::vector<OffsetTable>& tables, const std::vector<std::string>& labels) {
  const double W = 900, H = 860;
  Panel body{80, 50, 740, 380, INFINITY, -INFINITY, INFINITY, 0.0};
  Panel plan{80, 520, 740, 260, INFINITY, -INFINITY, INFINITY, -INFINITY};
  for (const auto& t : tables)
    for (const auto& s : t.stations) {
      plan.x0 = std::min(plan.x0, s.x_m - 0.5 * s.dx_m);
      plan.x1 = std::max(plan.x1, s.x_m + 0.5 * s.dx_m);
      for (const auto& p : s.pieces)
        for (const auto& q : p.points) {
          body.x0 = std::min(body.x0, q.x());
          body.x1 = std::max(body.x1, q.x());
          body.y0 = std::min(body.y0, q.y());
          plan.y0 = std::min(plan.y0, q.x());
          plan.y1 = std::max(plan.y1, q.x());
        }
    }
  if (!std::isfinite(body.x0)) body.x0 = -1, body.x1 = 1, body.y0 = -1, plan.x0 = -1, plan.x1 = 1, plan.y0 = -1, plan.y1 = 1;
  const double m = 0.08 * (body.x1 - body.x0);
  body.x0 -= m, body.x1 += m, body.y0 -= m, body.y1 += m;
  body.fit_equal();
  const double mp = 0.1 * (plan.y1 - plan.y0);
  plan.y0 -= mp, plan.y1 += mp;
  std::ostringstream o;
  o << "<?xml version='1.0' encoding='UTF-8'?>\n<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H
    << "' viewBox='0 0 " << W << " " << H << "' font-family='sans-serif'>\n<rect width='100%' height='100%' fill='white'/>\n";
  o << "<text x='" << W / 2
    << "' y='24' font-size='15' text-anchor='middle'>Body plan across the direction of travel (looking forward)"
    << "</text>\n";
  body.axes(o, "y (m), to port  \u2192", "z (m), from the waterline");
  // waterline and track centreline
  o << "<line x1='" << f2(body.X(body.x0)) << "' y1='" << f2(body.Y(0)) << "' x2='" << f2(body.X(body.x1)) << "' y2='"
    << f2(body.Y(0)) << "' stroke='#0077cc' stroke-width='1.2'/>\n";
  o << "<text x='" << f2(body.X(body.x1) - 4) << "' y='" << f2(body.Y(0) - 4)
    << "' font-size='11' text-anchor='end' fill='#0077cc'>WL</text>\n";
  o << "<line x1='" << f2(body.X(0)) << "' y1='" << f2(body.Y(body.y0)) << "' x2='" << f2(body.X(0)) << "' y2='"
    << f2(body.Y(body.y1)) << "' stroke='#888' stroke-width='1' stroke-dasharray='6,4'/>\n";
  o << "<text x='" << f2(body.X(0) + 4) << "' y='" << f2(body.Y(body.y1) + 12)
    << "' font-size='11' fill='#888'>CL of track</text>\n";
  for (std::size_t k = 0; k < tables.size(); ++k) {
    for (const auto& s : tables[k].stations) {
      // forward stations solid, aft stations dashed, as a body plan separates fore and aft body
      const bool fwd = s.x_m >= 0;
      for (const auto& p : s.pieces) {
        o << "<polyline fill='none' stroke='" << kColours[k % 8] << "' stroke-width='1' "
          << (fwd ? "" : "stroke-dasharray='4,2' ") << "points='";
        for (const auto& q : p.points) o << f2(body.X(q.x())) << "," << f2(body.Y(q.y())) << " ";
        if (p.submerged && !p.points.empty()) o << f2(body.X(p.points[0].x())) << "," << f2(body.Y(p.points[0].y()));
        o << "'/>\n";
      }
    }
  }
  std::vector<std::string> leg = labels;
  legend(o, 95, 70, leg);
  o << "<text x='95' y='" << f2(70 + 16 * leg.size() + 6)
    << "' font-size='10' fill='#555'>solid: forward of midship, dashed: aft</text>\n";

  o << "<text x='" << W / 2
    << "' y='500' font-size='15' text-anchor='middle'>Plan view in the travel frame: waterline and stations</text>\n";
  plan.axes(o, "x (m) along the track, forward \u2192", "y (m), to port");
  for (std::size_t k = 0; k < tables.size(); ++k) {
    std::ostringstream stbd, port;
    for (const auto& s : tables[k].stations) {
      const auto hb = half_breadths(s, 0.0);
      if (std::isnan(hb[0])) continue;
      stbd << f2(plan.X(s.x_m)) << "," << f2(plan.Y(-hb[0])) << " ";
      port << f2(plan.X(s.x_m)) << "," << f2(plan.Y(hb[1])) << " ";
      o << "<line x1='" << f2(plan.X(s.x_m)) << "' y1='" << f2(plan.Y(-hb[0])) << "' x2='" << f2(plan.X(s.x_m)) << "' y2='"
        << f2(plan.Y(hb[1])) << "' stroke='" << kColours[k % 8] << "' stroke-width='0.6' opacity='0.6'/>\n";
    }
    o << "<polyline fill='none' stroke='" << kColours[k % 8] << "' stroke-width='1.5' points='" << stbd.str() << "'/>\n";
    o << "<polyline fill='none' stroke='" << kColours[k % 8] << "' stroke-width='1.5' points='" << port.str() << "'/>\n";
  }
  o << "<line x1='" << f2(plan.X(plan.x0)) << "' y1='" << f2(plan.Y(0)) << "' x2='" << f2(plan.X(plan.x1)) << "' y2='"
    << f2(plan.Y(0)) << "' stroke='#888' stroke-dasharray='6,4'/>\n";
  o << "<text x='" << W - 8 << "' y='" << H - 8
    << "' font-size='10' text-anchor='end' fill='#666'>travel frame, metres: docs/conventions.md</text>\n";
  o << "</svg>\n";
  return o.str();
}

}  // namespace driftstrip
