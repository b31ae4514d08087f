// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: 4-lane AVX2 + FMA versions of the hot loops of the section panel method (green2d.cpp
// geometry_row / wave_row, dense_kernels.h). Compiled with -mavx2 -mfma and called only when the CPU has
// both (resolve_isa in green2d.cpp). Each function computes the same formulas as its scalar reference, lane by
// lane over consecutive nodes or panels; the results differ from the scalar ones only by rounding (fused
// multiply-adds, and libmvec's exp/sin/cos/log/atan2 instead of libm's), which the tests bound.
//
// Everything here has internal linkage except the entry points declared in kernel_abi.h, and this file
// includes no header with inline code of external linkage (see kernel_abi.h for why).
#include "solver/section/detail/kernel_abi.h"
#include "solver/section/detail/expint_tables.h"

#include <immintrin.h>

// glibc's vector math library (libmvec, part of libc6; atan2 since glibc 2.35): 4-lane AVX2 exp, sin, cos,
// log and atan2, each within 4 ulp.
extern "C" __m256d _ZGVdN4v_exp(__m256d x);
extern "C" __m256d _ZGVdN4v_sin(__m256d x);
extern "C" __m256d _ZGVdN4v_cos(__m256d x);
extern "C" __m256d _ZGVdN4v_log(__m256d x);
extern "C" __m256d _ZGVdN4vv_atan2(__m256d y, __m256d x);

