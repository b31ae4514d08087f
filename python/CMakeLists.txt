# The Python extension module driftstrip._driftstrip (pybind11) and the pure-Python package around it
# (driftstrip/__init__.py: to_xarray, to_netcdf), assembled in ${CMAKE_BINARY_DIR}/python so that
# PYTHONPATH=build/python (or the .pth file scripts/setup.sh installs) makes `import driftstrip` work.
find_package(pybind11 CONFIG REQUIRED)
pybind11_add_module(_driftstrip NO_EXTRAS driftstrip_module.cpp)  # NO_EXTRAS: no LTO (its serial-link notes)
target_include_directories(_driftstrip PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(_driftstrip PRIVATE driftstrip_app seakeeping_pipeline)
set(DRIFTSTRIP_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/driftstrip)
set_target_properties(_driftstrip PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${DRIFTSTRIP_PYTHON_DIR})
file(GLOB DRIFTSTRIP_PY_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/driftstrip/*.py)
foreach(f ${DRIFTSTRIP_PY_SOURCES})
  get_filename_component(n ${f} NAME)
  configure_file(${f} ${DRIFTSTRIP_PYTHON_DIR}/${n} COPYONLY)
endforeach()
