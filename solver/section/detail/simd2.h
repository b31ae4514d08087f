// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: a minimal two-lane double vector for the dense kernels of section_bem.cpp. SSE2 (baseline on
// x86-64, no -march needed) or a plain two-double fallback; both give identical IEEE results (no FMA), so
// results do not depend on which one is compiled. V1 has the same interface for loop tails.
#pragma once

#if defined(__SSE2__) || defined(_M_X64)
#include <emmintrin.h>
#define DRIFTSTRIP_HAVE_SSE2 1
#endif

namespace driftstrip {
namespace detail {

#ifdef DRIFTSTRIP_HAVE_SSE2
struct V2 {
  __m128d v;
  static constexpr int kWidth = 2;
  static V2 load(const double* p) { return {_mm_loadu_pd(p)}; }
  static V2 set1(double x) { return {_mm_set1_pd(x)}; }
  void store(double* p) const { _mm_storeu_pd(p, v); }
  double sum() const { return _mm_cvtsd_f64(v) + _mm_cvtsd_f64(_mm_unpackhi_pd(v, v)); }
};
inline V2 operator+(V2 a, V2 b) { return {_mm_add_pd(a.v, b.v)}; }
inline V2 operator-(V2 a, V2 b) { return {_mm_sub_pd(a.v, b.v)}; }
inline V2 operator*(V2 a, V2 b) { return {_mm_mul_pd(a.v, b.v)}; }
#else
struct V2 {
  double a, b;
  static constexpr int kWidth = 2;
  static V2 load(const double* p) { return {p[0], p[1]}; }
  static V2 set1(double x) { return {x, x}; }
  void store(double* p) const {
    p[0] = a;
    p[1] = b;
  }
  double sum() const { return a + b; }
};
inline V2 operator+(V2 x, V2 y) { return {x.a + y.a, x.b + y.b}; }
inline V2 operator-(V2 x, V2 y) { return {x.a - y.a, x.b - y.b}; }
inline V2 operator*(V2 x, V2 y) { return {x.a * y.a, x.b * y.b}; }
#endif

/// One lane, same interface as V2 (loop tails).
struct V1 {
  double v;
  static constexpr int kWidth = 1;
  static V1 load(const double* p) { return {*p}; }
  static V1 set1(double x) { return {x}; }
  void store(double* p) const { *p = v; }
  double sum() const { return v; }
};
inline V1 operator+(V1 a, V1 b) { return {a.v + b.v}; }
inline V1 operator-(V1 a, V1 b) { return {a.v - b.v}; }
inline V1 operator*(V1 a, V1 b) { return {a.v * b.v}; }

/// Runs body.template operator()<V>(k) over [begin, end): V2 on pairs, V1 on the last odd element.
template <class Body>
inline void for_lanes(int begin, int end, Body&& body) {
  int k = begin;
  for (; k + 2 <= end; k += 2) body(V2{}, k);
  if (k < end) body(V1{}, k);
}

}  // namespace detail
}  // namespace driftstrip
