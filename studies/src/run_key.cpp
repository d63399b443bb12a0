#include "run_key.h"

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

const ParamValue* effective_value(const RunConfig& rc, const std::string& key) {
  const auto dot = key.find('.');
  const ComponentConfig* c = &rc.settings_config;
  std::string name = key;
  if (dot != std::string::npos) {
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
    } else {
      return nullptr;
    }
  }
  auto it = c->effective.find(name);
  return it == c->effective.end() ? nullptr : &it->second;
}

}  // namespace vsclab::loader
