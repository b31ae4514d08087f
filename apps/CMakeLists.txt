# The one program, `driftstrip`, with subcommands (CLI11). Only apps/ knows about files,
# options and progress output.
add_library(driftstrip_app STATIC
  cli_common.cpp
  cmd_mesh.cpp
  cmd_offsets.cpp
)
target_include_directories(driftstrip_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(driftstrip_app PUBLIC geometry_core geometry_io geometry_cgal
  CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)

add_executable(driftstrip driftstrip.cpp)
target_link_libraries(driftstrip PRIVATE driftstrip_app)
