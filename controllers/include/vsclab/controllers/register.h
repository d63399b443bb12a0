#pragma once
#include "vsclab/core/catalog.h"
namespace vsclab {
/// Adds every built-in controller (generated from controllers/CMakeLists.txt).
void register_controllers(Catalog& catalog);
}  // namespace vsclab
