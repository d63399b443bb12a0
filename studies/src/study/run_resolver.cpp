#include "study/run_resolver.h"

#include <fmt/format.h>

#include <algorithm>

#include "study/component_table.h"
#include "study/key_location.h"
#include "study/schedule_config.h"
#include "study/source_resolver.h"
#include "study/toml_reader.h"
#include "vsclab/core/error.h"

namespace vsclab::loader {
namespace {

/// Keys of a run table that are not run settings, listed first among the allowed keys.
const std::vector<std::string> kRunSpecialKeys = {
    "actuator", "controller", "description", "disturbance", "extends", "filters",
    "name",     "paper",      "plant",       "saturation",  "sensor"};

/// The component tables of a run under `key`, one per layer that has one.
std::vector<LayerTable> tables_of(const RunSource& src, const char* key) {
  std::vector<LayerTable> out;
  for (const Layer& l : src.layers)
    if (const toml::table* t = l.subtable(key, fmt::format("run \"{}\"", src.name)))
      out.push_back({&l, t});
  return out;
}

/// A component table of a run (plant, actuator) merged over its layers.
ComponentConfig read_component(const RunSource& src, const Catalog& catalog, const char* key,
                               ComponentRegistry registry, const char* default_type) {
  return merge_component(tables_of(src, key), catalog, {registry, default_type, key},
                         fmt::format("run \"{}\", {}", src.name, key), src.location, nullptr, {});
}

/// controller.surface: the slot's sliding variable, merged over the layers like a component
/// table whatever the controller's type (a key of the slot, as sample_period_s); an empty table
/// removes the surface of the layers below.
ComponentConfig read_surface(const RunSource& src, const Catalog& catalog,
                             const std::vector<LayerTable>& controller) {
  const std::string context = fmt::format("run \"{}\", controller.surface", src.name);
  std::vector<LayerTable> tables;
  for (const LayerTable& c : controller)
    if (const toml::node* n = c.table->get("surface")) {
      if (!n->is_table())
        throw ConfigError(fmt::format(
            "{}: {}: surface = {} must be a table such as {{ type = \"linear\", c = [1.5, 1.0] }}",
            c.layer->where(*n), context, node_text(*n)));
      if (n->as_table()->empty())
        tables.clear();  // `surface = {}`: no surface (an inherited one removed)
      else
        tables.push_back({c.layer, n->as_table()});
    }
  if (tables.empty()) return {};
  return merge_component(tables, catalog, {ComponentRegistry::Surface, "", "controller.surface"},
                         context, src.location, nullptr, {});
}

/// The controller: the law's keys, the slot's (sample_period_s) through its own schema, and the
/// slot's surface.
void read_controller(const RunSource& src, const Catalog& catalog, RunConfig& rc) {
  const auto& schema = ControllerSlotParams::schema();
  ComponentConfig& slot = rc.controller_slot_config;
  slot.type = schema.component();
  const std::vector<LayerTable> tables = tables_of(src, "controller");
  rc.controller = merge_component(
      tables, catalog, {ComponentRegistry::Controller, "", "controller"},
      fmt::format("run \"{}\", controller", src.name), src.location, &slot, {"surface"});
  if (slot.table_location.empty()) slot.table_location = rc.controller.table_location;
  rc.controller_slot = from_config(
      schema, slot, fmt::format("run \"{}\", controller ({})", src.name, rc.controller.type));
  slot.effective = effective_params(schema.specs(), slot.params);
  rc.surface = read_surface(src, catalog, tables);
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
  const auto& specs =
      component_specs(catalog, ComponentRegistry::Filter, c.type, l.where(t), context);
  read_keys(l, t, {{&specs, &c, c.type, true}}, {"type"}, fmt::format("{} ({})", context, c.type));
  c.effective = effective_params(specs, c.params);
  finish_schedules(c, fmt::format("{} ({})", context, c.type));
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

/// The run settings: the top-level keys of every layer except the component tables. The
/// `reference` is a setting where it is a number and the run's reference is no source.
void read_settings(const RunSource& src, RunConfig& rc) {
  const auto& schema = RunSettings::schema();
  const std::string context = fmt::format("run \"{}\"", src.name);
  ComponentConfig& c = rc.settings_config;
  c.type = schema.component();
  std::vector<std::string> with_reference = kRunSpecialKeys;
  with_reference.push_back("reference");
  for (const Layer& l : src.layers) {
    const toml::node* r = l.table->get("reference");
    const bool source = !rc.reference.empty() || (r && !r->is_number());
    read_keys(l, *l.table, {{&schema.specs(), &c, c.type}},
              source ? with_reference : kRunSpecialKeys, context);
  }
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
  resolve_sources(src, catalog, rc);
  read_settings(src, rc);
  rc.plant = read_component(src, catalog, "plant", ComponentRegistry::Plant, "");
  rc.actuator = read_component(src, catalog, "actuator", ComponentRegistry::Actuator, "ideal_gain");
  read_controller(src, catalog, rc);
  read_filters(src, catalog, rc);
  rc.sensor_config = read_fixed(src, "sensor", rc.sensor);
  rc.saturation_config = read_fixed(src, "saturation", rc.saturation);
  return rc;
}

}  // namespace vsclab::loader
