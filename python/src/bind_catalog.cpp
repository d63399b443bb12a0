// vsclab.list() and vsclab.describe(): the registries of the built-in catalog, and the text of
// `vsclab list` / `vsclab describe`.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>

#include "bindings.h"
#include "cli/catalog_listing.h"
#include "session_catalog.h"

namespace py = pybind11;

namespace vsclab::python {
namespace {

template <class R>
py::dict entries(const R& reg) {
  py::dict d;
  for (const auto& [name, e] : reg.entries()) d[name.c_str()] = e.description;
  return d;
}

/// Every registry: {kind: {name: one-line description}}, in `vsclab list`'s order.
py::dict components() {
  const std::shared_ptr<const Catalog> keep = session_catalog();
  const Catalog& c = *keep;
  py::dict d;
  d["plants"] = entries(c.plants);
  d["actuators"] = entries(c.actuators);
  d["filters"] = entries(c.filters);
  d["controllers"] = entries(c.controllers);
  d["sources"] = entries(c.sources);
  d["surfaces"] = entries(c.surfaces);
  return d;
}

}  // namespace

void bind_catalog(py::module_& m) {
  m.def("_components", &components);
  m.def(
      "_list_text", [](const std::string& kind) { return list_text(*session_catalog(), kind); },
      py::arg("kind"));
  m.def(
      "_describe_text",
      [](const std::string& name) { return describe_text(*session_catalog(), name); },
      py::arg("name"));
}

}  // namespace vsclab::python
