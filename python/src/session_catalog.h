#pragma once
/// \file session_catalog.h
/// The catalog the Python module reads studies with: the built-in components and the
/// controllers registered from Python (vsclab.register_controller, docs/python.md). It belongs
/// to the Python process: the CLI, other processes and other interpreters never see it.

#include <memory>
#include <string>

#include "vsclab/core/catalog.h"

namespace vsclab::python {

/// The current catalog. A caller keeps the pointer for as long as it reads from it (a load, a
/// tuning): a registration made meanwhile builds a new catalog and leaves this one as it is.
std::shared_ptr<const Catalog> session_catalog();

/// Adds a controller; a name already in the catalog is refused (ConfigError) unless it is a
/// controller added here and `replace` is true. Studies loaded before keep what they were built
/// with.
void add_session_controller(Registry<Controller>::Entry entry, bool replace);

/// Removes a controller added by add_session_controller; false when there is none of that name.
bool remove_session_controller(const std::string& name);

}  // namespace vsclab::python
