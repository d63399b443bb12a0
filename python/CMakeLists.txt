# The `vsclab` Python package (docs/python.md): the extension module vsclab._vsclab (pybind11,
# linking the static libraries, which are position-independent) and the pure-Python layer of
# python/vsclab/. In the build tree the package is build/python/vsclab (PYTHONPATH=build/python);
# `cmake --install` puts it in <prefix>/lib/python3/dist-packages, where Debian's python3 looks.

# The pybind11 CMake package (Debian: pybind11-dev) finds Python itself with the new FindPython
# (PYBIND11_FINDPYTHON): Python3_EXECUTABLE selects the interpreter.
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "vsclab: Python module OFF (pybind11 not found; Debian: pybind11-dev)")
  return()
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy QUIET)
if(NOT Python3_NumPy_FOUND)
  message(STATUS "vsclab: Python module OFF (${Python3_EXECUTABLE} has no NumPy; Debian: "
                 "python3-numpy, or -DPython3_EXECUTABLE=/usr/bin/python3)")
  return()
endif()
message(STATUS "vsclab: Python module ON (${Python3_EXECUTABLE}, Python ${Python3_VERSION}, "
               "NumPy ${Python3_NumPy_VERSION}, pybind11 ${pybind11_VERSION}${vsclab_python_note})")

# Binding units kept small (each pybind11 unit is slow to compile); pybind11's templates stay in
# them, out of the headers other code includes.
pybind11_add_module(vsclab_python MODULE
  src/module.cpp
  src/bind_catalog.cpp
  src/bind_study.cpp
  src/bind_analysis.cpp
  src/interruptible.cpp
  src/study_handle.cpp)
set_target_properties(vsclab_python PROPERTIES OUTPUT_NAME _vsclab
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/vsclab)
vsclab_warnings(vsclab_python)
# The private headers of vsclab_studies (cli/catalog_listing.h, analyze/..., study/metric_set.h):
# the module is part of the project, built with it.
target_include_directories(vsclab_python PRIVATE ${PROJECT_SOURCE_DIR}/studies/src)
target_link_libraries(vsclab_python PRIVATE vsclab::studies fmt::fmt)

# The pure-Python part, copied next to the extension when it changes.
set(vsclab_py_sources __init__.py _toml.py results.py plotting.py)
set(vsclab_py_outputs "")
foreach(f ${vsclab_py_sources})
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/python/vsclab/${f}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/vsclab/${f}
            ${CMAKE_BINARY_DIR}/python/vsclab/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/vsclab/${f})
  list(APPEND vsclab_py_outputs ${CMAKE_BINARY_DIR}/python/vsclab/${f})
endforeach()
add_custom_target(vsclab_python_package ALL DEPENDS ${vsclab_py_outputs})
add_dependencies(vsclab_python vsclab_python_package)

set(VSCLAB_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where `cmake --install` puts the vsclab Python package, relative to the prefix")
install(TARGETS vsclab_python LIBRARY DESTINATION ${VSCLAB_PYTHON_INSTALL_DIR}/vsclab)
install(FILES ${vsclab_py_outputs} DESTINATION ${VSCLAB_PYTHON_INSTALL_DIR}/vsclab)
set(VSCLAB_PYTHON_BUILT ON PARENT_SCOPE)
