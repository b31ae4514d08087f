# geometry: meshes, hull checks, hydrostatics, lofting, rotation, slicing, offsets, SVG.
# CGAL is confined to geometry_cgal (mesh_check.cpp, slicing.cpp): each CGAL translation unit
# costs about 20 s and 1 GiB to compile, so nothing else includes a CGAL header.
add_library(geometry_core STATIC
  triangle_mesh.cpp
  hydrostatics.cpp
  loft.cpp
  wigley.cpp
  atomic_file.cpp
  mesh_writers.cpp
  offset_table.cpp
  segment_sweep.cpp
  design_frame.cpp
  polyline.cpp
  svg.cpp
)
target_include_directories(geometry_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(geometry_core PUBLIC Eigen3::Eigen)

add_library(geometry_io STATIC mesh_io.cpp)
target_link_libraries(geometry_io PUBLIC geometry_core PRIVATE assimp::assimp ZLIB::ZLIB)

add_library(geometry_cgal STATIC mesh_check.cpp slicing.cpp hull_loading.cpp)
target_link_libraries(geometry_cgal PUBLIC geometry_core geometry_io PRIVATE CGAL::CGAL)
# GCC 12's -Wmaybe-uninitialized fires inside Boost.Graph's adjacency_list as inlined by CGAL's slicer:
# a middle-end warning that the system-header rule does not silence, about code that is not ours.
set_source_files_properties(slicing.cpp mesh_check.cpp PROPERTIES COMPILE_OPTIONS "-Wno-maybe-uninitialized")
