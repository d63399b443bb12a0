#pragma once
/// \file catalog_listing.h
/// What `vsclab list` and `vsclab describe` print (private to vsclab_studies): the components
/// of a catalog, and one component's parameters (type, unit, default, rule, doc) in columns as
/// wide as their content, with the cross-field rules under the table. A controller's listing
/// also shows the keys of the controller slot (ControllerSlotParams: sample_period_s), which
/// every controller table accepts, and its `surface` table.

#include <string>

#include "vsclab/core/catalog.h"

namespace vsclab {

/// The text of `vsclab list` for one kind ("plants", "actuators", "filters", "controllers",
/// "sources", "surfaces"), or for every kind for "" (the Python module's vsclab.list()).
std::string list_text(const Catalog& catalog, const std::string& kind);

/// The text of `vsclab describe <name>` (the Python module's vsclab.describe() and help()).
/// Throws ConfigError for an unknown name, with the nearest and every known one.
std::string describe_text(const Catalog& catalog, const std::string& name);

/// Prints the components of one kind ("plants", "actuators", "filters", "controllers",
/// "sources", "surfaces"), or of every kind for "".
void list_components(const Catalog& catalog, const std::string& kind);

/// Prints the parameters of the component `name`, or of "run", "sensor", "saturation". Throws
/// ConfigError for an unknown name, with the nearest and every known one.
void describe_component(const Catalog& catalog, const std::string& name);

}  // namespace vsclab
