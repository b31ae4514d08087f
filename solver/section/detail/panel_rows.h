// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: the panel-integral kernel of green2d split into a frequency-independent (geometry) stage and a
// frequency-dependent (wave) stage, one field point ("row") at a time. Not part of the API; used by
// PolylineGreenIntegrator (green2d.h) and by the section solver, which caches the geometry stage per section.
//
// Geometry stage, per (field point p, node q): log|p-q|^2, log|p-q'|^2 and the two polar angles (two logs and
// two atan2), then per panel the closed-form log r1 / log r3 single- and double-layer integrals (real). Kept
// per node: 0.5 log|p-q'|^2 and arg(-Z) = atan2(|y-xi|, z+zeta), which the wave stage needs for
// log(-Z) = log K + log r3 + i arg(-Z) (independent of K but for the log K shift).
// Wave stage: e^{-Z}, H(Z) = e^{-Z}E1(-Z) + log(-Z) and Z log(-Z) per node, then the closed-form wave part
// of every panel, added to the geometry-stage values. Splitting changes no arithmetic: the values are the
// same, bit for bit, as computing both stages together.
#pragma once

#include "solver/section/detail/kernel_abi.h"
#include "solver/section/kernel_isa.h"

#include <Eigen/Core>

#include <complex>
#include <vector>

namespace driftstrip {
namespace detail {

/// Frequency-independent description of one polyline of straight panels.
struct PolylineFrames {
  struct Frame {
    Eigen::Vector2d a, t, n;     ///< start, unit tangent, unit normal
    Eigen::Vector2d am, tm, nm;  ///< the same for the mirror image in z = 0
    double L;                    ///< length
  };
  std::vector<Eigen::Vector2d> nodes;
  std::vector<Frame> panels;  ///< panel j joins nodes[j] and nodes[j+1]
  /// The same as structure-of-arrays for the vector kernels: nodes (qy, qz), per panel t, n, L.
  std::vector<double> qy, qz, ty, tz, ny, nz, L;
  KernelIsa isa = KernelIsa::kScalar;  ///< resolved instruction set of geometry_row / wave_row
  /// @return the kernel view of the arrays.
  KernelPolyline kernel() const { return {node_count(), qy.data(), qz.data(), ty.data(), tz.data(), ny.data(), nz.data(), L.data()}; }
  /// @return number of nodes.
  int node_count() const { return static_cast<int>(nodes.size()); }
  /// @return number of panels.
  int panel_count() const { return static_cast<int>(panels.size()); }
};

/// @param[in] nodes    polyline nodes, z <= 0.
/// @param[in] normals  unit normal of each panel.
/// @param[in] isa      instruction set for geometry_row / wave_row (resolved here).
/// @return the frames.
PolylineFrames make_frames(const std::vector<Eigen::Vector2d>& nodes, const std::vector<Eigen::Vector2d>& normals,
                           KernelIsa isa = KernelIsa::kAutomatic);

/// Per-frequency data of one polyline: the source factors e^{K zeta -/+ i K xi} of e^{-Z}.
struct PolylineWave {
  double K = 0.0, log_K = 0.0;
  double c_len = 0.0;  ///< 2 (1 + log K)
  /// e^{K zeta} (cos K xi - i sin K xi) per node, real and imaginary parts (the factor for y > xi; its
  /// conjugate serves y < xi).
  std::vector<double> src_re, src_im;
  /// @return the kernel view.
  KernelWave kernel() const { return {K, log_K, c_len, src_re.data(), src_im.data(), taylor_table_view()}; }
};

/// @param[in] f  frames.
/// @param[in] K  wave number, > 0.
/// @return the per-frequency data.
PolylineWave make_wave(const PolylineFrames& f, double K);

/// e^{a_k + i b_k} for k < n, by the vector kernel when isa is kAvx2 (libmvec, < 4 ulp), else std::exp.
/// @param[in]  n       count.
/// @param[in]  a, b    real and imaginary parts of the exponents.
/// @param[out] re, im  the exponentials.
/// @param[in]  isa     resolved instruction set.
void complex_exp(int n, const double* a, const double* b, double* re, double* im, KernelIsa isa);

/// Geometry stage for field point p.
/// @param[in]  f            frames.
/// @param[in]  p            field point, z <= 0, not on a node.
/// @param[in]  self_panel   panel whose midpoint is p, or -1.
/// @param[out] half_log_r3  per node, 0.5 log |p - q'|^2.
/// @param[out] arg_mZ       per node, arg(-Z) in [pi/2, pi].
/// @param[out] sg           per panel, int (log r1 + log r3) ds.
/// @param[out] dg           per panel, int d(log r1 + log r3)/dn_q ds.
void geometry_row(const PolylineFrames& f, const Eigen::Vector2d& p, int self_panel, double* half_log_r3, double* arg_mZ,
                  double* sg, double* dg);

/// Wave stage for field point p: adds the regular part to the geometry-stage values.
/// @param[in]  f, w                 frames and per-frequency data.
/// @param[in]  p                    field point (as in geometry_row).
/// @param[in]  half_log_r3, arg_mZ  per node, from geometry_row.
/// @param[in]  sg, dg               per panel, from geometry_row.
/// @param[out] g_re, g_im           per panel, int G ds.
/// @param[out] d_re, d_im           per panel, int dG/dn_q ds.
void wave_row(const PolylineFrames& f, const PolylineWave& w, const Eigen::Vector2d& p, const double* half_log_r3,
              const double* arg_mZ, const double* sg, const double* dg, double* g_re, double* g_im, double* d_re, double* d_im);

}  // namespace detail
}  // namespace driftstrip
