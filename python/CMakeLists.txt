# The `vsclab` Python package (docs/python.md): the extension module vsclab._vsclab (pybind11,
# linking the static libraries, which are position-independent) and the pure-Python layer of
# python/vsclab/. In the build tree the package is build/python/vsclab (PYTHONPATH=build/python);
# `cmake --install` puts it in <prefix>/lib/python3/dist-packages, where Debian's python3 looks.

# Python first (Python3_EXECUTABLE, chosen in cmake/VsclabPython.cmake, selects the interpreter,
# and its headers come with it); pybind11's CMake package (Debian: pybind11-dev) then uses this
# Python3 instead of finding a Python of its own (which would be the first one on PATH).
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy QUIET)
if(NOT Python3_NumPy_FOUND OR NOT Python3_Development.Module_FOUND)
  message(STATUS "vsclab: Python module OFF (${Python3_EXECUTABLE}: no NumPy or no development "
                 "files; Debian: python3-numpy python3-dev, or -DPython3_EXECUTABLE=...)")
  return()
endif()
find_package(pybind11 2.10 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "vsclab: Python module OFF (pybind11 not found; Debian: pybind11-dev)")
  return()
endif()
message(STATUS "vsclab: Python module ON (${Python3_EXECUTABLE}, Python ${Python3_VERSION}, "
               "NumPy ${Python3_NumPy_VERSION}, pybind11 ${pybind11_VERSION}${vsclab_python_note})")

# Binding units kept small (each pybind11 unit is slow to compile); pybind11's templates stay in
# them, out of the headers other code includes. NO_EXTRAS: no link-time optimisation (GCC ran
# the module's LTO code generation serially at link time, after the units; the engine is in the
# static libraries, compiled without it) and no strip.
pybind11_add_module(vsclab_python MODULE NO_EXTRAS
  src/module.cpp
  src/bind_catalog.cpp
  src/bind_study.cpp
  src/bind_analysis.cpp
  src/bind_controller.cpp
  src/interruptible.cpp
  src/session_catalog.cpp
  src/study_handle.cpp)
set_target_properties(vsclab_python PROPERTIES OUTPUT_NAME _vsclab
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/vsclab)
vsclab_warnings(vsclab_python)
# The private headers of vsclab_studies (cli/catalog_listing.h, analyze/..., study/metric_set.h):
# the module is part of the project, built with it.
target_include_directories(vsclab_python PRIVATE ${PROJECT_SOURCE_DIR}/studies/src)
target_link_libraries(vsclab_python PRIVATE vsclab::studies fmt::fmt)

# The pure-Python part, copied next to the extension when it changes.
set(vsclab_py_sources __init__.py _toml.py results.py plotting.py controllers.py)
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
if(BUILD_SHARED_LIBS)  # the installed module finds the installed libraries
  file(RELATIVE_PATH vsclab_py_to_lib "/p/${VSCLAB_PYTHON_INSTALL_DIR}/vsclab"
       "/p/${CMAKE_INSTALL_LIBDIR}")
  set_target_properties(vsclab_python PROPERTIES INSTALL_RPATH "$ORIGIN/${vsclab_py_to_lib}")
endif()
install(TARGETS vsclab_python LIBRARY DESTINATION ${VSCLAB_PYTHON_INSTALL_DIR}/vsclab)
install(FILES ${vsclab_py_outputs} DESTINATION ${VSCLAB_PYTHON_INSTALL_DIR}/vsclab)
set(VSCLAB_PYTHON_BUILT ON PARENT_SCOPE)
