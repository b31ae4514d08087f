// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: dense complex kernels of the section solver's least-squares solve (normal equations and
// Cholesky), on split real/imaginary storage with two-lane SIMD over contiguous elements (simd2.h). Not part
// of the API; in a header so that the benchmark can time the linear solve on its own.
#pragma once

#include "solver/section/detail/kernel_abi.h"
#include "solver/section/detail/simd2.h"
#include "solver/section/kernel_isa.h"

#include <Eigen/Core>

#include <cmath>
#include <complex>
#include <stdexcept>
#include <vector>

namespace driftstrip {
namespace detail {

// Dense kernels (split real/imaginary storage, two-lane SIMD over contiguous elements; no reductions are
// reordered between the SIMD and the scalar tail paths, so results do not depend on the lane width).

/// Complex matrix stored as separate real and imaginary parts, rows x cols, zero-initialised by resize.
/// SplitRows and SplitCols add the row-major and column-major accessors.
struct SplitStorage {
  int rows = 0, cols = 0;
  std::vector<double> re, im;
  void resize(int r, int c) {
    rows = r;
    cols = c;
    re.assign(static_cast<std::size_t>(r) * c, 0.0);
    im.assign(static_cast<std::size_t>(r) * c, 0.0);
  }
  /// resize for a caller that writes every entry: storage is kept (no zero fill) when it is large enough.
  void reshape_for_overwrite(int r, int c) {
    rows = r;
    cols = c;
    re.resize(static_cast<std::size_t>(r) * c);
    im.resize(static_cast<std::size_t>(r) * c);
  }
};

/// Row-major complex matrix, split storage: row i at i * cols.
struct SplitRows : SplitStorage {
  double* row_re(int i) { return re.data() + static_cast<std::size_t>(i) * cols; }
  double* row_im(int i) { return im.data() + static_cast<std::size_t>(i) * cols; }
  const double* row_re(int i) const { return re.data() + static_cast<std::size_t>(i) * cols; }
  const double* row_im(int i) const { return im.data() + static_cast<std::size_t>(i) * cols; }
  Eigen::MatrixXcd to_eigen() const {
    Eigen::MatrixXcd M(rows, cols);
    for (int i = 0; i < rows; ++i) {
      for (int j = 0; j < cols; ++j) M(i, j) = std::complex<double>(row_re(i)[j], row_im(i)[j]);
    }
    return M;
  }
};

/// Column-major n x r complex block (right-hand sides, solutions), split storage: column c at c * rows.
struct SplitCols : SplitStorage {
  double* col_re(int c) { return re.data() + static_cast<std::size_t>(c) * rows; }
  double* col_im(int c) { return im.data() + static_cast<std::size_t>(c) * rows; }
  const double* col_re(int c) const { return re.data() + static_cast<std::size_t>(c) * rows; }
  const double* col_im(int c) const { return im.data() + static_cast<std::size_t>(c) * rows; }
};

/// Lower triangle of the Hermitian normal matrix G = A^H A (n x n, column-major split, G(k, j) at j n + k,
/// k >= j), as a sum of rank-4 updates over the rows of A (contiguous axpy over k, no dot-product chains).
/// @param[in]  A       m x n, row-major split.
/// @param[out] Gr, Gi  n * n, lower triangle filled, the rest zero.
/// @param[in]  isa     resolved instruction set (kAvx2: the vector kernel of green_kernels_avx2.cpp).
inline void normal_matrix(const SplitRows& A, std::vector<double>& Gr, std::vector<double>& Gi, KernelIsa isa = KernelIsa::kScalar) {
  const int m = A.rows, n = A.cols;
  Gr.assign(static_cast<std::size_t>(n) * n, 0.0);
  Gi.assign(static_cast<std::size_t>(n) * n, 0.0);
#ifdef DRIFTSTRIP_HAVE_AVX2_KERNELS
  if (isa == KernelIsa::kAvx2) {
    avx2::normal_matrix(m, n, A.re.data(), A.im.data(), Gr.data(), Gi.data());
    return;
  }
#else
  (void)isa;
#endif
  int i = 0;
  for (; i + 4 <= m; i += 4) {
    const double *r0 = A.row_re(i), *r1 = A.row_re(i + 1), *r2 = A.row_re(i + 2), *r3 = A.row_re(i + 3);
    const double *i0 = A.row_im(i), *i1 = A.row_im(i + 1), *i2 = A.row_im(i + 2), *i3 = A.row_im(i + 3);
    for (int j = 0; j < n; ++j) {
      double* gr = Gr.data() + static_cast<std::size_t>(j) * n;
      double* gi = Gi.data() + static_cast<std::size_t>(j) * n;
      const double x0r = r0[j], x0i = i0[j], x1r = r1[j], x1i = i1[j];
      const double x2r = r2[j], x2i = i2[j], x3r = r3[j], x3i = i3[j];
      for_lanes(j, n, [&](auto tag, int k) {
        using V = decltype(tag);
        // conj(a_k) a_j = (ar_k ar_j + ai_k ai_j) + i (ar_k ai_j - ai_k ar_j), summed over the four rows
        const V a0r = V::load(r0 + k), a0i = V::load(i0 + k), a1r = V::load(r1 + k), a1i = V::load(i1 + k);
        const V a2r = V::load(r2 + k), a2i = V::load(i2 + k), a3r = V::load(r3 + k), a3i = V::load(i3 + k);
        const V sr = ((a0r * V::set1(x0r) + a0i * V::set1(x0i)) + (a1r * V::set1(x1r) + a1i * V::set1(x1i))) +
                     ((a2r * V::set1(x2r) + a2i * V::set1(x2i)) + (a3r * V::set1(x3r) + a3i * V::set1(x3i)));
        const V si = ((a0r * V::set1(x0i) - a0i * V::set1(x0r)) + (a1r * V::set1(x1i) - a1i * V::set1(x1r))) +
                     ((a2r * V::set1(x2i) - a2i * V::set1(x2r)) + (a3r * V::set1(x3i) - a3i * V::set1(x3r)));
        (V::load(gr + k) + sr).store(gr + k);
        (V::load(gi + k) + si).store(gi + k);
      });
    }
  }
  for (; i < m; ++i) {
    const double *r0 = A.row_re(i), *i0 = A.row_im(i);
    for (int j = 0; j < n; ++j) {
      double* gr = Gr.data() + static_cast<std::size_t>(j) * n;
      double* gi = Gi.data() + static_cast<std::size_t>(j) * n;
      const double x0r = r0[j], x0i = i0[j];
      for_lanes(j, n, [&](auto tag, int k) {
        using V = decltype(tag);
        const V a0r = V::load(r0 + k), a0i = V::load(i0 + k);
        (V::load(gr + k) + (a0r * V::set1(x0r) + a0i * V::set1(x0i))).store(gr + k);
        (V::load(gi + k) + (a0r * V::set1(x0i) - a0i * V::set1(x0r))).store(gi + k);
      });
    }
  }
}

/// In-place Cholesky factorisation G = L L^H of the lower triangle (column-major split, as normal_matrix
/// gives), right-looking (Golub & Van Loan, Alg. 4.2.2 form): the trailing update is a contiguous axpy per
/// column. Each element sees the same sequence of operations as in the dot-product (left-looking) form.
/// @param[in]     n         order.
/// @param[in,out] Gr, Gi    lower triangle of G on input, L on output.
/// @param[out]    inv_diag  1 / L_jj.
/// @param[in]     isa       resolved instruction set (kAvx2: two columns per step, green_kernels_avx2.cpp).
/// @throws std::runtime_error if G is not numerically positive definite.
inline void cholesky_in_place(int n, double* Gr, double* Gi, double* inv_diag, KernelIsa isa = KernelIsa::kScalar) {
#ifdef DRIFTSTRIP_HAVE_AVX2_KERNELS
  if (isa == KernelIsa::kAvx2) {
    if (!avx2::cholesky(n, Gr, Gi, inv_diag)) throw std::runtime_error("section_bem: normal matrix not positive definite");
    return;
  }
#else
  (void)isa;
#endif
  for (int j = 0; j < n; ++j) {
    double* cr = Gr + static_cast<std::size_t>(j) * n;
    double* ci = Gi + static_cast<std::size_t>(j) * n;
    const double d = cr[j];
    if (!(d > 0.0)) throw std::runtime_error("section_bem: normal matrix not positive definite");
    const double ljj = std::sqrt(d);
    const double inv = 1.0 / ljj;
    inv_diag[j] = inv;
    cr[j] = ljj;
    ci[j] = 0.0;
    for (int i = j + 1; i < n; ++i) {
      cr[i] *= inv;
      ci[i] *= inv;
    }
    for (int k = j + 1; k < n; ++k) {  // G(i, k) -= L(i, j) conj(L(k, j)), i >= k
      const double fr = cr[k], fi = ci[k];
      double* kr = Gr + static_cast<std::size_t>(k) * n;
      double* ki = Gi + static_cast<std::size_t>(k) * n;
      for_lanes(k, n, [&](auto tag, int i) {
        using V = decltype(tag);
        const V lr = V::load(cr + i), li = V::load(ci + i);
        (V::load(kr + i) - (lr * V::set1(fr) + li * V::set1(fi))).store(kr + i);
        (V::load(ki + i) - (li * V::set1(fr) - lr * V::set1(fi))).store(ki + i);
      });
    }
  }
}

/// Solves L L^H x = b for every column of X in place (L from cholesky_in_place).
/// @param[in]     n          order.
/// @param[in]     Lr, Li     factor (column-major split, lower triangle).
/// @param[in]     inv_diag   1 / L_jj.
/// @param[in,out] X          right-hand sides on input, solutions on output.
/// @param[in]     isa        resolved instruction set.
inline void cholesky_solve(int n, const double* Lr, const double* Li, const double* inv_diag, SplitCols& X,
                           KernelIsa isa = KernelIsa::kScalar) {
#ifdef DRIFTSTRIP_HAVE_AVX2_KERNELS
  if (isa == KernelIsa::kAvx2) {
    avx2::cholesky_solve(n, X.cols, Lr, Li, inv_diag, X.re.data(), X.im.data());
    return;
  }
#else
  (void)isa;
#endif
  for (int c = 0; c < X.cols; ++c) {
    double* xr = X.col_re(c);
    double* xi = X.col_im(c);
    for (int k = 0; k < n; ++k) {  // L y = x, column-oriented: x_i -= L_ik y_k for i > k
      const double yr = xr[k] * inv_diag[k], yi = xi[k] * inv_diag[k];
      xr[k] = yr;
      xi[k] = yi;
      const double* lr = Lr + static_cast<std::size_t>(k) * n;
      const double* li = Li + static_cast<std::size_t>(k) * n;
      for_lanes(k + 1, n, [&](auto tag, int i) {
        using V = decltype(tag);
        const V a = V::load(lr + i), b = V::load(li + i);
        (V::load(xr + i) - (a * V::set1(yr) - b * V::set1(yi))).store(xr + i);
        (V::load(xi + i) - (a * V::set1(yi) + b * V::set1(yr))).store(xi + i);
      });
    }
    for (int i = n - 1; i >= 0; --i) {  // L^H x = y: x_i = (y_i - sum_{k>i} conj(L_ki) x_k) / L_ii
      const double* lr = Lr + static_cast<std::size_t>(i) * n;
      const double* li = Li + static_cast<std::size_t>(i) * n;
      detail::V2 ar = detail::V2::set1(0.0), ai = detail::V2::set1(0.0);
      int k = i + 1;
      for (; k + 2 <= n; k += 2) {
        const detail::V2 a = detail::V2::load(lr + k), b = detail::V2::load(li + k);
        const detail::V2 u = detail::V2::load(xr + k), v = detail::V2::load(xi + k);
        ar = ar + (a * u + b * v);
        ai = ai + (a * v - b * u);
      }
      double sr = ar.sum(), si = ai.sum();
      if (k < n) {
        sr += lr[k] * xr[k] + li[k] * xi[k];
        si += lr[k] * xi[k] - li[k] * xr[k];
      }
      xr[i] = (xr[i] - sr) * inv_diag[i];
      xi[i] = (xi[i] - si) * inv_diag[i];
    }
  }
}

/// X = A^H B (n x r) for A m x n row-major split and B m x r column-major split, as rank-1 updates over the
/// rows of A.
/// @param[in]  A  m x n.
/// @param[in]  B  m x r.
/// @param[out] X  n x r.
/// @param[in]  isa  resolved instruction set.
inline void adjoint_times(const SplitRows& A, const SplitCols& B, SplitCols& X, KernelIsa isa = KernelIsa::kScalar) {
  const int m = A.rows, n = A.cols;
  X.resize(n, B.cols);
#ifdef DRIFTSTRIP_HAVE_AVX2_KERNELS
  if (isa == KernelIsa::kAvx2) {
    avx2::adjoint_times(m, n, B.cols, A.re.data(), A.im.data(), B.re.data(), B.im.data(), X.re.data(), X.im.data());
    return;
  }
#else
  (void)isa;
#endif
  for (int i = 0; i < m; ++i) {
    const double *ar = A.row_re(i), *ai = A.row_im(i);
    for (int c = 0; c < B.cols; ++c) {
      const double br = B.col_re(c)[i], bi = B.col_im(c)[i];
      double* xr = X.col_re(c);
      double* xi = X.col_im(c);
      for_lanes(0, n, [&](auto tag, int k) {
        using V = decltype(tag);
        const V a = V::load(ar + k), b = V::load(ai + k);
        (V::load(xr + k) + (a * V::set1(br) + b * V::set1(bi))).store(xr + k);
        (V::load(xi + k) + (a * V::set1(bi) - b * V::set1(br))).store(xi + k);
      });
    }
  }
}

/// B = S V (m x r) for S m x n row-major split and V n x r column-major split; columns c < n_real of V are
/// real (their imaginary parts are not read).
/// @param[in]  S       m x n.
/// @param[in]  V       n x r.
/// @param[in]  n_real  number of leading real columns of V.
/// @param[out] B       m x r.
/// @param[in]  isa     resolved instruction set.
inline void times(const SplitRows& S, const SplitCols& V, int n_real, SplitCols& B, KernelIsa isa = KernelIsa::kScalar) {
  const int m = S.rows, n = S.cols;
  B.resize(m, V.cols);
#ifdef DRIFTSTRIP_HAVE_AVX2_KERNELS
  if (isa == KernelIsa::kAvx2) {
    avx2::times(m, n, V.cols, n_real, S.re.data(), S.im.data(), V.re.data(), V.im.data(), B.re.data(), B.im.data());
    return;
  }
#else
  (void)isa;
#endif
  using detail::V2;
  for (int i = 0; i < m; ++i) {
    const double *sr = S.row_re(i), *si = S.row_im(i);
    for (int c = 0; c < V.cols; ++c) {
      const double *vr = V.col_re(c), *vi = V.col_im(c);
      V2 accr = V2::set1(0.0), acci = V2::set1(0.0);
      int j = 0;
      double tr, ti;
      if (c < n_real) {
        for (; j + 2 <= n; j += 2) {
          const V2 v = V2::load(vr + j);
          accr = accr + V2::load(sr + j) * v;
          acci = acci + V2::load(si + j) * v;
        }
        tr = accr.sum();
        ti = acci.sum();
        if (j < n) {
          tr += sr[j] * vr[j];
          ti += si[j] * vr[j];
        }
      } else {
        for (; j + 2 <= n; j += 2) {
          const V2 a = V2::load(sr + j), b = V2::load(si + j), u = V2::load(vr + j), v = V2::load(vi + j);
          accr = accr + (a * u - b * v);
          acci = acci + (a * v + b * u);
        }
        tr = accr.sum();
        ti = acci.sum();
        if (j < n) {
          tr += sr[j] * vr[j] - si[j] * vi[j];
          ti += sr[j] * vi[j] + si[j] * vr[j];
        }
      }
      B.col_re(c)[i] = tr;
      B.col_im(c)[i] = ti;
    }
  }
}

}  // namespace detail
}  // namespace driftstrip
