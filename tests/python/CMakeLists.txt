# The tests of the vsclab Python package (python/, docs/python.md): the pytest suite and the
# example notebook executed, each one CTest test. They import the package of the build tree
# (build/python) with the interpreter the module was built for, and run the CLI of the build.
set(vsclab_python_env
  "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
  "VSCLAB_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "VSCLAB_CLI=$<TARGET_FILE:vsclab>"
  "MPLBACKEND=Agg"
  "PYDEVD_DISABLE_FILE_VALIDATION=1")  # the kernel's debugger: no warning about frozen modules
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest"
                RESULT_VARIABLE vsclab_no_pytest OUTPUT_QUIET ERROR_QUIET)
if(vsclab_no_pytest EQUAL 0)
  # -p no:cacheprovider: nothing written into the source tree.
  add_test(NAME Python.Pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}
           WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  set_tests_properties(Python.Pytest PROPERTIES ENVIRONMENT "${vsclab_python_env}" TIMEOUT 300)
else()
  message(STATUS "vsclab: Python tests off (${Python3_EXECUTABLE} has no pytest; Debian: python3-pytest)")
endif()
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import nbclient, nbformat, ipykernel"
                RESULT_VARIABLE vsclab_no_nbclient OUTPUT_QUIET ERROR_QUIET)
if(vsclab_no_nbclient EQUAL 0)
  add_test(NAME Python.NotebookPantograph
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_notebook.py
                   ${PROJECT_SOURCE_DIR}/examples/python/pantograph.ipynb
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(Python.NotebookPantograph PROPERTIES
    ENVIRONMENT "${vsclab_python_env}" TIMEOUT 300)
else()
  message(STATUS "vsclab: notebook test off (Debian: python3-nbclient python3-ipykernel)")
endif()
