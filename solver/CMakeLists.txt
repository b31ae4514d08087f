# solver: Green function, section BEM, strip integration, motions. Eigen only; from geometry it
# takes the OffsetTable value type (and Hydrostatics for the restoring data), never a mesh.
add_library(solver STATIC
  complex_expint.cpp
  green2d.cpp
  section_bem.cpp
  section_panels.cpp
  modes.cpp
  strip.cpp
  station_hydrostatics.cpp
  motions.cpp
  seakeeping.cpp
)
target_include_directories(solver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(solver PUBLIC geometry_core Eigen3::Eigen Threads::Threads)
