// SPDX-License-Identifier: GPL-3.0-or-later
// Google Benchmark of the section panel method: one section at one frequency (solve_section: 3 radiation
// modes + 2 diffraction problems), its split into influence assembly and linear solve, and a 40-frequency
// sweep with the cached geometry (SectionSolver). K R = 1 for the single-frequency cases (M = 4 lid points).
// Run: ./build/section_bem_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// (the machine is shared: read the CPU column, medians).
#include "bench/bench_sections.h"
#include "solver/section/detail/dense_kernels.h"
#include "solver/section/detail/panel_rows.h"
#include "solver/section/green2d.h"

#include <benchmark/benchmark.h>

#include <cstdint>
#include <string>

using namespace driftstrip;

namespace {
SectionGeometry geometry(int kind, int n) { return kind == 0 ? bench::semicircle(n) : bench::trapezoid(n); }
const char* kName[] = {"semicircle", "trapezoid"};
/// The geometry's name and the instruction set the panel kernels run with on this CPU.
std::string label(std::int64_t kind) { return std::string(kName[kind]) + " " + isa_name(resolve_isa(KernelIsa::kAutomatic)); }

void BM_solve_section(benchmark::State& st) {
  const SectionGeometry g = geometry(static_cast<int>(st.range(0)), static_cast<int>(st.range(1)));
  BemOptions o;
  const double omega = std::sqrt(o.g_m_s2);  // K = 1
  for (auto _ : st) benchmark::DoNotOptimize(solve_section(g, omega, o));
  st.SetLabel(label(st.range(0)));
}

/// The assembly of one solve_section call on its own: panels from the contour, then geometry_row and
/// wave_row for the N midpoints and M = 4 lid points (what SectionSolver does without its cache).
struct Assembly {
  detail::PolylineFrames f;
  std::vector<Eigen::Vector2d> rows;
  int N = 0, m = 0;
  explicit Assembly(const SectionGeometry& g) {
    const std::vector<Eigen::Vector2d>& P = g.pieces[0].points;
    std::vector<Eigen::Vector2d> normals;
    for (std::size_t i = 0; i + 1 < P.size(); ++i) {
      const Eigen::Vector2d t = P[i + 1] - P[i];
      normals.emplace_back(Eigen::Vector2d(t.y(), -t.x()) / t.norm());
      rows.push_back(0.5 * (P[i] + P[i + 1]));
    }
    N = static_cast<int>(rows.size());
    m = N + 1;
    for (int i = 0; i < 4; ++i) rows.emplace_back(P.front().x() + (i + 0.5) * (P.back().x() - P.front().x()) / 4, 0.0);
    f = detail::make_frames(P, normals);
  }
  std::vector<double> hl, am, sg, dg;
  void geometry() {
    hl.resize(rows.size() * m);
    am.resize(rows.size() * m);
    sg.resize(rows.size() * N);
    dg.resize(rows.size() * N);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      detail::geometry_row(f, rows[i], static_cast<int>(i) < N ? static_cast<int>(i) : -1, &hl[i * m], &am[i * m], &sg[i * N],
                           &dg[i * N]);
    }
  }
  void wave(double K, detail::SplitRows& A, detail::SplitRows& S) {
    const detail::PolylineWave w = detail::make_wave(f, K);
    A.resize(static_cast<int>(rows.size()), N);
    S.resize(static_cast<int>(rows.size()), N);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const int r = static_cast<int>(i);
      detail::wave_row(f, w, rows[i], &hl[i * m], &am[i * m], &sg[i * N], &dg[i * N], S.row_re(r), S.row_im(r), A.row_re(r),
                       A.row_im(r));
      if (r < N) A.row_re(r)[r] += 3.14159265358979323846;
    }
  }
};

void BM_assembly_geometry(benchmark::State& st) {
  Assembly a(geometry(static_cast<int>(st.range(0)), static_cast<int>(st.range(1))));
  for (auto _ : st) {
    a.geometry();
    benchmark::DoNotOptimize(a.sg.data());
  }
  st.SetLabel(label(st.range(0)));
}

void BM_assembly_wave(benchmark::State& st) {
  Assembly a(geometry(static_cast<int>(st.range(0)), static_cast<int>(st.range(1))));
  a.geometry();
  detail::SplitRows A, S;
  for (auto _ : st) {
    a.wave(1.0, A, S);
    benchmark::DoNotOptimize(A.re.data());
  }
  st.SetLabel(label(st.range(0)));
}

/// The least-squares solve of one call: B = S V (3 real + 2 complex columns), A^H A, A^H B, Cholesky, solves.
void BM_linear_solve(benchmark::State& st) {
  Assembly a(geometry(static_cast<int>(st.range(0)), static_cast<int>(st.range(1))));
  a.geometry();
  detail::SplitRows A, S;
  a.wave(1.0, A, S);
  detail::SplitCols V;
  V.resize(a.N, 5);
  for (int c = 0; c < 5; ++c) {
    for (int j = 0; j < a.N; ++j) {
      V.col_re(c)[j] = std::cos(0.3 * j + c);
      V.col_im(c)[j] = c < 3 ? 0.0 : std::sin(0.7 * j - c);
    }
  }
  std::vector<double> Gr, Gi, inv(a.N);
  detail::SplitCols B, X;
  for (auto _ : st) {
    detail::times(S, V, 3, B, a.f.isa);
    detail::normal_matrix(A, Gr, Gi, a.f.isa);
    detail::adjoint_times(A, B, X, a.f.isa);
    detail::cholesky_in_place(a.N, Gr.data(), Gi.data(), inv.data(), a.f.isa);
    detail::cholesky_solve(a.N, Gr.data(), Gi.data(), inv.data(), X, a.f.isa);
    benchmark::DoNotOptimize(X.re.data());
  }
  st.SetLabel(label(st.range(0)));
}

/// 40 frequencies omega* = 0.05 .. 2.0 (K R = 0.0025 .. 4, lid M = 4 .. 10): SectionSolver (geometry cached,
/// constructed once per sweep, inside the timing) against 40 independent solve_section calls.
void sweep(benchmark::State& st, bool cached) {
  const SectionGeometry g = geometry(static_cast<int>(st.range(0)), static_cast<int>(st.range(1)));
  BemOptions o;
  std::vector<double> omegas;
  for (int i = 1; i <= 40; ++i) omegas.push_back(0.05 * i * std::sqrt(o.g_m_s2));
  for (auto _ : st) {
    if (cached) {
      SectionSolver s(g, o);
      for (double w : omegas) benchmark::DoNotOptimize(s.solve(w));
    } else {
      for (double w : omegas) benchmark::DoNotOptimize(solve_section(g, w, o));
    }
  }
  st.counters["s_per_freq"] =
      benchmark::Counter(40.0, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  st.SetLabel(label(st.range(0)));
}
void BM_sweep40_cached(benchmark::State& st) { sweep(st, true); }
void BM_sweep40_uncached(benchmark::State& st) { sweep(st, false); }
}  // namespace

#define ARGS ArgsProduct({{0, 1}, {40, 80}})->Unit(benchmark::kMicrosecond)
BENCHMARK(BM_solve_section)->ARGS;
BENCHMARK(BM_assembly_geometry)->ARGS;
BENCHMARK(BM_assembly_wave)->ARGS;
BENCHMARK(BM_linear_solve)->ARGS;
BENCHMARK(BM_sweep40_cached)->ARGS;
BENCHMARK(BM_sweep40_uncached)->ARGS;
BENCHMARK_MAIN();
