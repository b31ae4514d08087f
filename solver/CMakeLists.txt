# solver: Green function, section BEM, strip integration, motions. Eigen only; from geometry it
# takes the OffsetTable value type (and Hydrostatics for the restoring data), never a mesh.
# Folders after the physics: waves (fluid, dispersion, encounter), section (Green function, E1, panels, the
# section BEM and its kernels), strip (strip integration), motions (modes, frames, mass and restoring, roll
# damping, equations of motion), seakeeping (the solver of one drift angle). docs/architecture.md.
add_library(solver STATIC
  section/complex_expint.cpp
  section/green2d.cpp
  section/green_function.cpp
  section/section_bem.cpp
  section/cross_flow_section.cpp
  section/uniform_stream_green.cpp
  section/section_panels.cpp
  section/section_properties.cpp
  section/kernel_isa.cpp
  motions/modes.cpp
  strip/strip.cpp
  strip/station_hydrostatics.cpp
  strip/mean_wave_forces.cpp
  motions/motions.cpp
  motions/frames.cpp
  motions/roll_damping.cpp
  motions/fixed_point.cpp
  motions/ikeda_roll_damping.cpp
  motions/simplified_ikeda.cpp
  waves/spectrum.cpp
  waves/response_statistics.cpp
  seakeeping/seakeeping.cpp
  seakeeping/tau_strip.cpp
)
target_include_directories(solver PUBLIC ${PROJECT_SOURCE_DIR})

# 4-lane AVX2 + FMA panel kernels, compiled with those flags in their own translation unit only and chosen
# at run time when the CPU has them (resolve_isa), so that the binary runs on any x86-64 CPU and the
# ccache key stays exact (no -march=native). Off on other processors and compilers.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag("-mavx2 -mfma" DRIFTSTRIP_COMPILER_HAS_AVX2)
if(DRIFTSTRIP_COMPILER_HAS_AVX2 AND CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  target_sources(solver PRIVATE section/detail/green_kernels_avx2.cpp)
  set_source_files_properties(section/detail/green_kernels_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
  target_compile_definitions(solver PUBLIC DRIFTSTRIP_HAVE_AVX2_KERNELS=1)  # public: dense_kernels.h is inline
  target_link_libraries(solver PRIVATE mvec)  # glibc's vector exp/sin/cos (libc6-dev)
endif()
target_link_libraries(solver PUBLIC geometry_core Eigen3::Eigen Threads::Threads)
# Complex products and quotients without the C99 Annex G recovery of inf/NaN results (every operand here
# is finite and of moderate size; the recovery branch and the __muldc3 call cost a quarter of the strip
# integration). Results are unchanged for finite operands.
target_compile_options(solver PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-fcx-limited-range>)
