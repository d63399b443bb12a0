#include "cli/catalog_listing.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <iterator>
#include <vector>

#include "vsclab/core/closed_loop.h"
#include "vsclab/core/controller.h"
#include "vsclab/core/error.h"
#include "vsclab/core/plant.h"
#include "vsclab/core/run_settings.h"
#include "vsclab/core/saturation.h"
#include "vsclab/core/sensor.h"
#include "vsclab/studies/cli.h"

namespace vsclab {
namespace {

/// Where a component comes from, after its description in `list` ("" for a built-in one).
std::string origin_note(const std::string& origin) {
  if (origin == "built-in") return "";
  if (origin == kLinkedOrigin) return "  [linked]";
  return "  [plug-in " + origin + "]";
}

/// The registry's entries, a name column as wide as its longest name (at least 20).
template <class R>
void list_registry(const R& reg, std::string& out) {
  std::size_t width = 20;
  for (const auto& [name, e] : reg.entries()) width = std::max(width, name.size());
  fmt::format_to(std::back_inserter(out), "{}:\n", reg.kind());
  for (const auto& [name, e] : reg.entries())
    fmt::format_to(std::back_inserter(out), "  {:<{}} {}{}\n", name, width, e.description,
                   origin_note(e.origin));
}

/// The cells of one row of a parameter table: parameter, type, unit, default, rule.
using Row = std::array<std::string, 5>;

Row row_of(const ParamSpec& s) {
  return {s.name, s.type_name(), s.unit.empty() ? "1" : s.unit, to_string(s.default_value),
          s.rule()};
}

/// A block of a listing: a title line (none for the first) and its parameters (null for a note
/// that is only its title).
struct Block {
  std::string title;
  const std::vector<ParamSpec>* specs;
  const std::vector<ParamRule>* rules;
};

/// The width of each column but the last: its widest cell over the header and every block, so
/// that the blocks of one listing align. Columns are two spaces apart.
std::array<std::size_t, 4> column_widths(const Row& header, const std::vector<Block>& blocks) {
  std::array<std::size_t, 4> w{};
  auto widen = [&](const Row& r) {
    for (std::size_t c = 0; c < w.size(); ++c) w[c] = std::max(w[c], r[c].size());
  };
  widen(header);
  for (const auto& b : blocks)
    if (b.specs)
      for (const auto& s : *b.specs) widen(row_of(s));
  return w;
}

void print_row(const Row& r, const std::array<std::size_t, 4>& w, std::string& out) {
  fmt::format_to(std::back_inserter(out), "  {:<{}}  {:<{}}  {:<{}}  {:<{}}  {}\n", r[0], w[0],
                 r[1], w[1], r[2], w[2], r[3], w[3], r[4]);
}

void print_rules(const std::vector<ParamRule>& rules, std::string& out) {
  if (rules.empty()) return;
  std::string text;
  for (const auto& r : rules) text += (text.empty() ? "" : "; ") + r.text;
  fmt::format_to(std::back_inserter(out), "  rules: {}\n", text);
}

/// Prints a component's title, description and parameter blocks.
void print_params(const std::string& title, const std::string& description,
                  const std::vector<Block>& blocks, std::string& out) {
  fmt::format_to(std::back_inserter(out), "{}\n  {}\n\n", title, description);
  const Row header{"parameter", "type", "unit", "default", "rule"};
  const auto w = column_widths(header, blocks);
  bool header_printed = false;
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const Block& b = blocks[k];
    if (k > 0) fmt::format_to(std::back_inserter(out), "\n  {}\n", b.title);
    if (!b.specs) continue;  // a note, no table
    if (b.specs->empty()) {
      fmt::format_to(std::back_inserter(out), "  (no parameters)\n");
      continue;
    }
    if (!header_printed) print_row(header, w, out);
    header_printed = true;
    for (const auto& s : *b.specs) {
      print_row(row_of(s), w, out);
      fmt::format_to(std::back_inserter(out), "  {:<{}}  {}\n", "", w[0], s.doc);
    }
    print_rules(*b.rules, out);
  }
}

template <class P>
Block block_of(const ParamSchema<P>& schema, std::string title = "") {
  return {std::move(title), &schema.specs(), &schema.rules()};
}

/// Every name `describe` knows, in the order it lists them.
std::vector<std::string> describable(const Catalog& c) {
  std::vector<std::string> all{"run", "sensor", "saturation"};
  auto add = [&](const auto& reg) {
    for (const auto& n : reg.names()) all.push_back(n);
  };
  add(c.plants);
  add(c.actuators);
  add(c.filters);
  add(c.controllers);
  add(c.sources);
  add(c.surfaces);
  return all;
}

[[noreturn]] void throw_unknown(const Catalog& c, const std::string& name) {
  const std::vector<std::string> all = describable(c);
  const std::string near = nearest_name(name, all);
  std::string list;
  for (const auto& n : all) list += (list.empty() ? "" : ", ") + n;
  throw ConfigError(fmt::format("describe: unknown component \"{}\"{}; known: {}", name,
                                near.empty() ? "" : fmt::format(" (did you mean \"{}\"?)", near),
                                list));
}

/// The blocks `describe` adds after a controller's own parameters: the slot's keys, and for a
/// law that acts on σ the slot's `surface` table (a law on the measurement refuses one). Which
/// input a law takes is asked of the law built with its defaults; a law whose defaults do not
/// build is listed with the surface line.
std::vector<Block> controller_slot_blocks(const Catalog& c, const std::string& name) {
  std::vector<Block> out{block_of(ControllerSlotParams::schema(), "slot keys (any controller):")};
  bool on_sigma = true;
  try {
    on_sigma = c.controllers.create(name)->input() == ControllerInput::SlidingVariable;
  } catch (const std::exception&) {
  }
  if (on_sigma)
    out.push_back(
        {"slot table (the law acts on sigma): surface = { type = \"<surface>\", ... } "
         "(vsclab list surfaces)",
         nullptr, nullptr});
  else
    out.push_back(
        {"no surface table: the law acts on the measurement, not on sigma", nullptr, nullptr});
  return out;
}

/// The block `describe` adds after a plant's parameters: its outputs (the measured channels),
/// each with its channel, name, unit and doc, as the plant built with its defaults declares them
/// (a plant whose defaults do not build is listed without them).
std::vector<Block> plant_output_blocks(const Catalog& c, const std::string& name) {
  std::vector<PlantOutput> outs;
  try {
    outs = c.plants.create(name)->outputs();
  } catch (const std::exception&) {
    return {{"outputs: declared by the plant built from its parameters", nullptr, nullptr}};
  }
  std::string text = outs.size() == 1
                         ? "outputs (the measured channel; a run's CSV: y, y_measured, reference):"
                         : "outputs (the measured channels; a run's CSV: y_<channel>, "
                           "y_measured_<channel>, reference_<channel>):";
  std::size_t wn = 0, wu = 0;
  for (const auto& o : outs) wn = std::max(wn, o.name.size()), wu = std::max(wu, o.unit.size());
  for (std::size_t i = 0; i < outs.size(); ++i)
    text += fmt::format("\n    {}  {:<{}}  {:<{}}  {}", i, outs[i].name, wn,
                        outs[i].unit.empty() ? "-" : outs[i].unit, std::max<std::size_t>(wu, 1),
                        outs[i].doc);
  return {{text, nullptr, nullptr}};
}

}  // namespace

