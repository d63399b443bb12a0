#pragma once
/// \file bindings.h
/// The parts of the `vsclab._vsclab` extension module, one per binding unit (pybind11 units are
/// slow to compile: they are kept small, and this header includes no pybind11).

namespace pybind11 {
class module_;
}

namespace vsclab::python {

void bind_catalog(pybind11::module_& m);   ///< list, describe (bind_catalog.cpp)
void bind_study(pybind11::module_& m);     ///< loading and running studies (bind_study.cpp)
void bind_analysis(pybind11::module_& m);  ///< analyze and tune (bind_analysis.cpp)
/// controllers written in Python and their registration (bind_controller.cpp)
void bind_controller(pybind11::module_& m);

}  // namespace vsclab::python
