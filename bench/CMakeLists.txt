# Speed is measured here with Google Benchmark, never in timed tests.
add_executable(bench_geometry geometry_bench.cpp)
target_link_libraries(bench_geometry PRIVATE geometry_core geometry_io geometry_cgal benchmark::benchmark)
target_compile_definitions(bench_geometry PRIVATE DRIFTSTRIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_solver solver_bench.cpp)
target_link_libraries(bench_solver PRIVATE seakeeping_pipeline geometry_io benchmark::benchmark)
target_compile_definitions(bench_solver PRIVATE DRIFTSTRIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Section BEM kernels: whole solves, the geometry / wave / solve split, and cached sweeps.
add_executable(bench_section_bem section_bem_bench.cpp)
target_include_directories(bench_section_bem PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench_section_bem PRIVATE solver benchmark::benchmark)
