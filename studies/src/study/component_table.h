#pragma once
/// \file component_table.h
/// A component's table over a run's layers, read through its schema: each key coerced and
/// range-checked by its ParamSpec (file paths resolved where the layer says), located where it
/// was set; a registered type's schema found in the catalog (an unknown type lists the known
/// ones and mentions plug-ins); and the merge of one component's tables over the layers, where
/// the highest explicit `type` decides (study-files.md, "How layers merge"). The run resolver
/// (plant, actuator, controller and its surface, filters, sensor, saturation, settings) and the
/// source resolver (reference, disturbances) read their tables this way.

#include <toml++/toml.h>

#include <string>
#include <string_view>
#include <vector>

#include "study/key_location.h"
#include "study/layer.h"
#include "vsclab/core/catalog.h"
#include "vsclab/studies/study_config.h"

namespace vsclab::loader {

/// The keys of one schema that a table may hold, and the configuration they go into.
struct SchemaPart {
  const std::vector<ParamSpec>* specs;
  ComponentConfig* into;
  std::string component;  ///< names the component in ParamSpec::coerce
  /// Whether a real key may be a gain schedule (schedule_config.h): the controller's, the
  /// filters' and the actuator's.
  bool schedules = false;
};

/// Reads each key of `t` (except `skip`, read elsewhere) into the part whose schema has it; a
/// Path value is resolved by the layer (Layer::resolve_path). Throws ConfigError at the key.
void read_keys(const Layer& l, const toml::table& t, const std::vector<SchemaPart>& parts,
               const std::vector<std::string>& skip, const std::string& context);

/// Every parameter of `specs` with its effective value: the given one, else the default.
ParamMap effective_params(const std::vector<ParamSpec>& specs, const ParamMap& given);

/// The struct of a table's keys, a cross-field rule's violation reported at its key.
template <class P>
P from_config(const ParamSchema<P>& schema, const ComponentConfig& c, const std::string& context) {
  try {
    return schema.from_map(c.params);
  } catch (const ParamError& e) {
    throw_at_key(e, c, context);
  }
}

/// The registries a component table draws its type from.
enum class ComponentRegistry { Plant, Actuator, Filter, Controller, Source, Surface };

/// The schema of a registered component; an unknown name lists the known ones and says how
/// plug-ins add components.
const std::vector<ParamSpec>& component_specs(const Catalog& catalog, ComponentRegistry kind,
                                              const std::string& type, const std::string& loc,
                                              const std::string& context);

/// One layer's table of a component.
struct LayerTable {
  const Layer* layer;
  const toml::table* table;
};

/// How a component's tables merge: its registry, the type in effect when no table gives one
/// ("" = none: a table must give it), and what it is called in messages (`plant`,
/// `controller.surface`, `reference`).
struct ComponentKind {
  ComponentRegistry registry;
  std::string default_type;
  std::string what;  ///< "plant", "reference", ... (the registry's kind in "a <kind> name")
};

/// A component's tables merged over the layers (lowest priority first). Tables without `type`
/// add parameters to whatever type is in effect; a table that changes an explicitly set type
/// discards the parameters set for the old one (after checking them against it, so a typo there
/// is still reported). `slot`: the keys of the controller slot, read from the same tables
/// whatever the type; `skip`: keys read elsewhere (besides `type`). `context` names the run and
/// the table in messages; `loc` is where the run is, for a missing type.
ComponentConfig merge_component(const std::vector<LayerTable>& tables, const Catalog& catalog,
                                const ComponentKind& kind, const std::string& context,
                                const std::string& loc, ComponentConfig* slot,
                                const std::vector<std::string>& skip);

}  // namespace vsclab::loader