namespace driftstrip {
namespace detail {
namespace avx2 {
namespace {

using v4 = __m256d;
constexpr double kPi = 3.14159265358979323846264338327950288;
constexpr int kW = 4;

inline v4 set1(double x) { return _mm256_set1_pd(x); }
inline v4 load(const double* p) { return _mm256_loadu_pd(p); }
inline void store(double* p, v4 a) { _mm256_storeu_pd(p, a); }
inline v4 vmin(v4 a, v4 b) { return _mm256_min_pd(a, b); }
inline v4 vmax(v4 a, v4 b) { return _mm256_max_pd(a, b); }
inline v4 vabs(v4 a) { return _mm256_andnot_pd(_mm256_set1_pd(-0.0), a); }
/// mask ? a : b (mask lanes all ones or all zeros).
inline v4 sel(v4 mask, v4 a, v4 b) { return _mm256_blendv_pd(b, a, mask); }
inline v4 lt(v4 a, v4 b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
inline v4 le(v4 a, v4 b) { return _mm256_cmp_pd(a, b, _CMP_LE_OQ); }
inline v4 gt(v4 a, v4 b) { return _mm256_cmp_pd(a, b, _CMP_GT_OQ); }
inline v4 ge(v4 a, v4 b) { return _mm256_cmp_pd(a, b, _CMP_GE_OQ); }
inline v4 eq(v4 a, v4 b) { return _mm256_cmp_pd(a, b, _CMP_EQ_OQ); }
inline v4 vand(v4 a, v4 b) { return _mm256_and_pd(a, b); }
inline v4 vor(v4 a, v4 b) { return _mm256_or_pd(a, b); }
inline v4 vandnot(v4 a, v4 b) { return _mm256_andnot_pd(a, b); }  // ~a & b
inline int bits(v4 mask) { return _mm256_movemask_pd(mask); }

/// Lane masks for 0..4 active lanes (maskload / maskstore read only the sign bit).
alignas(32) constexpr long long kLaneMask[5][4] = {{0, 0, 0, 0}, {-1, 0, 0, 0}, {-1, -1, 0, 0}, {-1, -1, -1, 0}, {-1, -1, -1, -1}};
inline __m256i lane_mask(int c) { return _mm256_load_si256(reinterpret_cast<const __m256i*>(kLaneMask[c])); }

/// Loads c <= 4 lanes from p (masked: nothing is read past p + c), the other lanes 0.
inline v4 load_n(const double* p, int c) {
  if (c == kW) return load(p);
  return _mm256_maskload_pd(p, lane_mask(c));
}
/// Stores the first c lanes of a to p.
inline void store_n(double* p, v4 a, int c) {
  if (c == kW) {
    store(p, a);
    return;
  }
  _mm256_maskstore_pd(p, lane_mask(c), a);
}

/// log(r^2) with log(0) := 0 (the scalar log_sq convention).
inline v4 vlog_sq(v4 r2) {
  const v4 pos = gt(r2, set1(0.0));
  return vand(pos, _ZGVdN4v_log(sel(pos, r2, set1(1.0))));
}

/// H = e^{-Z} (Ein(-Z) - gamma) + (1 - e^{-Z}) log(-Z) (A&S 5.1.11) by the power series of Ein in four
/// interleaved Horner chains in w = (-Z)^4, as ein_series in expint_series.h, with the degree of the largest
/// |Z| among the lanes in `use`.
/// @param[in]  V, X      -Z = (-V, X).
/// @param[in]  use       lanes that need the series (for the degree).
/// @param[in]  Er, Ei    e^{-Z}.
/// @param[in]  lr, li    log(-Z).
/// @param[in]  c         valid lanes.
/// @param[out] Hr, Hi    H.
inline void series_H(v4 V, v4 X, v4 use, v4 Er, v4 Ei, v4 lr, v4 li, int c, v4& Hr, v4& Hi) {
  const v4 zero = set1(0.0);
  double rl[kW];
  store(rl, vand(use, _mm256_sqrt_pd(V * V + X * X)));
  double rmax = 0.0;
  for (int l = 0; l < c; ++l) rmax = rl[l] > rmax ? rl[l] : rmax;
  int bucket = static_cast<int>(4.0 * rmax);
  if (bucket < 4.0 * rmax) ++bucket;  // ceil
  if (bucket > kBuckets - 1) bucket = kBuckets - 1;
  const int J = kSeries.steps[bucket];
  const v4 zr = zero - V, zi = X;
  const v4 z2r = zr * zr - zi * zi, z2i = set1(2.0) * zr * zi;
  const v4 wr = z2r * z2r - z2i * z2i, wi = set1(2.0) * z2r * z2i;
  const double* cf = kSeries.c;
  const int top = 4 * (J - 1) + 1;
  v4 s0r = set1(cf[top]), s1r = set1(cf[top + 1]), s2r = set1(cf[top + 2]), s3r = set1(cf[top + 3]);
  v4 s0i = zero, s1i = zero, s2i = zero, s3i = zero;
  auto step = [&](v4& sr, v4& si, double cq) {
    const v4 tr = sr * wr - si * wi + set1(cq);
    si = sr * wi + si * wr;
    sr = tr;
  };
  for (int j = J - 2; j >= 0; --j) {
    const int q = 4 * j + 1;
    step(s0r, s0i, cf[q]);
    step(s1r, s1i, cf[q + 1]);
    step(s2r, s2i, cf[q + 2]);
    step(s3r, s3i, cf[q + 3]);
  }
  v4 qr = s2r + (zr * s3r - zi * s3i), qi = s2i + (zr * s3i + zi * s3r);
  const v4 tr = s1r + (zr * qr - zi * qi), ti = s1i + (zr * qi + zi * qr);
  qr = s0r + (zr * tr - zi * ti);
  qi = s0i + (zr * ti + zi * tr);
  const v4 er = zr * qr - zi * qi - set1(kEulerGamma), ei = zr * qi + zi * qr;  // Ein - gamma
  const v4 one = set1(1.0);
  Hr = Er * er - Ei * ei + (one - Er) * lr + Ei * li;
  Hi = Er * ei + Ei * er + (one - Er) * li - Ei * lr;
}

/// p[idx] for four 32-bit indices (the masked form with a zero source: the plain intrinsic starts from an
/// undefined register, which GCC 12 reports as maybe-uninitialized).
inline v4 gather(const double* p, __m128i idx) {
  return _mm256_mask_i32gather_pd(_mm256_setzero_pd(), p, idx, _mm256_castsi256_pd(_mm256_set1_epi64x(-1)), 8);
}

/// H = e^{-Z} E1(-Z) + log(-Z) with e^{-Z} E1(-Z) from the Taylor table (as TaylorTable::eval in
/// complex_expint.cpp: Horner in d^2 on the even and odd terms, d = -Z - centre), the coefficients gathered
/// per lane from the lane's cell; lanes outside `use` read cell 0 (zeros) and are not meant to be used.
/// @param[in]  V, X    -Z = (-V, X), 6 < |Z| < 40 in the lanes of `use`.
/// @param[in]  use     lanes to evaluate.
/// @param[in]  t       the table.
/// @param[in]  lr, li  log(-Z).
/// @param[out] Hr, Hi  H.
inline void table_H(v4 V, v4 X, v4 use, const KernelTaylorTable& t, v4 lr, v4 li, v4& Hr, v4& Hi) {
  const v4 zero = set1(0.0), half = set1(0.5), last = set1(t.cells_per_axis - 1);
  const v4 fv = vmin(_mm256_floor_pd(V), last), fx = vmin(_mm256_floor_pd(X), last);
  const v4 dr = (fv + half) - V, di = X - (fx + half);  // -Z - centre, centre = (-(fv + 1/2), fx + 1/2)
  const v4 cell = vand(use, fv * set1(t.cells_per_axis) + fx);
  const __m128i ci = _mm256_cvttpd_epi32(cell);
  const __m128i base = _mm_mullo_epi32(ci, _mm_set1_epi32(t.stride));
  // terms: the longest cell among the lanes (rows are zero-padded), rounded up to whole (even, odd) pairs
  alignas(16) int cnt[kW];
  _mm_store_si128(reinterpret_cast<__m128i*>(cnt), _mm_i32gather_epi32(t.count, ci, 4));
  int terms = 0;
  for (int l = 0; l < kW; ++l) terms = cnt[l] > terms ? cnt[l] : terms;
  terms += terms % 2;
  const v4 d2r = dr * dr - di * di, d2i = set1(2.0) * dr * di;
  v4 er = zero, ei = zero, odr = zero, odi = zero;
  for (int k = terms - 2; k >= 0; k -= 2) {
    const __m128i ie = _mm_add_epi32(base, _mm_set1_epi32(k)), io = _mm_add_epi32(base, _mm_set1_epi32(k + 1));
    const v4 aer = gather(t.re, ie), aei = gather(t.im, ie), aor = gather(t.re, io), aoi = gather(t.im, io);
    v4 tr = er * d2r - ei * d2i + aer;
    ei = er * d2i + ei * d2r + aei;
    er = tr;
    tr = odr * d2r - odi * d2i + aor;
    odi = odr * d2i + odi * d2r + aoi;
    odr = tr;
  }
  Hr = er + (dr * odr - di * odi) + lr;
  Hi = ei + (dr * odi + di * odr) + li;
}

}  // namespace

int wave_nodes(const KernelPolyline& poly, const KernelWave& wave, double y, double z, double fld_re, double fld_im,
               const double* half_log_r3, const double* arg_mZ, KernelNodes out, int* rest) {
  const int m = poly.m;
  const v4 K = set1(wave.K), logK = set1(wave.log_K);
  const v4 vy = set1(y), vz = set1(z), zero = set1(0.0);
  const v4 fr = set1(fld_re), fi_plus = set1(fld_im);
  int nrest = 0;
  for (int k = 0; k < m; k += kW) {
    const int c = m - k < kW ? m - k : kW;
    const v4 dy = vy - load_n(poly.qy + k, c);
    const v4 dz3 = vmin(zero, vz + load_n(poly.qz + k, c));
    const v4 V = zero - K * dz3, X = K * vabs(dy);
    const v4 pos = ge(dy, zero);
    // e^{-Z} = (field factor) (source factor), the minus-side factors being the conjugates
    const v4 fi = sel(pos, fi_plus, zero - fi_plus);
    const v4 spr = load_n(wave.src_re + k, c), spi_plus = load_n(wave.src_im + k, c);
    const v4 si = sel(pos, spi_plus, zero - spi_plus);
    const v4 Er = fr * spr - fi * si, Ei = fr * si + fi * spr;
    const v4 lr = logK + load_n(half_log_r3 + k, c), li = load_n(arg_mZ + k, c);  // log(-Z), |Z| = K r3
    store_n(out.E_re + k, Er, c);
    store_n(out.E_im + k, Ei, c);
    store_n(out.ZL_re + k, V * lr + X * li, c);  // (V - iX) log(-Z)
    store_n(out.ZL_im + k, V * li - X * lr, c);
    // Series region of choose_method for -Z = (-V, X) in the second quadrant (Re <= 0): |Z| <= 6; Z = 0 is
    // left to the caller, as are the Taylor-table and larger arguments.
    const v4 r2 = V * V + X * X;
    // choose_method for -Z = (-V, X), second quadrant: the power series for |Z| <= 6 (Z = 0 is left to the
    // caller), the Taylor table for 6 < |Z| < 40; the caller takes the rest.
    const v4 series = le(r2, set1(kSeriesLeftR2));
    const v4 ok = vandnot(vand(eq(V, zero), eq(X, zero)), series);
    const v4 tab = vandnot(series, lt(r2, set1(kTableR2)));
    const int lanes = (1 << c) - 1;
    const int okb = bits(ok) & lanes, tb = bits(tab) & lanes;
    for (int l = 0; l < c; ++l) {
      if (!((okb | tb) & (1 << l))) rest[nrest++] = k + l;
    }
    if ((okb | tb) == 0) continue;
    v4 Hr = zero, Hi = zero;
    if (okb != 0) series_H(V, X, ok, Er, Ei, lr, li, c, Hr, Hi);
    if (tb != 0) {
      v4 Tr, Ti;
      table_H(V, X, tab, wave.taylor, lr, li, Tr, Ti);
      Hr = sel(tab, Tr, Hr);
      Hi = sel(tab, Ti, Hi);
    }
    store_n(out.H_re + k, Hr, c);
    store_n(out.H_im + k, Hi, c);
  }
  return nrest;
}

int wave_panels(const KernelPolyline& poly, const KernelWave& wave, double y, const KernelNodes& nodes, const double* sg,
                const double* dg, double* g_re, double* g_im, double* d_re, double* d_im, int* crossing) {
  const int n = poly.m - 1;
  const double K = wave.K;
  const v4 vy = set1(y), zero = set1(0.0), inv_K = set1(1.0 / K), c_len = set1(wave.c_len);
  const v4 two_pi = set1(2.0 * kPi), two_K = set1(2.0 * K), two_pi_K = set1(2.0 * kPi * K);
  int ncross = 0;
  for (int j = 0; j < n; j += kW) {
    const int c = n - j < kW ? n - j : kW;
    const v4 da = vy - load_n(poly.qy + j, c), db = vy - load_n(poly.qy + j + 1, c);
    const v4 cross = vor(vand(gt(da, zero), lt(db, zero)), vand(lt(da, zero), gt(db, zero)));
    const int cb = bits(cross);
    for (int l = 0; l < c; ++l) {
      if (cb & (1 << l)) crossing[ncross++] = j + l;
    }
    const v4 sx = sel(lt(da + db, zero), set1(-1.0), set1(1.0));
    const v4 ty = load_n(poly.ty + j, c), tz = load_n(poly.tz + j, c);
    // 1/c = conj(c)/K^2 with c = dZ/ds = K(-t_z + i s_x t_y)
    const v4 cr = (zero - tz) * inv_K, ci = (zero - sx * ty) * inv_K;
    const v4 hr = load_n(nodes.H_re + j + 1, c) - load_n(nodes.H_re + j, c);
    const v4 hi = load_n(nodes.H_im + j + 1, c) - load_n(nodes.H_im + j, c);
    const v4 ur = load_n(nodes.ZL_re + j + 1, c) - load_n(nodes.ZL_re + j, c) - hr;
    const v4 ui = load_n(nodes.ZL_im + j + 1, c) - load_n(nodes.ZL_im + j, c) - hi;
    const v4 er = load_n(nodes.E_re + j + 1, c) - load_n(nodes.E_re + j, c);
    const v4 ei = load_n(nodes.E_im + j + 1, c) - load_n(nodes.E_im + j, c);
    const v4 dr = er * cr - ei * ci, di = er * ci + ei * cr;  // dE / c
    const v4 L = load_n(poly.L + j, c);
    store_n(g_re + j, load_n(sg + j, c) + (set1(-2.0) * (ur * cr - ui * ci) + L * c_len - two_pi * di), c);
    store_n(g_im + j, two_pi * dr, c);
    const v4 pr = hr * cr - hi * ci, pi = hr * ci + hi * cr;  // dH / c
    const v4 nyy = sx * load_n(poly.ny + j, c), nz = load_n(poly.nz + j, c);
    store_n(d_re + j, load_n(dg + j, c) + (two_K * (nz * pr + nyy * pi) + two_pi_K * (nyy * dr - nz * di)), c);
    store_n(d_im + j, two_pi_K * (nyy * di + nz * dr), c);
  }
  return ncross;
}

void geometry_row(const KernelPolyline& poly, double y, double z, int self_panel, double* half_log_r3, double* arg_mZ, double* sg,
                  double* dg, double* scratch) {
  const int m = poly.m;
  double* lr1 = scratch;
  double* phi1 = scratch + m;
  double* phi3 = scratch + 2 * m;
  const v4 vy = set1(y), vz = set1(z), zero = set1(0.0), half_pi = set1(0.5 * kPi);
  for (int k = 0; k < m; k += kW) {
    const int c = m - k < kW ? m - k : kW;
    const v4 qy = load_n(poly.qy + k, c), qz = load_n(poly.qz + k, c);
    const v4 dy = vy - qy, dz1 = vz - qz, dz3 = vmin(zero, vz + qz);
    const v4 dy2 = dy * dy;
    store_n(lr1 + k, vlog_sq(dy2 + dz1 * dz1), c);
    store_n(half_log_r3 + k, set1(0.5) * vlog_sq(dy2 + dz3 * dz3), c);
    store_n(phi1 + k, _ZGVdN4vv_atan2(zero - dz1, zero - dy), c);  // polar angle of q - p
    const v4 a = _ZGVdN4vv_atan2(vabs(dy), dz3);                    // arg(-Z) in [pi/2, pi]
    store_n(arg_mZ + k, a, c);
    store_n(phi3 + k, sel(le(dy, zero), a - half_pi, set1(3.0) * half_pi - a), c);
  }
  const int n = m - 1;
  const v4 pi = set1(kPi), two_pi = set1(2.0 * kPi), two = set1(2.0), half = set1(0.5);
  for (int j = 0; j < n; j += kW) {
    const int c = n - j < kW ? n - j : kW;
    const v4 idx = _mm256_set_pd(j + 3, j + 2, j + 1, j);
    const v4 self = eq(idx, set1(static_cast<double>(self_panel)));
    v4 dphi = load_n(phi1 + j + 1, c) - load_n(phi1 + j, c);
    dphi = sel(gt(dphi, pi), dphi - two_pi, dphi);
    dphi = sel(lt(dphi, zero - pi), dphi + two_pi, dphi);
    const v4 ay = load_n(poly.qy + j, c), az = load_n(poly.qz + j, c);
    const v4 ty = load_n(poly.ty + j, c), tz = load_n(poly.tz + j, c);
    const v4 ny = load_n(poly.ny + j, c), nz = load_n(poly.nz + j, c), L = load_n(poly.L + j, c);
    // log r1 over the panel (log_segment in green2d.cpp); on the self panel w = 0 and theta = 0
    const v4 py = vy - ay, pz1 = vz - az;
    const v4 u1 = py * ty + pz1 * tz;
    const v4 w1 = vandnot(self, py * ny + pz1 * nz);
    const v4 th1 = vandnot(self, vabs(dphi));
    const v4 s1 = half * ((L - u1) * load_n(lr1 + j + 1, c) + u1 * load_n(lr1 + j, c)) - L + vabs(w1) * th1;
    const v4 d1 = sel(gt(w1, zero), zero - th1, vand(lt(w1, zero), th1));
    // log r3 over the mirror image (a', t', n') = ((ay, -az), (ty, -tz), (ny, -nz))
    const v4 pz3 = vz + az;
    const v4 u3 = py * ty - pz3 * tz;
    const v4 w3 = py * ny - pz3 * nz;
    const v4 th3 = vabs(load_n(phi3 + j + 1, c) - load_n(phi3 + j, c));
    const v4 s3 = half * ((L - u3) * (two * load_n(half_log_r3 + j + 1, c)) + u3 * (two * load_n(half_log_r3 + j, c))) - L +
                  vabs(w3) * th3;
    const v4 d3 = sel(gt(w3, zero), zero - th3, vand(lt(w3, zero), th3));
    store_n(sg + j, s1 + s3, c);
    store_n(dg + j, d1 + d3, c);
  }
}

void normal_matrix(int m, int n, const double* Ar, const double* Ai, double* Gr, double* Gi) {
  // Register tiles of 4 rows k x 4 columns j of G (lower block triangle), accumulated over all rows of A:
  // per row, two loads of a(k0..k0+3) and eight broadcasts of a(j0..j0+3) feed sixteen multiply-adds.
  for (int j0 = 0; j0 < n; j0 += kW) {
    const int cj = n - j0 < kW ? n - j0 : kW;
    for (int k0 = j0; k0 < n; k0 += kW) {
      const int ck = n - k0 < kW ? n - k0 : kW;
      // columns past the end (partial last tile) repeat the last column; their sums are not stored
      const int j1 = j0 + (cj > 1 ? 1 : 0), j2 = j0 + (cj > 2 ? 2 : cj - 1), j3 = j0 + (cj > 3 ? 3 : cj - 1);
      v4 s0r = set1(0.0), s0i = s0r, s1r = s0r, s1i = s0r, s2r = s0r, s2i = s0r, s3r = s0r, s3i = s0r;
      for (int i = 0; i < m; ++i) {
        const double* rr = Ar + static_cast<long>(i) * n;
        const double* ri = Ai + static_cast<long>(i) * n;
        const v4 ar = load_n(rr + k0, ck), ai = load_n(ri + k0, ck);
        // conj(a_k) a_j = (ar_k ar_j + ai_k ai_j) + i (ar_k ai_j - ai_k ar_j); the four columns in named
        // accumulators (an array of them spills to the stack)
        auto madd = [&](v4& acc_r, v4& acc_i, int j) {
          const v4 xr = set1(rr[j]), xi = set1(ri[j]);
          acc_r = acc_r + (ar * xr + ai * xi);
          acc_i = acc_i + (ar * xi - ai * xr);
        };
        madd(s0r, s0i, j0);
        madd(s1r, s1i, j1);
        madd(s2r, s2i, j2);
        madd(s3r, s3i, j3);
      }
      const v4 sr[kW] = {s0r, s1r, s2r, s3r}, si[kW] = {s0i, s1i, s2i, s3i};
      for (int q = 0; q < cj; ++q) {
        const int j = j0 + q;
        // only k >= j of the diagonal tile (the scalar kernel leaves the upper triangle zero)
        const int k_first = k0 > j ? k0 : j;
        double tr[kW], ti[kW];
        store(tr, sr[q]);
        store(ti, si[q]);
        for (int k = k_first; k < k0 + ck; ++k) {
          Gr[j * n + k] = tr[k - k0];
          Gi[j * n + k] = ti[k - k0];
        }
      }
    }
  }
}

void times(int m, int n, int r, int n_real, const double* Sr, const double* Si, const double* Vr, const double* Vi, double* Br,
           double* Bi) {
  for (int i = 0; i < m; ++i) {
    const double *sr = Sr + static_cast<long>(i) * n, *si = Si + static_cast<long>(i) * n;
    for (int c = 0; c < r; ++c) {
      const double *vr = Vr + static_cast<long>(c) * n, *vi = Vi + static_cast<long>(c) * n;
      v4 accr = set1(0.0), acci = set1(0.0);
      for (int j = 0; j < n; j += kW) {
        const int w = n - j < kW ? n - j : kW;
        const v4 a = load_n(sr + j, w), b = load_n(si + j, w), u = load_n(vr + j, w);
        if (c < n_real) {
          accr = accr + a * u;
          acci = acci + b * u;
        } else {
          const v4 v = load_n(vi + j, w);
          accr = accr + (a * u - b * v);
          acci = acci + (a * v + b * u);
        }
      }
      double tr[kW], ti[kW];
      store(tr, accr);
      store(ti, acci);
      Br[static_cast<long>(c) * m + i] = (tr[0] + tr[1]) + (tr[2] + tr[3]);
      Bi[static_cast<long>(c) * m + i] = (ti[0] + ti[1]) + (ti[2] + ti[3]);
    }
  }
}

void cholesky_solve(int n, int r, const double* Lr, const double* Li, const double* inv_diag, double* Xr, double* Xi) {
  // Columns of L (forward) and rows of L^H (backward) are loaded once for all r right-hand sides.
  for (int k = 0; k < n; ++k) {  // L y = x: x_i -= L_ik y_k for i > k
    const double* lr = Lr + static_cast<long>(k) * n;
    const double* li = Li + static_cast<long>(k) * n;
    for (int c = 0; c < r; ++c) {
      double* xr = Xr + static_cast<long>(c) * n;
      double* xi = Xi + static_cast<long>(c) * n;
      const double yr = xr[k] * inv_diag[k], yi = xi[k] * inv_diag[k];
      xr[k] = yr;
      xi[k] = yi;
      const v4 vyr = set1(yr), vyi = set1(yi);
      for (int i = k + 1; i < n; i += kW) {
        const int w = n - i < kW ? n - i : kW;
        const v4 a = load_n(lr + i, w), b = load_n(li + i, w);
        store_n(xr + i, load_n(xr + i, w) - (a * vyr - b * vyi), w);
        store_n(xi + i, load_n(xi + i, w) - (a * vyi + b * vyr), w);
      }
    }
  }
  for (int i = n - 1; i >= 0; --i) {  // L^H x = y: x_i = (y_i - sum_{k>i} conj(L_ki) x_k) / L_ii
    const double* lr = Lr + static_cast<long>(i) * n;
    const double* li = Li + static_cast<long>(i) * n;
    for (int c = 0; c < r; ++c) {
      double* xr = Xr + static_cast<long>(c) * n;
      double* xi = Xi + static_cast<long>(c) * n;
      v4 ar = set1(0.0), ai = set1(0.0);
      for (int k = i + 1; k < n; k += kW) {
        const int w = n - k < kW ? n - k : kW;
        const v4 a = load_n(lr + k, w), b = load_n(li + k, w), u = load_n(xr + k, w), v = load_n(xi + k, w);
        ar = ar + (a * u + b * v);
        ai = ai + (a * v - b * u);
      }
      double tr[kW], ti[kW];
      store(tr, ar);
      store(ti, ai);
      xr[i] = (xr[i] - ((tr[0] + tr[1]) + (tr[2] + tr[3]))) * inv_diag[i];
      xi[i] = (xi[i] - ((ti[0] + ti[1]) + (ti[2] + ti[3]))) * inv_diag[i];
    }
  }
}

void adjoint_times(int m, int n, int r, const double* Ar, const double* Ai, const double* Br, const double* Bi, double* Xr,
                   double* Xi) {
  for (int i = 0; i < m; ++i) {
    const double *ar = Ar + i * n, *ai = Ai + i * n;
    for (int c = 0; c < r; ++c) {
      const v4 br = set1(Br[c * m + i]), bi = set1(Bi[c * m + i]);
      double* xr = Xr + c * n;
      double* xi = Xi + c * n;
      for (int k = 0; k < n; k += kW) {
        const int w = n - k < kW ? n - k : kW;
        const v4 a = load_n(ar + k, w), b = load_n(ai + k, w);
        store_n(xr + k, load_n(xr + k, w) + (a * br + b * bi), w);
        store_n(xi + k, load_n(xi + k, w) + (a * bi - b * br), w);
      }
    }
  }
}

namespace {
/// Scales column j below the diagonal by 1/L_jj after taking the square root of the pivot.
/// @return false if the pivot is not positive.
inline bool factor_column(int n, int j, double* Gr, double* Gi, double* inv_diag) {
  double* cr = Gr + static_cast<long>(j) * n;
  double* ci = Gi + static_cast<long>(j) * n;
  const double d = cr[j];
  if (!(d > 0.0)) return false;
  const double ljj = __builtin_sqrt(d);
  const double inv = 1.0 / ljj;
  inv_diag[j] = inv;
  cr[j] = ljj;
  ci[j] = 0.0;
  for (int i = j + 1; i < n; ++i) {
    cr[i] *= inv;
    ci[i] *= inv;
  }
  return true;
}
}  // namespace

bool cholesky(int n, double* Gr, double* Gi, double* inv_diag) {
  // Right-looking Cholesky (Golub & Van Loan Alg. 4.2.2) two columns at a time: column j is factored and
  // applied to column j + 1, column j + 1 is factored, then both update the trailing columns in one pass
  // (a rank-2 update: half the loads and stores of two rank-1 passes).
  int j = 0;
  for (; j + 1 < n; j += 2) {
    if (!factor_column(n, j, Gr, Gi, inv_diag)) return false;
    const double *c0r = Gr + static_cast<long>(j) * n, *c0i = Gi + static_cast<long>(j) * n;
    double *c1r = Gr + static_cast<long>(j + 1) * n, *c1i = Gi + static_cast<long>(j + 1) * n;
    {
      const double fr = c0r[j + 1], fi = c0i[j + 1];
      for (int i = j + 1; i < n; ++i) {
        c1r[i] -= c0r[i] * fr + c0i[i] * fi;
        c1i[i] -= c0i[i] * fr - c0r[i] * fi;
      }
    }
    if (!factor_column(n, j + 1, Gr, Gi, inv_diag)) return false;
    for (int k = j + 2; k < n; ++k) {
      const v4 f0r = set1(c0r[k]), f0i = set1(c0i[k]), f1r = set1(c1r[k]), f1i = set1(c1i[k]);
      double* kr = Gr + static_cast<long>(k) * n;
      double* ki = Gi + static_cast<long>(k) * n;
      for (int i = k; i < n; i += kW) {
        const int c = n - i < kW ? n - i : kW;
        const v4 l0r = load_n(c0r + i, c), l0i = load_n(c0i + i, c), l1r = load_n(c1r + i, c), l1i = load_n(c1i + i, c);
        store_n(kr + i, load_n(kr + i, c) - ((l0r * f0r + l0i * f0i) + (l1r * f1r + l1i * f1i)), c);
        store_n(ki + i, load_n(ki + i, c) - ((l0i * f0r - l0r * f0i) + (l1i * f1r - l1r * f1i)), c);
      }
    }
  }
  if (j < n && !factor_column(n, j, Gr, Gi, inv_diag)) return false;
  return true;
}

void complex_exp(int n, const double* a, const double* b, double* re, double* im) {
  for (int k = 0; k < n; k += kW) {
    const int c = n - k < kW ? n - k : kW;
    const v4 e = _ZGVdN4v_exp(load_n(a + k, c)), y = load_n(b + k, c);
    store_n(re + k, e * _ZGVdN4v_cos(y), c);
    store_n(im + k, e * _ZGVdN4v_sin(y), c);
  }
}

}  // namespace avx2
}  // namespace detail
}  // namespace driftstrip
