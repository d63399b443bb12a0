// The extension module vsclab._vsclab: the C++ side of the `vsclab` Python package
// (python/vsclab/__init__.py holds the Pythonic layer). docs/python.md.
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "vsclab/core/error.h"

namespace py = pybind11;

PYBIND11_MODULE(_vsclab, m) {
  m.doc() = "vsclab's C++ engine (use the `vsclab` package, not this module)";
  // Bad input (a study file, a dict, an override, a name): a ValueError that carries the
  // loader's message (file:line:col, key, value, rule).
  py::register_exception<vsclab::ConfigError>(m, "ConfigError", PyExc_ValueError);
  vsclab::python::bind_catalog(m);
  vsclab::python::bind_study(m);
  vsclab::python::bind_analysis(m);
  vsclab::python::bind_controller(m);
}
