// SPDX-License-Identifier: GPL-3.0-or-later
// Section BEM and the strip-theory solve (issues: section hydrodynamics, motions, drift end to end).
#include <benchmark/benchmark.h>

#include "solver/motions/ikeda_roll_damping.h"

#include <cmath>

#include "solver/pipeline/seakeeping_case.h"
#include "solver/pipeline/seaway_statistics.h"
#include "geometry/hydrostatics.h"
#include "geometry/mesh_io.h"
#include "solver/section/cross_flow_section.h"
#include "solver/section/section_bem.h"
#include "solver/section/section_panels.h"

namespace {
using namespace driftstrip;

/// An SR108 station near midship at 10 degrees of drift, with n panels.
SectionGeometry sr108_station(int panels) {
  static const TriangleMesh mesh = load_mesh(std::string(DRIFTSTRIP_SOURCE_DIR) + "/meshes/sr108.stl").mesh;
  SlicingOptions o;
  o.drift_deg = 10;
  o.waterline_z_m = 9.5;
  o.stations = 24;
  static const OffsetTable t = slice_hull(mesh, o);
  return station_geometry(t.stations[12], panels);
}

/// One section at one frequency: three radiation modes plus diffraction (both beam directions
/// share the factorisation).
void BM_SectionSolve(benchmark::State& state) {
  const SectionGeometry g = sr108_station(static_cast<int>(state.range(0)));
  BemOptions opt;
  int n = 0;
  for (const auto& p : g.pieces) n += static_cast<int>(p.points.size()) - 1;
  for (auto _ : state) benchmark::DoNotOptimize(solve_section(g, 0.8, opt).radiation.added_mass(1, 1));
  state.counters["panels"] = n;
}
BENCHMARK(BM_SectionSolve)->Arg(40)->Arg(80)->Unit(benchmark::kMicrosecond);

void BM_SectionRadiationOnly(benchmark::State& state) {
  const SectionGeometry g = sr108_station(static_cast<int>(state.range(0)));
  BemOptions opt;
  for (auto _ : state) benchmark::DoNotOptimize(solve_radiation(g, 0.8, opt).added_mass(1, 1));
}
BENCHMARK(BM_SectionRadiationOnly)->Arg(40)->Arg(80)->Unit(benchmark::kMicrosecond);

/// Issue 18: the same section in a cross-flow of 1 m/s (the tau method's section problem): radiation and one
/// oblique wave's diffraction in one system, against BM_SectionSolve's still-water solve.
void BM_CrossFlowSectionSolve(benchmark::State& state) {
  const SectionGeometry g = sr108_station(static_cast<int>(state.range(0)));
  BemOptions opt;
  const std::vector<CrossFlowIncidentWave> wave{{0.8 * 0.8 / 9.81, 0.5, 0.8}};
  for (auto _ : state) benchmark::DoNotOptimize(solve_cross_flow_radiation(g, 0.8, 1.0, opt, wave).added_mass(1, 1));
}
BENCHMARK(BM_CrossFlowSectionSolve)->Arg(40)->Arg(80)->Unit(benchmark::kMicrosecond);

/// The SR108 case of the library pipeline (meshes/sr108.stl at T 9.5 m, VERES mass data) with `panels`.
SeakeepingCase sr108_case(int panels) {
  SeakeepingCase sc;
  sc.mesh = load_mesh(std::string(DRIFTSTRIP_SOURCE_DIR) + "/meshes/sr108.stl").mesh;
  sc.waterline_z_m = 9.5;
  const Hydrostatics h = compute_hydrostatics(*sc.mesh, 9.5);
  sc.hydro_hull = hydrostatic_data(h, 1025, 9.81);
  sc.mass_hull = mass_from_gyradii(1025 * h.volume_m3, Eigen::Vector3d(h.center_of_buoyancy_m.x(), 0, 9.55 - 9.5),
                                   Eigen::Vector3d(8.331, 42.0, 42.0), Eigen::Vector3d::Zero());
  sc.lpp_m = 175;
  sc.sections.panels = panels;
  sc.roll_damping = std::make_shared<FractionOfCriticalRollDamping>(0.05);
  return sc;
}

const SeakeepingCase& sr108(int panels) {
  static const SeakeepingCase c40 = sr108_case(40), c60 = sr108_case(60);
  return panels == 40 ? c40 : c60;
}

double omega_of(double r) { return std::sqrt(9.81 * 2 * M_PI / (r * 175.0)); }

/// Issue "motions": SR108, 24 stations, 31 wave lengths, 5 headings, one speed, one core.
/// stage 0: slicing and set-up only (make_problem + SeakeepingSolver); 1: + the section solves on the
/// frequency grid (precompute); 2: the whole solve (+ strip integration and equations of motion for the
/// 155 conditions); 3: the strip integration and equations of motion alone (stages 0 and 1 untimed).
/// Second argument: panels per station.
void BM_Sr108_24st_31wl_5head_1speed(benchmark::State& state) {
  const SeakeepingCase& c = sr108(static_cast<int>(state.range(1)));
  const int stage = static_cast<int>(state.range(0));
  const double U = 0.275 * std::sqrt(9.81 * 175);
  for (auto _ : state) {
    if (stage == 3) state.PauseTiming();
    SeakeepingSolver s(make_problem(c, 0.0));
    if (stage == 0) {
      benchmark::DoNotOptimize(s.section_solves());
      continue;
    }
    std::vector<double> we;
    for (double chi : {180.0, 150.0, 120.0, 90.0, 60.0})
      for (int i = 0; i < 31; ++i)
        we.push_back(make_wave_condition(omega_of(0.3 + 0.09 * i), U, chi * M_PI / 180, 9.81).omega_e_rad_s);
    s.precompute(we, 1);
    if (stage == 3) state.ResumeTiming();
    if (stage >= 2) {
      double sum = 0;
      for (double chi : {180.0, 150.0, 120.0, 90.0, 60.0})
        for (int i = 0; i < 31; ++i) sum += std::abs(s.solve(U, chi, omega_of(0.3 + 0.09 * i)).motion_travel(1));
      benchmark::DoNotOptimize(sum);
    }
    state.counters["section_solves"] = s.section_solves();
  }
}
BENCHMARK(BM_Sr108_24st_31wl_5head_1speed)->ArgsProduct({{0, 1, 2, 3}, {40, 60}})->Unit(benchmark::kMillisecond);

/// The strip integration and equations of motion of the issue-5 case alone (40 panels): the 155 conditions
/// once untimed (section solves and the interpolated sections cached), then timed again.
void BM_Sr108StripAndMotions155(benchmark::State& state) {
  const SeakeepingCase& c = sr108(40);
  const double U = 0.275 * std::sqrt(9.81 * 175);
  SeakeepingSolver s(make_problem(c, 0.0));
  std::vector<double> we;
  for (double chi : {180.0, 150.0, 120.0, 90.0, 60.0})
    for (int i = 0; i < 31; ++i) we.push_back(make_wave_condition(omega_of(0.3 + 0.09 * i), U, chi * M_PI / 180, 9.81).omega_e_rad_s);
  s.precompute(we, 1);
  auto sweep = [&] {
    double sum = 0;
    for (double chi : {180.0, 150.0, 120.0, 90.0, 60.0})
      for (int i = 0; i < 31; ++i) sum += std::abs(s.solve(U, chi, omega_of(0.3 + 0.09 * i)).motion_travel(1));
    return sum;
  };
  sweep();
  for (auto _ : state) benchmark::DoNotOptimize(sweep());
}
BENCHMARK(BM_Sr108StripAndMotions155)->Unit(benchmark::kMillisecond);

/// Issue "drift end to end": the whole example (3 drift angles x 2 headings x 2 speeds x 28 wave
/// lengths) on one core, without the output files.
void BM_Sr108DriftExample(benchmark::State& state) {
  const SeakeepingCase& c = sr108(60);
  for (auto _ : state) {
    long solves = 0;
    for (double beta : {0.0, 5.0, 10.0}) {
      SeakeepingSolver s(make_problem(c, beta));
      std::vector<double> we;
      for (double fn : {0.15, 0.275})
        for (double chi : {180.0, 90.0})
          for (int i = 0; i < 28; ++i)
            we.push_back(
                make_wave_condition(omega_of(0.3 + 0.1 * i), fn * std::sqrt(9.81 * 175), chi * M_PI / 180, 9.81).omega_e_rad_s);
      s.precompute(we, 1);
      for (double fn : {0.15, 0.275})
        for (double chi : {180.0, 90.0})
          for (int i = 0; i < 28; ++i)
            benchmark::DoNotOptimize(s.solve(fn * std::sqrt(9.81 * 175), chi, omega_of(0.3 + 0.1 * i)).solved);
      solves += s.section_solves();
    }
    state.counters["section_solves"] = solves;
  }
}
BENCHMARK(BM_Sr108DriftExample)->Unit(benchmark::kMillisecond);

/// The example of scripts/run.sh through the library pipeline as `driftstrip solve` runs it (solve_case: the
/// cuts, the natural periods from the hull's own sections, the 3 x 2 x 2 x 48 waves into the results table),
/// one core, without the output files.
void BM_Sr108ExampleSolveCase(benchmark::State& state) {
  SeakeepingCase c = sr108(60);
  c.drift_deg = {0.0, 5.0, 10.0};
  c.heading_deg = {180.0, 90.0};
  c.speed_m_s = {0.15 * std::sqrt(9.81 * 175), 0.275 * std::sqrt(9.81 * 175)};
  c.omega_rad_s.clear();
  for (int i = 0; i < 48; ++i) c.omega_rad_s.push_back(omega_of(0.3 + (5.0 - 0.3) * i / 47));
  if (state.range(0) == 1) {
    // Ikeda's roll damping from the hull's own cut, the roll amplitude iterated per wave in 1 m waves (issue 13's
    // budget: under 10 % on top of the fraction model, arg 0)
    const OffsetTable own = make_problem(c, 0.0).table;
    c.roll_damping = std::make_shared<IkedaRollDamping>(ikeda_hull_from_table(own, 175, c.mass_hull.cog_m.z(), c.fluid));
    c.roll_amplitude.wave_amplitude_m = 1.0;
  }
  // arg 2: the fraction model without the sections' beam-sea far field (what it costs: arg 0 against 2)
  if (state.range(0) == 2) c.sections.beam_sea_drift_forces = false;
  // arg 3: the same case by the tau method (issue 18: its run time against the ASM's, arg 0)
  if (state.range(0) == 3) c.drift_method = DriftMethod::Tau;
  for (auto _ : state) benchmark::DoNotOptimize(solve_case(c).size());
}
BENCHMARK(BM_Sr108ExampleSolveCase)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond);

