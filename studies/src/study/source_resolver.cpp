#include "study/source_resolver.h"

#include <fmt/format.h>

#include "study/component_table.h"
#include "study/toml_reader.h"
#include "vsclab/core/error.h"
#include "vsclab/core/sources/constant_source.h"
#include "vsclab/core/sources/sum_source.h"

namespace vsclab::loader {
namespace {

/// One layer's value of a source slot (`reference`, `disturbance.input`, ...).
struct SlotNode {
  const Layer* layer;
  const toml::node* node;
};

/// What decides a slot: the highest number or list, or the tables merged since the highest
/// table with a type (the typeless tables above it add parameters to its source).
struct SlotValue {
  const SlotNode* value = nullptr;  ///< a number or a list; null: `tables` (or nothing)
  std::vector<LayerTable> tables;
};

/// Where one slot of one run is, for messages.
struct Slot {
  const Catalog& catalog;
  std::string run;
  std::string key;  ///< "reference", "disturbance.input", "disturbance.output"
};

/// What a typeless table would add its parameters to, when that is not a source table.
std::string in_effect(const SlotValue& v, const Slot& slot) {
  if (!v.value) return "no source is in effect";
  const toml::node& n = *v.value->node;
  return fmt::format("the {} in effect is {} (set at {})", slot.key,
                     n.is_array() ? "a list" : "the number " + node_text(n),
                     v.value->layer->where(n));
}

SlotValue slot_value(const std::vector<SlotNode>& nodes, const Slot& slot) {
  SlotValue out;
  for (const SlotNode& n : nodes) {
    const std::string loc = n.layer->where(*n.node);
    if (const toml::table* t = n.node->as_table()) {
      if (!t->contains("type") && out.tables.empty())
        throw ConfigError(fmt::format(
            "{}: run \"{}\", {}: a table without type sets parameters of the source in effect, "
            "but {}: give the source's type, e.g. {} = {{ type = \"sine\", amplitude = 1.0, "
            "frequency_hz = 1.0 }}",
            loc, slot.run, slot.key, in_effect(out, slot), slot.key));
      if (out.value) out.value = nullptr;
      out.tables.push_back({n.layer, t});
    } else if (n.node->is_number() || n.node->is_array()) {
      out.value = &n;
      out.tables.clear();
    } else {
      throw ConfigError(fmt::format(
          "{}: run \"{}\": {} = {} must be a number, a source table such as {{ type = \"sine\", "
          "... }} or a list of them, one per channel",
          loc, slot.run, slot.key, node_text(*n.node)));
    }
  }
  return out;
}

/// A number as a constant source.
SourceConfig constant_source(const Layer& l, const toml::node& n, const Slot& slot,
                             const std::string& part) {
  const auto& specs = ConstantSourceParams::schema().specs();  // one parameter: the value
  const std::string loc = l.where(n);
  const std::string context =
      fmt::format("run \"{}\", {} ({})", slot.run, part, ConstantSource::kName);
  SourceConfig s;
  s.part = part;
  ComponentConfig& c = s.component;
  c.type = ConstantSource::kName;
  const ParamSpec& value = specs.front();
  try {
    c.params[value.name] = value.coerce(to_param(n, loc, context, part), c.type);
  } catch (const ParamError& e) {
    throw ConfigError(
        fmt::format("{}: {}: {} = {} {}", loc, context, part, node_text(n), e.rule()));
  }
  c.locations[value.name] = c.table_location = loc;
  c.effective = effective_params(specs, c.params);
  return s;
}

SourceConfig read_tables(const std::vector<LayerTable>& tables, const Slot& slot,
                         const std::string& part);

/// A number (a constant source) or a source table.
SourceConfig read_node(const Layer& l, const toml::node& n, const Slot& slot,
                       const std::string& part) {
  if (n.is_number()) return constant_source(l, n, slot, part);
  if (const toml::table* t = n.as_table()) return read_tables({{&l, t}}, slot, part);
  throw ConfigError(fmt::format(
      "{}: run \"{}\": {} = {} must be a number (a constant source) or a source table such as "
      "{{ type = \"sine\", ... }}",
      l.where(n), slot.run, part, node_text(n)));
}

/// The terms of a sum: `terms` of the highest table that has it, among those read against the
/// sum (from its highest table with a type).
void read_terms(const std::vector<LayerTable>& group, const Slot& slot, SourceConfig& s) {
  const LayerTable* with_terms = nullptr;
  for (const LayerTable& lt : group)
    if (lt.table->contains("terms")) with_terms = &lt;
  const std::string context =
      fmt::format("run \"{}\", {} ({})", slot.run, s.part, SumSource::kName);
  const toml::node* terms = with_terms ? with_terms->table->get("terms") : nullptr;
  if (!terms || !terms->is_array() || terms->as_array()->empty())
    throw ConfigError(fmt::format(
        "{}: {}: a sum needs terms = [...], a non-empty list of numbers or source tables",
        terms ? with_terms->layer->where(*terms) : s.component.table_location, context));
  std::size_t i = 0;
  for (const auto& e : *terms->as_array())
    s.terms.push_back(
        read_node(*with_terms->layer, e, slot, fmt::format("{}.terms[{}]", s.part, ++i)));
}

/// A source table merged over the layers; a sum's terms read as sources of their own.
SourceConfig read_tables(const std::vector<LayerTable>& tables, const Slot& slot,
                         const std::string& part) {
  SourceConfig s;
  s.part = part;
  const std::string context = fmt::format("run \"{}\", {}", slot.run, part);
  s.component =
      merge_component(tables, slot.catalog, {ComponentRegistry::Source, "", part}, context,
                      tables.front().layer->where(*tables.front().table), nullptr, {"terms"});
  std::size_t typed = 0;  // the tables read against the final type
  for (std::size_t k = 0; k < tables.size(); ++k)
    if (tables[k].table->contains("type")) typed = k;
  const std::vector<LayerTable> group(tables.begin() + static_cast<std::ptrdiff_t>(typed),
                                      tables.end());
  if (s.component.type == SumSource::kName) {
    read_terms(group, slot, s);
    return s;
  }
  for (const LayerTable& lt : group)
    if (const toml::node* t = lt.table->get("terms"))
      throw ConfigError(fmt::format("{}: {} ({}): terms is a key of a sum source only",
                                    lt.layer->where(*t), context, s.component.type));
  return s;
}

/// The sources of a slot; `number_is_source`: a number is a constant source (a disturbance)
/// rather than the run setting (the reference).
std::vector<SourceConfig> read_slot(const std::vector<SlotNode>& nodes, const Slot& slot,
                                    bool number_is_source) {
  const SlotValue v = slot_value(nodes, slot);
  if (!v.tables.empty()) return {read_tables(v.tables, slot, slot.key)};
  if (!v.value) return {};
  const Layer& l = *v.value->layer;
  const toml::node& n = *v.value->node;
  if (n.is_number())
    return number_is_source ? std::vector{constant_source(l, n, slot, slot.key)}
                            : std::vector<SourceConfig>{};
  if (n.as_array()->empty() && !number_is_source)
    throw ConfigError(fmt::format(
        "{}: run \"{}\": reference = [] must list one source per measured channel (or give one "
        "number or one source)",
        l.where(n), slot.run));
  std::vector<SourceConfig> out;
  std::size_t i = 0;
  for (const auto& e : *n.as_array())
    out.push_back(read_node(l, e, slot, fmt::format("{}[{}]", slot.key, ++i)));
  return out;
}

/// `disturbance.<which>` of each layer that has it.
std::vector<SlotNode> disturbance_nodes(const RunSource& src, const char* which) {
  std::vector<SlotNode> out;
  const std::string context = fmt::format("run \"{}\"", src.name);
  for (const Layer& l : src.layers)
    if (const toml::table* d = l.subtable("disturbance", context)) {
      check_keys(l, *d, context + ", disturbance", {"input", "output"});
      if (const toml::node* n = d->get(which)) out.push_back({&l, n});
    }
  return out;
}

}  // namespace

void resolve_sources(const RunSource& src, const Catalog& catalog, RunConfig& rc) {
  std::vector<SlotNode> reference;
  for (const Layer& l : src.layers)
    if (const toml::node* n = l.table->get("reference")) reference.push_back({&l, n});
  rc.reference = read_slot(reference, {catalog, src.name, "reference"}, false);
  rc.input_disturbance =
      read_slot(disturbance_nodes(src, "input"), {catalog, src.name, "disturbance.input"}, true);
  rc.output_disturbance =
      read_slot(disturbance_nodes(src, "output"), {catalog, src.name, "disturbance.output"}, true);
}

}  // namespace vsclab::loader
