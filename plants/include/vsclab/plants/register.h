#pragma once
#include "vsclab/core/catalog.h"
namespace vsclab {
/// Adds every built-in plant (generated from plants/CMakeLists.txt).
void register_plants(Catalog& catalog);
}  // namespace vsclab
