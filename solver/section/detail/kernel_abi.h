// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: the plain-data interface between the panel-integral code of green2d.cpp and its vector kernels
// (green_kernels_*.cpp), which are compiled with other instruction-set flags and therefore see nothing but
// this header: no Eigen, no std::complex, no inline function with external linkage (an inline function
// compiled with AVX2 in one translation unit may be the copy the linker keeps for every caller, which
// would then fault on a CPU without AVX2). Arrays are structure-of-arrays, row-major where 2D.
#pragma once

#include "solver/section/kernel_isa.h"

namespace driftstrip {
namespace detail {

/// One polyline of straight panels, structure-of-arrays (see PolylineFrames). Node k at (qy[k], qz[k]);
/// panel j from node j to node j + 1 with unit tangent (ty, tz), unit normal (ny, nz) and length L.
struct KernelPolyline {
  int m = 0;  ///< nodes (panels: m - 1)
  const double *qy = nullptr, *qz = nullptr;
  const double *ty = nullptr, *tz = nullptr, *ny = nullptr, *nz = nullptr, *L = nullptr;
};

/// The Taylor table of e^z E1(z) (complex_expint.cpp) for 6 < |z| < 40, Re z <= 0, Im z >= 0: unit cells
/// (iv, ix) = (floor(-Re z), floor(Im z)), cell c = iv * cells_per_axis + ix centred at (-(iv + 1/2), ix + 1/2),
/// coefficient k of cell c at c * stride + k (zero-padded), e^z E1(z) = sum_k a_k (z - centre)^k.
struct KernelTaylorTable {
  const double *re = nullptr, *im = nullptr;
  const int* count = nullptr;  ///< terms of cell c (<= stride; the rest of its row is zero)
  int stride = 0, cells_per_axis = 0;
};

/// @return the table (built on first use, thread-safe); defined in complex_expint.cpp.
KernelTaylorTable taylor_table_view();

/// Per-frequency source factors e^{K zeta} (cos K xi - i sin K xi) of each node (PolylineWave::src_re, src_im).
struct KernelWave {
  double K = 0.0, log_K = 0.0, c_len = 0.0;
  const double *src_re = nullptr, *src_im = nullptr;
  KernelTaylorTable taylor;  ///< for the nodes with 6 < |Z| < 40
};

/// Node values of the regular part (WaveNode), structure-of-arrays, one entry per node.
struct KernelNodes {
  double *H_re, *H_im, *E_re, *E_im, *ZL_re, *ZL_im;
};

namespace avx2 {

/// Node stage of wave_row for field point (y, z): e^{-Z}, Z log(-Z) and, where the power series of Ein or
/// the Taylor table is the method (detail::choose_method), H = e^{-Z} E1(-Z) + log(-Z).
/// @param[in]  poly, wave       polyline and frequency data.
/// @param[in]  y, z             field point.
/// @param[in]  fld_re, fld_im   e^{Kz} (cos Ky + i sin Ky).
/// @param[in]  half_log_r3      per node, 0.5 log r3^2 (geometry stage).
/// @param[in]  arg_mZ           per node, arg(-Z).
/// @param[out] out              per node values.
/// @param[out] rest             indices of the nodes whose H is NOT set (|Z| >= 40 or Z = 0); the caller
///                              evaluates those.
/// @return the number of entries written to rest.
int wave_nodes(const KernelPolyline& poly, const KernelWave& wave, double y, double z, double fld_re, double fld_im,
               const double* half_log_r3, const double* arg_mZ, KernelNodes out, int* rest);

/// Panel stage of wave_row: closed-form integrals of G_reg and dG_reg/dn over every panel added to the
/// geometry-stage values, for every panel that does not cross the vertical through the field point.
/// @param[in]  poly, wave     polyline and frequency data.
/// @param[in]  y              field point abscissa.
/// @param[in]  nodes          node values (complete).
/// @param[in]  sg, dg         per panel, the log r1 + log r3 integrals.
/// @param[out] g_re .. d_im   per panel results.
/// @param[out] crossing       indices of the panels that cross y (not written; the caller splits those).
/// @return the number of entries written to crossing.
int wave_panels(const KernelPolyline& poly, const KernelWave& wave, double y, const KernelNodes& nodes, const double* sg,
                const double* dg, double* g_re, double* g_im, double* d_re, double* d_im, int* crossing);

/// Geometry stage (geometry_row) for field point (y, z): per node log r1^2 and the polar angles, per panel
/// the closed-form log r1 / log r3 single- and double-layer integrals.
/// @param[in]  poly         polyline.
/// @param[in]  y, z         field point.
/// @param[in]  self_panel   panel whose midpoint is the field point, or -1.
/// @param[out] half_log_r3, arg_mZ  per node.
/// @param[out] sg, dg       per panel.
/// @param[in]  scratch      3 m doubles.
void geometry_row(const KernelPolyline& poly, double y, double z, int self_panel, double* half_log_r3, double* arg_mZ, double* sg,
                  double* dg, double* scratch);

/// Lower triangle of G = A^H A (see dense_kernels.h normal_matrix), A m x n row-major split (row stride n);
/// G must be zero on entry (only the lower triangle is written).
void normal_matrix(int m, int n, const double* Ar, const double* Ai, double* Gr, double* Gi);
/// X = A^H B, A m x n row-major split, B m x r column-major split (column stride m), X n x r (stride n), X zeroed.
void adjoint_times(int m, int n, int r, const double* Ar, const double* Ai, const double* Br, const double* Bi, double* Xr,
                   double* Xi);
/// B = S V, S m x n row-major split, V n x r column-major split whose first n_real columns are real, B m x r
/// column-major split (see dense_kernels.h times).
void times(int m, int n, int r, int n_real, const double* Sr, const double* Si, const double* Vr, const double* Vi, double* Br,
           double* Bi);
/// Solves L L^H x = b for r columns in place (see dense_kernels.h cholesky_solve).
void cholesky_solve(int n, int r, const double* Lr, const double* Li, const double* inv_diag, double* Xr, double* Xi);
/// In-place Cholesky factorisation G = L L^H of the lower triangle (see dense_kernels.h cholesky_in_place).
/// @return false if G is not numerically positive definite.
bool cholesky(int n, double* Gr, double* Gi, double* inv_diag);

/// e^{a + i b} for n numbers (libmvec exp, sin, cos).
void complex_exp(int n, const double* a, const double* b, double* re, double* im);

}  // namespace avx2
}  // namespace detail
}  // namespace driftstrip
