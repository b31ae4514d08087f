# Tests mirror the source tree: tests/geometry/<module>_test.cpp tests geometry/<module>.cpp.
include(GoogleTest)
set(DRIFTSTRIP_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "the shared/ folder beside the project (hull data)")

function(driftstrip_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    DRIFTSTRIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    DRIFTSTRIP_SHARED_DIR="${DRIFTSTRIP_SHARED_DIR}"
    DRIFTSTRIP_EXE="$<TARGET_FILE:driftstrip>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

driftstrip_test(geometry_tests
  geometry/design_frame_test.cpp
  geometry/hydrostatics_test.cpp
  geometry/loft_test.cpp
  geometry/mesh_check_test.cpp
  geometry/mesh_io_test.cpp
  geometry/offset_table_test.cpp
  geometry/polyline_test.cpp
  geometry/slicing_test.cpp)
target_link_libraries(geometry_tests PRIVATE geometry_core geometry_io geometry_cgal)

driftstrip_test(app_tests apps/cli_test.cpp apps/html_report_test.cpp)
add_dependencies(app_tests driftstrip)
target_link_libraries(app_tests PRIVATE driftstrip_app ZLIB::ZLIB)

driftstrip_test(fuzz_corpus_tests fuzz/corpus_test.cpp)
target_link_libraries(fuzz_corpus_tests PRIVATE driftstrip_case geometry_core)

driftstrip_test(solver_tests
  solver/section/complex_expint_test.cpp
  solver/section/green2d_test.cpp
  solver/section/green_function_test.cpp
  solver/section/section_bem_test.cpp
  solver/section/cross_flow_section_test.cpp
  solver/section/uniform_stream_green_test.cpp
  solver/section/section_panels_test.cpp
  solver/strip/strip_test.cpp
  solver/strip/mean_wave_forces_test.cpp
  solver/motions/motions_test.cpp
  solver/motions/ikeda_roll_damping_test.cpp
  solver/motions/simplified_ikeda_test.cpp
  solver/motions/fixed_point_test.cpp
  solver/seakeeping/seakeeping_test.cpp
  solver/waves/spectrum_test.cpp
  solver/waves/response_statistics_test.cpp)
target_link_libraries(solver_tests PRIVATE solver geometry_io geometry_cgal)

driftstrip_test(pipeline_tests solver/pipeline/seakeeping_case_test.cpp solver/pipeline/seaway_statistics_test.cpp
  solver/pipeline/wigley_validation_test.cpp solver/pipeline/operability_test.cpp
  solver/pipeline/equilibrium_test.cpp solver/seakeeping/tau_strip_test.cpp)
target_link_libraries(pipeline_tests PRIVATE seakeeping_pipeline geometry_io)

# The Python module (python/): pytest through ctest, with the module on PYTHONPATH.
if(DRIFTSTRIP_BUILD_PYTHON)
  add_test(NAME Python.driftstrip COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(Python.driftstrip PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;DRIFTSTRIP_SOURCE_DIR=${PROJECT_SOURCE_DIR};DRIFTSTRIP_EXE=$<TARGET_FILE:driftstrip>"
    TIMEOUT 600)
endif()
