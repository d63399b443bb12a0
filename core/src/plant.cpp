#include "vsclab/core/plant.h"

#include <fmt/format.h>

#include "vsclab/core/error.h"

namespace vsclab {

std::vector<PlantOutput> Plant::outputs() const {
  std::vector<PlantOutput> out;
  const int n = num_outputs();
  for (int i = 0; i < n; ++i) out.push_back({n == 1 ? "y" : fmt::format("y_{}", i), "", ""});
  return out;
}

double Plant::scheduling_signal(std::size_t i, double) const {
  throw ConfigError(fmt::format("{}: has no scheduling signal {} (it declares {})", type_name(), i,
                                scheduling_signals().size()));
}

std::string outputs_text(const Plant& plant) {
  std::string out;
  for (const PlantOutput& o : plant.outputs()) {
    out += out.empty() ? "" : ", ";
    out += o.name;
    if (!o.unit.empty()) out += " [" + o.unit + "]";
    if (!o.doc.empty()) out += " (" + o.doc + ")";
  }
  return out;
}

}  // namespace vsclab
