#include "run_resolver.h"

#include <fmt/format.h>

#include <algorithm>

#include "key_location.h"
#include "toml_reader.h"
#include "vsclab/core/error.h"

namespace vsclab::loader {
namespace {

/// Keys of a run table that are not run settings, listed first among the allowed keys.
const std::vector<std::string> kRunSpecialKeys = {
    "actuator", "controller", "description", "extends",    "filters",
    "name",     "paper",      "plant",       "saturation", "sensor"};

const char* const kPluginHint =
    "plug-ins add components: [study] plugins = [\"libmine.so\"] or vsclab --plugin FILE";

/// The keys of one schema that a table may hold, and the configuration they go into.
struct SchemaPart {
  const std::vector<ParamSpec>* specs;
  ComponentConfig* into;
  std::string component;  ///< names the component in ParamSpec::coerce
};

/// A component table of a run: its key, the registry kind and the type used when none is given.
struct ComponentKind {
  const char* key;
  const char* kind;
  const char* default_type;
};

std::vector<std::string> allowed_keys(const std::vector<SchemaPart>& parts,
                                      const std::vector<std::string>& skip) {
  std::vector<std::string> out = skip;
  for (const SchemaPart& p : parts)
    for (const ParamSpec& s : *p.specs) out.push_back(s.name);
  return out;
}

/// Reads each key of `t` (except `skip`, read elsewhere) into the part whose schema has it.
void read_keys(const Layer& l, const toml::table& t, const std::vector<SchemaPart>& parts,
               const std::vector<std::string>& skip, const std::string& context) {
  for (const SchemaPart& p : parts)
    if (p.into->table_location.empty() || l.from_file) p.into->table_location = l.where(t);
  for (auto&& [k, node] : t) {
    const std::string key(k.str());
    if (std::find(skip.begin(), skip.end(), key) != skip.end()) continue;
    const std::string loc = l.where(k.source());
    const SchemaPart* part = nullptr;
    const ParamSpec* spec = nullptr;
    for (const SchemaPart& p : parts)
      for (const ParamSpec& s : *p.specs)
        if (!spec && s.name == key) part = &p, spec = &s;
    if (!spec) unknown_key(loc, context, key, allowed_keys(parts, skip));
    const ParamValue raw = to_param(node, loc, context, key);
    try {
      part->into->params[key] = spec->coerce(raw, part->component);
    } catch (const ParamError& e) {
      throw ConfigError(
          fmt::format("{}: {}: {} = {} {}", loc, context, key, node_text(node), e.rule()));
    }
    part->into->locations[key] = loc;
  }
}

ParamMap effective_params(const std::vector<ParamSpec>& specs, const ParamMap& given) {
  ParamMap out;
  for (const auto& s : specs) {
    auto it = given.find(s.name);
    out.emplace(s.name, it != given.end() ? it->second : s.default_value);
  }
  return out;
}

/// The struct of a table's keys, a cross-field rule's violation reported at its key.
template <class P>
P from_config(const ParamSchema<P>& schema, const ComponentConfig& c, const std::string& context) {
  try {
    return schema.from_map(c.params);
  } catch (const ParamError& e) {
    throw_at_key(e, c, context);
  }
}

/// The schema of a registered component; an unknown name lists the known ones.
const std::vector<ParamSpec>& component_specs(const Catalog& catalog, std::string_view kind,
                                              const std::string& type, const std::string& loc,
                                              const std::string& context) {
  try {
    if (kind == "plant") return catalog.plants.at(type).params;
    if (kind == "actuator") return catalog.actuators.at(type).params;
    if (kind == "filter") return catalog.filters.at(type).params;
    return catalog.controllers.at(type).params;
  } catch (const ConfigError& e) {
    throw ConfigError(fmt::format("{}: {}: {}; {}", loc, context, e.what(), kPluginHint));
  }
}

/// A component table merged over the layers. Layers without `type` add parameters to whatever
/// type is in effect. A layer that changes an explicitly set type to another discards the
/// parameters set for the old one (after checking them against it, so a typo there is still
/// reported). `slot`: the keys of the controller slot, read from the same tables whatever the
/// type.
ComponentConfig read_component(const RunSource& src, const Catalog& catalog,
                               const ComponentKind& kind, ComponentConfig* slot) {
  const std::string context = fmt::format("run \"{}\", {}", src.name, kind.key);
  std::string type = kind.default_type, type_loc = src.location;
  bool explicit_type = false;
  std::vector<const Layer*> group;  // the layers read against `type`
  const auto read_group = [&](ComponentConfig& into) -> const std::vector<ParamSpec>& {
    const auto& specs = component_specs(catalog, kind.kind, type, type_loc, context);
    std::vector<SchemaPart> parts;
    if (slot) parts.push_back({&ControllerSlotParams::schema().specs(), slot, slot->type});
    parts.push_back({&specs, &into, type});
    for (const Layer* l : group)
      read_keys(*l, *l->subtable(kind.key, context), parts, {"type"},
                fmt::format("{} ({})", context, type));
    return specs;
  };
  for (const Layer& l : src.layers) {
    const toml::table* t = l.subtable(kind.key, fmt::format("run \"{}\"", src.name));
    if (!t) continue;
    if (const toml::node* n = t->get("type")) {
      if (!n->is_string())
        throw ConfigError(fmt::format("{}: {}: type = {} must be a string (a {} name)", l.where(*n),
                                      context, node_text(*n), kind.kind));
      const std::string v = n->as_string()->get();
      if (explicit_type && v != type) {
        ComponentConfig discarded;
        read_group(discarded);
        group.clear();
      }
      type = v;
      explicit_type = true;
      type_loc = l.where(*n);
    }
    group.push_back(&l);
  }
  if (type.empty())
    throw ConfigError(fmt::format("{}: {}: missing [{}] table with type = \"<{} name>\"",
                                  src.location, context, kind.key, kind.kind));
  ComponentConfig c;
  c.type = type;
  const auto& specs = read_group(c);
  if (c.table_location.empty()) c.table_location = type_loc;
  c.effective = effective_params(specs, c.params);
  return c;
}

/// The controller: the law's keys, and the slot's (sample_period_s) through its own schema.
void read_controller(const RunSource& src, const Catalog& catalog, RunConfig& rc) {
  const auto& schema = ControllerSlotParams::schema();
  ComponentConfig& slot = rc.controller_slot_config;
  slot.type = schema.component();
  rc.controller = read_component(src, catalog, {"controller", "controller", ""}, &slot);
  if (slot.table_location.empty()) slot.table_location = rc.controller.table_location;
  rc.controller_slot = from_config(
      schema, slot, fmt::format("run \"{}\", controller ({})", src.name, rc.controller.type));
  slot.effective = effective_params(schema.specs(), slot.params);
}

ComponentConfig read_filter(const Layer& l, const toml::node& n, const std::string& run,
                            const Catalog& catalog, std::size_t index) {
  const std::string context = fmt::format("run \"{}\", filters[{}]", run, index + 1);
  if (!n.is_table())
    throw ConfigError(
        fmt::format("{}: {}: each filter must be a table such as {{ type = \"integrator\" }}",
                    l.where(n), context));
  const toml::table& t = *n.as_table();
  ComponentConfig c;
  c.type = TableReader(l, t, context).str("type", true);
  const auto& specs = component_specs(catalog, "filter", c.type, l.where(t), context);
  read_keys(l, t, {{&specs, &c, c.type}}, {"type"}, fmt::format("{} ({})", context, c.type));
  c.effective = effective_params(specs, c.params);
  return c;
}

/// The filter chain: the `filters` list of the last layer that gives one.
void read_filters(const RunSource& src, const Catalog& catalog, RunConfig& rc) {
  const Layer* layer = nullptr;
  const toml::node* list = nullptr;
  for (const Layer& l : src.layers)
    if (const toml::node* n = l.table->get("filters")) layer = &l, list = n;
  if (!list) return;
  if (!list->is_array())
    throw ConfigError(
        fmt::format("{}: run \"{}\": filters must be a list of tables, e.g. filters = [{{ type = "
                    "\"integrator\" }}]",
                    layer->where(*list), src.name));
  std::size_t i = 0;
  for (const auto& f : *list->as_array())
    rc.filters.push_back(read_filter(*layer, f, src.name, catalog, i++));
}

/// A table of the loop with a fixed schema (sensor, saturation).
template <class P>
ComponentConfig read_fixed(const RunSource& src, const char* key, P& into) {
  const auto& schema = P::schema();
  const std::string context = fmt::format("run \"{}\", {}", src.name, key);
  ComponentConfig c;
  c.type = key;
  for (const Layer& l : src.layers)
    if (const toml::table* t = l.subtable(key, fmt::format("run \"{}\"", src.name)))
      read_keys(l, *t, {{&schema.specs(), &c, key}}, {}, context);
  if (c.table_location.empty()) c.table_location = src.location;
  into = from_config(schema, c, context);
  c.effective = effective_params(schema.specs(), c.params);
  return c;
}

/// The run settings: the top-level keys of every layer except the component tables.
void read_settings(const RunSource& src, RunConfig& rc) {
  const auto& schema = RunSettings::schema();
  const std::string context = fmt::format("run \"{}\"", src.name);
  ComponentConfig& c = rc.settings_config;
  c.type = schema.component();
  for (const Layer& l : src.layers)
    read_keys(l, *l.table, {{&schema.specs(), &c, c.type}}, kRunSpecialKeys, context);
  c.table_location = src.location;
  rc.settings = from_config(schema, c, context);
  c.effective = schema.to_map(rc.settings);
}

}  // namespace

RunConfig resolve_run(const RunSource& src, const Catalog& catalog) {
  RunConfig rc;
  rc.name = src.name;
  rc.sweep = src.sweep;
  const std::string context = fmt::format("run \"{}\"", src.name);
  for (const Layer& l : src.layers) {
    const TableReader get(l, *l.table, context);
    if (get.node("description")) rc.description = get.str("description", false);
    if (get.node("paper")) rc.paper = get.str("paper", false);
  }
  read_settings(src, rc);
  rc.plant = read_component(src, catalog, {"plant", "plant", ""}, nullptr);
  rc.actuator = read_component(src, catalog, {"actuator", "actuator", "ideal_gain"}, nullptr);
  read_controller(src, catalog, rc);
  read_filters(src, catalog, rc);
  rc.sensor_config = read_fixed(src, "sensor", rc.sensor);
  rc.saturation_config = read_fixed(src, "saturation", rc.saturation);
  return rc;
}

}  // namespace vsclab::loader
