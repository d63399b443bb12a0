#include "study/metric_set.h"

#include <algorithm>

namespace vsclab {

MetricSet::MetricSet(const PreparedStudy& ps, const std::vector<std::size_t>& runs) {
  for (const auto& m : metric_infos()) metrics_.push_back({m.name, m.unit, m.doc, m.better});
  for (std::size_t i : runs) add_run(ps, i);
}

MetricSet::MetricSet(const PreparedStudy& ps) : MetricSet(ps, {}) {
  for (std::size_t i = 0; i < ps.simulators.size(); ++i) add_run(ps, i);
}

void MetricSet::add_run(const PreparedStudy& ps, std::size_t run) {
  const std::string& plant = ps.study.runs[run].plant.type;
  auto of_plant = std::find_if(plant_metrics_.begin(), plant_metrics_.end(),
                               [&](const auto& p) { return p.first == plant; });
  if (of_plant == plant_metrics_.end())
    of_plant = plant_metrics_.insert(plant_metrics_.end(), {plant, {}});
  std::vector<std::string>& names = of_plant->second;
  const std::vector<MetricDescription> all = ps.simulators[run].metric_descriptions();
  for (std::size_t k = metric_infos().size(); k < all.size(); ++k) {
    if (std::find(names.begin(), names.end(), all[k].name) == names.end())
      names.push_back(all[k].name);
    if (!find(all[k].name)) metrics_.push_back(all[k]);
  }
}

const MetricDescription* MetricSet::find(std::string_view name) const {
  for (const auto& m : metrics_)
    if (m.name == name) return &m;
  return nullptr;
}

std::optional<double> reported_value(const Metrics& m, std::string_view name) {
  if (find_metric(name)) return m.value(name);
  for (std::size_t i = 0; i < m.plant_names.size() && i < m.plant_values.size(); ++i)
    if (m.plant_names[i] == name) return m.plant_values[i];
  return std::nullopt;
}

}  // namespace vsclab
