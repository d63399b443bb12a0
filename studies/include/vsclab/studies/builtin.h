#pragma once
/// \file builtin.h
/// The catalog of every built-in component: core blocks, plants and controllers, each library's
/// generated registration function called in turn (no static registration objects).

#include "vsclab/core/catalog.h"

namespace vsclab {

/// A fresh catalog with every built-in component.
Catalog make_builtin_catalog();
/// A process-wide catalog with the built-ins, built on first use.
const Catalog& builtin_catalog();

}  // namespace vsclab