/// Issue 14's budget: the statistics of a finished solve, 24 headings x 3 speeds x 3 drift angles x 48 waves, in 10
/// short-crested sea states (cos-2s, s = 8) with two points (every motion at G in both frames and the 7 quantities of
/// each point), from results filled with arbitrary transfer functions (the statistics do not care what they are).
void BM_SeawayStatistics(benchmark::State& state) {
  SeakeepingResults r;
  r.drift_deg = {0.0, 5.0, 10.0};
  r.speed_m_s = {0.0, 4.0, 8.0};
  for (int h = 0; h < 24; ++h) r.heading_deg.push_back(15.0 * h);
  for (int i = 0; i < 48; ++i) r.omega_rad_s.push_back(0.2 + 0.03 * i);
  r.allocate();
  for (std::size_t d = 0; d < 3; ++d) {
    DriftResult dr;
    dr.drift_deg = r.drift_deg[d];
    dr.table.drift_deg = r.drift_deg[d];
    dr.mass_travel.cog_m = Eigen::Vector3d(-2.0, 0.0, 1.0);
    r.drifts.push_back(dr);
    for (std::size_t s = 0; s < 3; ++s)
      for (std::size_t h = 0; h < 24; ++h)
        for (std::size_t w = 0; w < 48; ++w) {
          ConditionResult& c = r.at(d, s, h, w);
          c.solved = true;
          c.heading_deg = r.heading_deg[h];
          c.omega_e_rad_s = std::abs(encounter_frequency(r.omega_rad_s[w], r.speed_m_s[s], r.heading_deg[h] * M_PI / 180, Fluid{}));
          c.wave_number_1_m = r.omega_rad_s[w] * r.omega_rad_s[w] / 9.81;
          for (int j = 0; j < 5; ++j) c.motion_travel(j) = c.motion_hull(j) = std::complex<double>(0.3 + 0.1 * j, 0.01 * w);
        }
  }
  std::vector<Seaway> seas;
  for (int q = 0; q < 10; ++q) {
    Seaway sea;
    sea.spectrum = std::make_shared<Jonswap>(3.0 + 0.3 * q, 8.0 + 0.6 * q, 3.3);
    sea.spreading = std::make_shared<Cos2sSpreading>(8.0);
    sea.main_heading_deg = 15.0 * (2 * q % 24);
    seas.push_back(sea);
  }
  const std::vector<ResponsePoint> points{{"bridge", Eigen::Vector3d(-65, 0, 18)}, {"bow", Eigen::Vector3d(85, 0, 8)}};
  for (auto _ : state) benchmark::DoNotOptimize(seaway_statistics(r, seas, Fluid{}, nullptr, points).size());
}
BENCHMARK(BM_SeawayStatistics)->Unit(benchmark::kMillisecond);

}  // namespace
BENCHMARK_MAIN();
