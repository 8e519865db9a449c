# The Python package `sketchbench` (docs/python.md): the SketchBench filters as
# VTK objects and the methods as functions over NumPy arrays, for Debian's
# python3 (/usr/bin/python3, which python3-vtk9 and python3-numpy serve).
# pybind11 from Debian; VTK objects cross the boundary through VTK's own
# Python wrapping (VTK::WrappingPythonCore, vtkPythonUtil), so a filter made
# here connects to any `vtk` object.
#
# The package is assembled in ${CMAKE_BINARY_DIR}/python/sketchbench: the
# compiled _sketchbench module beside the pure-Python files of
# workbench/python/sketchbench. `./run python` puts ${CMAKE_BINARY_DIR}/python
# on PYTHONPATH.
# Python3 and pybind11 are found in cmake/SbDependencies.cmake (before VTK).
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(WARNING "sketchbench Python package not built: needs python3-dev and pybind11-dev (./run setup installs them)")
  return()
endif()

set(SB_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "where the sketchbench Python package is assembled")

pybind11_add_module(_sketchbench MODULE
  module.cpp
  bind_geometry.cpp
  bind_descriptors.cpp
  bind_modelling.cpp
  bind_filters.cpp)
target_link_libraries(_sketchbench PRIVATE sb_evaluation VTK::WrappingPythonCore VTK::CommonExecutionModel)
sb_warnings(_sketchbench)
# pybind11's Eigen caster, inlined into every binding, trips GCC 12's -Wmaybe-uninitialized (a false positive).
target_compile_options(_sketchbench PRIVATE -Wno-maybe-uninitialized)
vtk_module_autoinit(TARGETS _sketchbench MODULES ${SB_VTK_AUTOINIT_MODULES})
set_target_properties(_sketchbench PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SB_PYTHON_DIR}/sketchbench)

# The pure-Python part, copied beside the module on every build.
file(GLOB SB_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sketchbench/*.py)
set(SB_PYTHON_COPIED)
foreach(src ${SB_PYTHON_SOURCES})
  get_filename_component(name ${src} NAME)
  add_custom_command(OUTPUT ${SB_PYTHON_DIR}/sketchbench/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src} ${SB_PYTHON_DIR}/sketchbench/${name}
                     DEPENDS ${src} COMMENT "sketchbench/${name}")
  list(APPEND SB_PYTHON_COPIED ${SB_PYTHON_DIR}/sketchbench/${name})
endforeach()
add_custom_target(sb_python_package ALL DEPENDS ${SB_PYTHON_COPIED} _sketchbench)