std::string list_text(const Catalog& c, const std::string& kind) {
  std::string out;
  if (kind.empty() || kind == "plants") list_registry(c.plants, out);
  if (kind.empty() || kind == "actuators") list_registry(c.actuators, out);
  if (kind.empty() || kind == "filters") list_registry(c.filters, out);
  if (kind.empty() || kind == "controllers") list_registry(c.controllers, out);
  if (kind.empty() || kind == "sources") list_registry(c.sources, out);
  if (kind.empty() || kind == "surfaces") list_registry(c.surfaces, out);
  return out;
}

std::string describe_text(const Catalog& c, const std::string& name) {
  std::string out;
  bool found = false;
  auto entry = [&](const auto& reg, const char* kind, std::vector<Block> more = {}) {
    if (!reg.contains(name)) return;
    const auto& e = reg.at(name);
    std::vector<Block> blocks{{"", &e.params, &e.rules}};
    for (auto& b : more) blocks.push_back(std::move(b));
    print_params(fmt::format("{} ({}, {})", name, kind, e.origin), e.description, blocks, out);
    found = true;
  };
  auto table = [&](const char* key, const char* title, const char* description, Block b) {
    if (name != key) return;
    print_params(title, description, {std::move(b)}, out);
    found = true;
  };
  if (c.plants.contains(name)) entry(c.plants, "plant", plant_output_blocks(c, name));
  entry(c.actuators, "actuator");
  entry(c.filters, "filter");
  if (c.controllers.contains(name))
    entry(c.controllers, "controller", controller_slot_blocks(c, name));
  entry(c.sources, "source");
  entry(c.surfaces, "surface");
  table("sensor", "sensor ([run.sensor] table)",
        "measurement noise, sample-and-hold and quantization", block_of(SensorParams::schema()));
  table("saturation", "saturation ([run.saturation] table)",
        "bounds of the input applied to the plant", block_of(SaturationParams::schema()));
  table("run", "run (keys of a [[run]] or [defaults] table)",
        "time grid, stepper, reference, metrics and recording", block_of(RunSettings::schema()));
  if (!found) throw_unknown(c, name);
  return out;
}

void list_components(const Catalog& c, const std::string& kind) {
  fmt::print("{}", list_text(c, kind));
}

void describe_component(const Catalog& c, const std::string& name) {
  fmt::print("{}", describe_text(c, name));
}

}  // namespace vsclab
