#include "study/component_table.h"

#include <fmt/format.h>

#include <algorithm>

#include "study/schedule_config.h"
#include "study/toml_reader.h"
#include "vsclab/core/error.h"

namespace vsclab::loader {
namespace {

const char* const kPluginHint =
    "plug-ins add components: [study] plugins = [\"libmine.so\"] or vsclab --plugin FILE";

std::vector<std::string> allowed_keys(const std::vector<SchemaPart>& parts,
                                      const std::vector<std::string>& skip) {
  std::vector<std::string> out = skip;
  for (const SchemaPart& p : parts)
    for (const ParamSpec& s : *p.specs)  // a key both skipped and in a schema (reference) once
      if (std::find(out.begin(), out.end(), s.name) == out.end()) out.push_back(s.name);
  return out;
}

/// "plant", "source", ...: what a type of the registry is called in messages.
const char* registry_noun(ComponentRegistry r) {
  switch (r) {
    case ComponentRegistry::Plant:
      return "plant";
    case ComponentRegistry::Actuator:
      return "actuator";
    case ComponentRegistry::Filter:
      return "filter";
    case ComponentRegistry::Controller:
      return "controller";
    case ComponentRegistry::Source:
      return "source";
    case ComponentRegistry::Surface:
      return "surface";
  }
  return "component";
}

}  // namespace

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
    if (const toml::table* st = node.as_table(); st && spec->type == ParamType::Real) {
      if (!part->schedules)
        throw ConfigError(fmt::format(
            "{}: {}: {} = {} must be a number: only the parameters of the controller, the "
            "filters and the actuator may follow a schedule",
            loc, context, key, node_text(node)));
      read_schedule(l, *st, *spec, part->component, context, part->into->schedules[key]);
      part->into->params.erase(key);
      part->into->locations[key] = loc;
      continue;
    }
    part->into->schedules.erase(key);  // a number in a higher layer replaces a schedule
    const ParamValue raw = to_param(node, loc, context, key);
    try {
      ParamValue v = spec->coerce(raw, part->component);
      if (spec->type == ParamType::Path) v = l.resolve_path(std::get<std::string>(v));
      part->into->params[key] = std::move(v);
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

const std::vector<ParamSpec>& component_specs(const Catalog& catalog, ComponentRegistry kind,
                                              const std::string& type, const std::string& loc,
                                              const std::string& context) {
  try {
    switch (kind) {
      case ComponentRegistry::Plant:
        return catalog.plants.at(type).params;
      case ComponentRegistry::Actuator:
        return catalog.actuators.at(type).params;
      case ComponentRegistry::Filter:
        return catalog.filters.at(type).params;
      case ComponentRegistry::Controller:
        return catalog.controllers.at(type).params;
      case ComponentRegistry::Source:
        return catalog.sources.at(type).params;
      case ComponentRegistry::Surface:
        return catalog.surfaces.at(type).params;
    }
  } catch (const ConfigError& e) {
    throw ConfigError(fmt::format("{}: {}: {}; {}", loc, context, e.what(), kPluginHint));
  }
  throw ConfigError(fmt::format("{}: {}: no registry for this component", loc, context));
}

ComponentConfig merge_component(const std::vector<LayerTable>& tables, const Catalog& catalog,
                                const ComponentKind& kind, const std::string& context,
                                const std::string& loc, ComponentConfig* slot,
                                const std::vector<std::string>& skip) {
  const char* noun = registry_noun(kind.registry);
  std::string type = kind.default_type, type_loc = loc;
  bool explicit_type = false;
  std::vector<std::string> skipped{"type"};
  skipped.insert(skipped.end(), skip.begin(), skip.end());
  std::vector<const LayerTable*> group;  // the tables read against `type`
  const auto read_group = [&](ComponentConfig& into) -> const std::vector<ParamSpec>& {
    const auto& specs = component_specs(catalog, kind.registry, type, type_loc, context);
    std::vector<SchemaPart> parts;
    if (slot) parts.push_back({&ControllerSlotParams::schema().specs(), slot, slot->type});
    const bool schedules = kind.registry == ComponentRegistry::Controller ||
                           kind.registry == ComponentRegistry::Actuator;
    parts.push_back({&specs, &into, type, schedules});
    for (const LayerTable* lt : group)
      read_keys(*lt->layer, *lt->table, parts, skipped, fmt::format("{} ({})", context, type));
    return specs;
  };
  for (const LayerTable& lt : tables) {
    if (const toml::node* n = lt.table->get("type")) {
      if (!n->is_string())
        throw ConfigError(fmt::format("{}: {}: type = {} must be a string (a {} name)",
                                      lt.layer->where(*n), context, node_text(*n), noun));
      const std::string v = n->as_string()->get();
      if (explicit_type && v != type) {
        ComponentConfig discarded;
        read_group(discarded);
        group.clear();
      }
      type = v;
      explicit_type = true;
      type_loc = lt.layer->where(*n);
    }
    group.push_back(&lt);
  }
  if (type.empty() && tables.empty())
    throw ConfigError(fmt::format("{}: {}: missing [{}] table with type = \"<{} name>\"", loc,
                                  context, kind.what, noun));
  if (type.empty())
    throw ConfigError(fmt::format("{}: {}: no type is given: add type = \"<{} name>\"",
                                  tables.back().layer->where(*tables.back().table), context, noun));
  ComponentConfig c;
  c.type = type;
  const auto& specs = read_group(c);
  if (c.table_location.empty()) c.table_location = type_loc;
  c.effective = effective_params(specs, c.params);
  finish_schedules(c, fmt::format("{} ({})", context, type));
  return c;
}

}  // namespace vsclab::loader
