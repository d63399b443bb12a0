#include "study/run_key.h"

#include <utility>

namespace vsclab::loader {

std::size_t filter_index(std::string_view head) {
  if (head.size() < 7 || head.rfind("filter", 0) != 0) return 0;
  std::size_t n = 0;
  for (std::size_t i = 6; i < head.size(); ++i) {
    if (head[i] < '0' || head[i] > '9' || n > 1000) return 0;
    n = 10 * n + static_cast<std::size_t>(head[i] - '0');
  }
  return n;
}

std::size_t filter_of_key(std::string_view key) {
  const auto dot = key.find('.');
  return dot == std::string_view::npos ? 0 : filter_index(key.substr(0, dot));
}

namespace {

/// The component of a single source (`reference.<key>`, `disturbance.input.<key>`): null for
/// none, a list of them or a sum.
const ComponentConfig* single_source(const std::vector<SourceConfig>& list) {
  return list.size() == 1 && list[0].terms.empty() ? &list[0].component : nullptr;
}

/// The component of a key with a two-part head ("disturbance.input.<key>",
/// "controller.surface.<key>"); `name` becomes the rest. Null if `key` has no such head.
const ComponentConfig* nested_component(const RunConfig& rc, const std::string& key,
                                        std::string& name) {
  for (const auto& [head, c] : {
           std::pair{"disturbance.input.", single_source(rc.input_disturbance)},
           std::pair{"disturbance.output.", single_source(rc.output_disturbance)},
           std::pair{"controller.surface.", rc.surface.type.empty() ? nullptr : &rc.surface},
       })
    if (key.rfind(head, 0) == 0) {
      name = key.substr(std::string_view(head).size());
      return c;
    }
  return nullptr;
}

}  // namespace

const ParamValue* effective_value(const RunConfig& rc, const std::string& key) {
  const auto dot = key.find('.');
  const ComponentConfig* c = &rc.settings_config;
  std::string name = key;
  if (key.rfind("disturbance.", 0) == 0 || key.rfind("controller.surface.", 0) == 0) {
    c = nested_component(rc, key, name);
    if (!c) return nullptr;
  } else if (dot != std::string::npos) {
    const std::string head = key.substr(0, dot);
    name = key.substr(dot + 1);
    if (const std::size_t f = filter_index(head); f > 0) {
      if (f > rc.filters.size()) return nullptr;
      c = &rc.filters[f - 1];
    } else if (head == "plant") {
      c = &rc.plant;
    } else if (head == "actuator") {
      c = &rc.actuator;
    } else if (head == "controller") {
      // The controller table holds the law's keys and the slot's (sample_period_s).
      c = rc.controller.effective.count(name) ? &rc.controller : &rc.controller_slot_config;
    } else if (head == "sensor") {
      c = &rc.sensor_config;
    } else if (head == "saturation") {
      c = &rc.saturation_config;
    } else if (head == "reference") {
      if (!(c = single_source(rc.reference))) return nullptr;
    } else {
      return nullptr;
    }
  }
  auto it = c->effective.find(name);
  return it == c->effective.end() ? nullptr : &it->second;
}

}  // namespace vsclab::loader
